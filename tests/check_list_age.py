#!/usr/bin/python3
"""The pair list kept across steps gives the run that lists anew at every step, to round-off: the dam break of
input/dambreak.opts at a coarse spacing for --steps steps, with -sph_list_steps 1 (listed at every step) and with
-sph_list_steps 1000 (kept for as long as no particle has moved half the list's skin and none has changed rank),
at each rank count; the last snapshots' positions, matched by global id, must agree to --tol m. A list kept past
its skin misses pairs that came within 2h and departs by millimetres within a few hundred steps.

Usage: PYTHONPATH=scripts tests/check_list_age.py BIN OUTDIR [--ranks 1,2] [--steps 1500] [--tol 1e-10]"""
import argparse
import os
import subprocess
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('bin')
ap.add_argument('out')
ap.add_argument('--ranks', default='1,2')
ap.add_argument('--steps', type=int, default=1500)
ap.add_argument('--tol', type=float, default=1e-10)
a = ap.parse_args()
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
scene = ['-options_file', os.path.join(root, 'input', 'dambreak.opts'), '-sph_dx', '0.0025', '-sph_max_steps',
         str(a.steps), '-sph_tfinal', '100', '-output_interval', '100', '-output_diag_interval', '100', '-quiet']


def run(np_, steps):
    out = os.path.join(a.out, f'list{steps}_np{np_}')
    cmd = ['mpirun', '-n', str(np_), '--oversubscribe', a.bin] + scene + ['-sph_list_steps', str(steps), '-output_dir', out]
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f'FAIL: {" ".join(cmd)} exited {r.returncode}\n{r.stdout}\n{r.stderr}')
    s = sphout.summary(out)
    snap = sphout.load_snapshot(sphout.snapshots(out)[-1])
    o = np.argsort(snap['GlobalID'])
    return snap['GlobalID'][o], snap['Coordinates'][o], s


ok = True
for n in [int(r) for r in a.ranks.split(',')]:
    g1, x1, s1 = run(n, 1)
    gk, xk, sk = run(n, 1000)
    if s1['steps'] != a.steps or sk['steps'] != a.steps or not np.array_equal(g1, gk):
        print(f'FAIL: {n} ranks: the runs made {s1["steps"]} and {sk["steps"]} steps of {a.steps}, or hold other particles')
        ok = False
        continue
    d = float(np.abs(x1 - xk).max())
    reuse = (sk['pair_list_reuses'] - s1['pair_list_reuses']) / max(1, a.steps)
    print(f'{n} ranks: kept list against one listed every step: largest position difference {d:.3g} m over '
          f'{a.steps} steps; {reuse:.2f} more reuses per step ({s1["pair_list_reuses"]} -> {sk["pair_list_reuses"]})')
    if not d <= a.tol:
        print(f'FAIL: {n} ranks: {d:.3g} m > {a.tol:g} m')
        ok = False
    if sk['pair_list_reuses'] <= s1['pair_list_reuses']:
        print(f'FAIL: {n} ranks: the list was never kept across steps: the test did not exercise it')
        ok = False
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
