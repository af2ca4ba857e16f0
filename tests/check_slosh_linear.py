#!/usr/bin/python3
"""Small-amplitude forced surge (-scene slosh -slosh_amplitude A) against the exact linear solution of potential flow
in the tank's frame (scripts/slosh_linear.py) for the run's own drive, at its first gauge: passes if the wave
heights (crest to the following trough, where the second-order set-up cancels) are within --height-tol on average
and the record's rms error is within --rms-tol of the linear solution's rms. A wrong sign or size of the frame's
body force, or a tank that rings at the wrong period, fails both.
Usage: PYTHONPATH=scripts tests/check_slosh_linear.py OUTDIR [--height-tol 0.1] [--rms-tol 0.2]"""
import argparse
import os
import sys

import numpy as np

import slosh_surge
import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('outdir')
ap.add_argument('--height-tol', type=float, default=0.1)
ap.add_argument('--rms-tol', type=float, default=0.2)
a = ap.parse_args()
s = sphout.summary(a.outdir)
L = sphout.tank_length(s, sphout.run_options(a.outdir))
t, eta, x = slosh_surge.gauge_record(a.outdir, 'kernel')
if not np.all(np.isfinite(eta)):
    print(f'FAIL: the surface left the reach of the gauge at x = {x:g} m')
    sys.exit(1)
ref = slosh_surge.linear_reference(a.outdir, x, L, t)
rows, e = slosh_surge.errors(ref, t, eta)
for r in rows:
    print(f'  {r["kind"]:6s} t = {r["t"]:5.2f} s: linear {r["reference"]:+.4f} m, computed {r["computed"]:+.4f} m, '
          f'{r["error_pct"]:+6.1f} %')
print(f'surge against linear theory at x = {x:g} m, tank laid {L:.3f} m, dx {s["parameters"]["dx"]:g} m, '
      f'{s["wall_seconds"]:.1f} s wall: heights mean {e["height"][0]:.1f} % (limit {100 * a.height_tol:g} %, '
      f'{e["height"][3]} heights), largest {e["height"][1]:.1f} %; rms {e["rms_pct"]:.1f} % (limit {100 * a.rms_tol:g} %)')
ok = e['height'][3] >= 3 and e['height'][0] <= 100 * a.height_tol and e['rms_pct'] <= 100 * a.rms_tol
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
