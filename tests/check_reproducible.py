#!/usr/bin/python3
"""-sph_reproducible: the particle state is the same, byte for byte, at any rank count. Runs a scene (default the
dam break of input/dambreak.opts at a coarser spacing, with diffusion, viscosity and extrapolated walls) for
--steps steps at each rank count, then compares position, velocity and density of every particle (matched by
global id) of the last snapshot with the 1-rank run's, bit for bit. Prints the wall time of each run and, for the
record, how far the default mode's runs drift apart over the same steps (not checked: round-off may or may not
show within a given run).

Usage: PYTHONPATH=scripts tests/check_reproducible.py BIN OUTDIR [--ranks 1,2,3,4] [--steps 2000]
       [--opts dambreak.opts] [--dx 0.0025] [--default-mode] [--options ...] (more solver options after --options)"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('bin')
ap.add_argument('out')
ap.add_argument('--ranks', default='1,2,3,4')
ap.add_argument('--steps', type=int, default=2000)
ap.add_argument('--opts', default='dambreak.opts', help="options file in input/; 'none': the scene is all in --options")
ap.add_argument('--dx', default='0.0025', help='-sph_dx')
ap.add_argument('--default-mode', action='store_true', help='also run the default mode at 1 and 3 ranks, for the record')
ap.add_argument('--options', nargs=argparse.REMAINDER, default=[])
a = ap.parse_args()
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
scene = (['-options_file', os.path.join(root, 'input', a.opts), '-sph_dx', a.dx] if a.opts != 'none' else []) + a.options + [
    '-sph_max_steps', str(a.steps), '-sph_tfinal', '100', '-output_interval', '100', '-output_diag_interval', '100', '-quiet']


def run(np_, tag, extra):
    out = os.path.join(a.out, f'{tag}_np{np_}')
    cmd = ['mpirun', '-n', str(np_), '--oversubscribe', a.bin] + scene + extra + ['-output_dir', out]
    t0 = time.time()
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    wall = time.time() - t0
    if r.returncode != 0:
        sys.exit(f'FAIL: {" ".join(cmd)} exited {r.returncode}\n{r.stdout}\n{r.stderr}')
    s = sphout.summary(out)
    snap = sphout.load_snapshot(sphout.snapshots(out)[-1])
    order = np.argsort(snap['GlobalID'])
    state = {k: np.ascontiguousarray(snap[k][order]) for k in ('GlobalID', 'Coordinates', 'Velocity', 'Density')}
    print(f'{tag} at {np_} ranks: {s["steps"]} steps to t = {snap["Time"]:.6g} s in {s["wall_seconds"]:.2f} s of '
          f'stepping ({wall:.1f} s wall)')
    return state, s


def differences(ref, other):
    """Particles whose position, velocity or density differ in any bit; largest position difference."""
    if not np.array_equal(ref['GlobalID'], other['GlobalID']):
        return None, None
    bad = np.zeros(len(ref['GlobalID']), bool)
    for k in ('Coordinates', 'Velocity', 'Density'):
        a_, b_ = ref[k].view(np.uint64), other[k].view(np.uint64)
        bad |= (a_ != b_).reshape(len(bad), -1).any(axis=1)
    return int(bad.sum()), float(np.abs(ref['Coordinates'] - other['Coordinates']).max())


ranks = [int(r) for r in a.ranks.split(',')]
ok = True
ref, ref_sum = run(ranks[0], 'reproducible', ['-sph_reproducible'])
if ref_sum['steps'] != a.steps:
    sys.exit(f'FAIL: the run made {ref_sum["steps"]} steps, not {a.steps}')
for n in ranks[1:]:
    st, _ = run(n, 'reproducible', ['-sph_reproducible'])
    nbad, dmax = differences(ref, st)
    if nbad is None:
        print(f'FAIL: {n} ranks: not the same particles as {ranks[0]} rank(s)')
        ok = False
    elif nbad:
        print(f'FAIL: {n} ranks: {nbad} of {len(ref["GlobalID"])} particles differ from {ranks[0]} rank(s) '
              f'(largest position difference {dmax:.3g} m)')
        ok = False
    else:
        print(f'ok: {n} ranks equal {ranks[0]} rank(s) bit for bit ({len(ref["GlobalID"])} particles, '
              f'{a.steps} steps)')
if a.default_mode:
    d1, _ = run(ranks[0], 'default', [])
    for n in ranks[1:]:
        dn, _ = run(n, 'default', [])
        nbad, dmax = differences(d1, dn)
        print(f'default mode, {n} against {ranks[0]} ranks: {nbad} particles differ, largest position difference '
              f'{dmax:.3g} m')
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
