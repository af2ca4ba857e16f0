#!/usr/bin/python3
"""Dynamic load balance: the same dam break at 4 ranks with the cuts of t = 0 kept (-sph_rebalance 0) and with new
cuts whenever the work passes -sph_rebalance. The balanced run must have cut anew, end with the owned particles
better balanced (max/mean over the ranks, summary.json) by the given factor, and give the same front (front.csv)
as the fixed run: the cuts may only change where the work is done.

  check_rebalance.py FIXED_DIR BALANCED_DIR [--factor 0.75] [--front-tol 1e-3]
"""
import argparse
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('fixed')
ap.add_argument('balanced')
ap.add_argument('--factor', type=float, default=0.75, help='balanced imbalance at most this times the fixed one')
ap.add_argument('--front-tol', type=float, default=1e-3, help='largest relative difference of the fronts')
a = ap.parse_args()
f, b = sphout.summary(a.fixed), sphout.summary(a.balanced)
ok = True
fi, bi = f['imbalance_particles_max_over_mean'], b['imbalance_particles_max_over_mean']
print(f'fixed cuts: {f["rebalances"]} new cuts, particle imbalance {fi:.3f} (pairs {f["imbalance_pairs_max_over_mean"]:.3f}); '
      f'-sph_rebalance {b["parameters"]["rebalance"]:g}: {b["rebalances"]} new cuts, {bi:.3f} '
      f'(pairs {b["imbalance_pairs_max_over_mean"]:.3f}); {b["migrations"]} migrations, each checked')
if f['rebalances'] != 0 or b['rebalances'] < 1:
    print('FAIL: the fixed run must not cut anew and the balanced one must')
    ok = False
if not bi <= a.factor * fi:
    print(f'FAIL: imbalance {bi:.3f} is not below {a.factor:g} x {fi:.3f}')
    ok = False
ff, fb = sphout.read_csv(a.fixed + '/front.csv'), sphout.read_csv(a.balanced + '/front.csv')
n = min(len(ff['x_front']), len(fb['x_front']))
d = float(np.max(np.abs(fb['x_front'][:n] / ff['x_front'][:n] - 1)))
print(f'fronts differ by at most {d:.2e} (relative) over {n} rows')
if not (n > 10 and d <= a.front_tol):
    print(f'FAIL: fronts differ by more than {a.front_tol:g}')
    ok = False
print('PASS' if ok else 'FAILED')
sys.exit(0 if ok else 1)
