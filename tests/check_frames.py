#!/usr/bin/python3
"""Compares the wall gauge of a sloshing run in the tank's frame with its twin in the laboratory frame
(-slosh_frame lab: the walls move, gravity is plain): the largest and the root-mean-square difference of the
elevation over the record, as fractions of the record's largest elevation; fails if the rms difference passes --tol
(the largest is reported only: where a thin crest runs up the wall, the gauge's surface reading jumps between two
levels, and the two runs jump at different instants)."""
import argparse
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser()
ap.add_argument('tank_frame')
ap.add_argument('lab_frame')
ap.add_argument('--tol', type=float, default=0.1)
ap.add_argument('--reference', help='a measured record (t_s, eta_m): every crest and trough within the run must match it')
ap.add_argument('--ref-tol', type=float, default=0.5, help='largest error in size of a crest or trough, fraction')
a = ap.parse_args()
g1, g2 = sphout.read_csv(f'{a.tank_frame}/gauges.csv'), sphout.read_csv(f'{a.lab_frame}/gauges.csv')
name = [k for k in g1 if k.startswith('eta_m_at_x_')][0]
t = g1['t_s']
e1, e2 = g1[name], np.interp(t, g2['t_s'], g2[name])
big = np.max(np.abs(e1))
dmax, drms = np.max(np.abs(e1 - e2)), np.sqrt(np.mean((e1 - e2) ** 2))
print(f'gauge at {sphout.gauge_x(name):g} m from the wall, t in [0, {t[-1]:g}] s: largest elevation {big:.4f} m; the '
      f'frames differ by {dmax:.4f} m at most ({100 * dmax / big:.1f} %), {drms:.4f} m rms ({100 * drms / big:.1f} %)')
ok = True
if a.reference:
    ref = sphout.read_csv(a.reference)
    rows = [r for r in sphout.crests_and_troughs(ref['t_s'], ref['eta_m'], t, e1) if r['t'] < t[-1]]
    print('against the measured record: ' + ', '.join(f'{r["kind"]} at {r["t"]:.2f} s {r["error_pct"]:+.1f} %' for r in rows))
    if not rows or any(abs(r['error_pct']) > 100 * a.ref_tol for r in rows):
        print(f'FAIL: a crest or trough is off the measured one by more than {100 * a.ref_tol:g} % (or none is within the run)')
        ok = False
if drms > a.tol * big:
    print(f'FAIL: the frames differ by more than {100 * a.tol:g} % of the largest elevation, rms')
    ok = False
sys.exit(0 if ok else 1)
