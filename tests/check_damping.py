#!/usr/bin/python3
"""Damping zone: a solitary wave runs into a zone at the far end and must not come back. At every gauge the largest
|eta| after --after seconds (when the wave reflected by a bare end wall would be passing; see tests/CMakeLists.txt)
must be below --tol times the incident crest height (the largest eta before then).
Usage: PYTHONPATH=scripts tests/check_damping.py OUTDIR --after T [--tol 0.25]"""
import argparse
import os
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('outdir')
ap.add_argument('--after', type=float, required=True)
ap.add_argument('--tol', type=float, default=0.25)
a = ap.parse_args()

gz = sphout.read_csv(os.path.join(a.outdir, 'gauges.csv'))
t = gz['t_s']
ok = True
for name, eta in gz.items():
    if name == 't_s':
        continue
    before, after = eta[(t < a.after) & np.isfinite(eta)], eta[(t >= a.after) & np.isfinite(eta)]
    if len(before) == 0 or len(after) == 0:
        print(f'{name}: the record does not span t = {a.after} s')
        ok = False
        continue
    inc, back = np.max(before), np.max(np.abs(after))
    good = inc > 0 and back < a.tol * inc
    ok &= good
    print(f'{name}: incident crest {inc * 1e3:.2f} mm, largest |eta| after {a.after} s {back * 1e3:.2f} mm '
          f'({back / inc:.2f} of it, bound {a.tol}) {"ok" if good else "FAIL"}')
sys.exit(0 if ok else 1)
