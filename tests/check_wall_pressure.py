#!/usr/bin/python3
"""Still water: every pressure probe (on the side walls, down to a fraction of a spacing above the bed, in the
corners, and in the fluid) reads the hydrostatic pressure rho0 g (H - y) within --tol after --after seconds.

  PYTHONPATH=scripts tests/check_wall_pressure.py OUTDIR [--tol 0.02] [--after 1.0]
"""
import argparse
import re
import sys

import numpy as np
import sphout

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('outdir')
ap.add_argument('--tol', type=float, default=0.02, help='relative to the hydrostatic pressure at the probe')
ap.add_argument('--after', type=float, default=1.0, help='s')
a = ap.parse_args()
s = sphout.summary(a.outdir)
par = s['parameters']
H = sphout.still_depth(s)
p = sphout.read_csv(a.outdir + '/probes.csv')
where = [l[2:].strip() for l in open(a.outdir + '/probes.csv') if l.startswith('# probe')]
rows = p['t_s'] >= a.after - 1e-9
if not rows.any():
    sys.exit(f'check_wall_pressure.py: no sample after {a.after} s')
nfail = 0
for k, name in enumerate(n for n in p if n != 't_s'):
    x, y = (float(v) for v in re.match(r'p_Pa_at_x_(.+)_y_(.+)_m', name).groups())
    want = par['rho0'] * par['g'] * (H - y)
    got = p[name][rows]
    err = np.abs(got - want).max() / want
    ok = err <= a.tol
    nfail += not ok
    print(f"({x:.4g}, {y:.4g}) m, {where[k] if k < len(where) else ''}: p {got.mean():.1f} Pa, rho0 g (H - y) {want:.1f} Pa, "
          f"largest error {100 * err:.2f} % after {a.after} s: {'ok' if ok else 'FAIL'}")
n = len(p) - 1
print(f"{n - nfail} passed, {nfail} failed")
sys.exit(1 if nfail else 0)
