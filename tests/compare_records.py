#!/usr/bin/python3
"""Two runs of the same scene (e.g. at 1 and 3 ranks) must give the same measurement records: every column of
every CSV named (default gauges.csv, forces.csv, paddle.csv, probes.csv, runup.csv where present) equal to --rtol
relative to that column's largest magnitude, with the same sample times.
Usage: PYTHONPATH=scripts tests/compare_records.py DIR_A DIR_B [--rtol 1e-8] [--files gauges.csv,...]"""
import argparse
import os
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('a')
ap.add_argument('b')
ap.add_argument('--rtol', type=float, default=1e-8)
ap.add_argument('--files', default='gauges.csv,forces.csv,paddle.csv,probes.csv,runup.csv')
ap.add_argument('--min-rows', type=int, default=10)
a = ap.parse_args()

ok, compared = True, 0
for name in a.files.split(','):
    pa, pb = os.path.join(a.a, name), os.path.join(a.b, name)
    if not os.path.exists(pa) and not os.path.exists(pb):
        continue
    if not (os.path.exists(pa) and os.path.exists(pb)):
        print(f'{name}: only in one run')
        ok = False
        continue
    A, B = sphout.read_csv(pa), sphout.read_csv(pb)
    if list(A) != list(B) or len(A['t_s']) != len(B['t_s']) or len(A['t_s']) < a.min_rows:
        print(f'{name}: different columns or rows ({len(A["t_s"])} vs {len(B["t_s"])}), or fewer than {a.min_rows} rows')
        ok = False
        continue
    worst = 0.0
    for col in A:
        x, y = A[col], B[col]
        if not np.array_equal(np.isnan(x), np.isnan(y)):
            print(f'{name}:{col}: NaN in different rows')
            ok = False
            continue
        m = np.isfinite(x)
        scale = max(np.abs(x[m]).max() if m.any() else 0.0, 1e-300)
        rel = np.abs(x[m] - y[m]).max() / scale if m.any() else 0.0
        worst = max(worst, rel)
        if rel > a.rtol:
            print(f'{name}:{col}: differs by {rel:.3e} of its scale')
            ok = False
    compared += 1
    print(f'{name}: {len(A["t_s"])} rows x {len(A)} columns, largest relative difference {worst:.3e}')
if compared == 0:
    print('no records to compare')
    ok = False
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
