#!/usr/bin/python3
"""Checks a dropping-column run (drop.csv): the rebound height ratio of the block (sphout.rebound_ratio: the square
of its mean upward speed after contact over its mean downward speed at contact; 1 for an elastic bounce, near 0
for a fluid that spreads) lies in the range given, no fluid particle reached below the bed's first boundary row
and none was lost."""
import argparse
import sys

import sphout

ap = argparse.ArgumentParser()
ap.add_argument('outdir')
ap.add_argument('--min-ratio', type=float, default=0.0)
ap.add_argument('--max-ratio', type=float, default=2.0)
a = ap.parse_args()
d = sphout.read_csv(f'{a.outdir}/drop.csv')
s = sphout.summary(a.outdir)
ratio, e, t_contact = sphout.rebound_ratio(d['t'], d['y_min'], d['vy_mean'])
dx = s['parameters']['dx']
print(f'{int(d["n_fluid"][0])} fluid particles: contact at t = {t_contact:.3f} s, restitution {e:.3f}, rebound height '
      f'ratio {ratio:.3f}; lowest particle {d["y_min"].min():.4f} m (bed at 0, first boundary row at {-0.5 * dx:.4f} m)')
ok = True
if not a.min_ratio <= ratio <= a.max_ratio:
    print(f'FAIL: the rebound height ratio {ratio:.3f} is outside [{a.min_ratio}, {a.max_ratio}]')
    ok = False
if d['y_min'].min() < -0.5 * dx:
    print('FAIL: a fluid particle reached below the first boundary row')
    ok = False
if d['n_fluid'][-1] != d['n_fluid'][0]:
    print('FAIL: fluid particles were lost')
    ok = False
sys.exit(0 if ok else 1)
