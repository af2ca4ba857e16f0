#!/usr/bin/python3
"""Two builds of sphwave against each other, bit for bit: for a code move that must not change results. Runs four
cases that between them take every path of the step (the dam break: fixed walls and the vector loop; the piston
flume: a moving paddle, the kernel gradient correction with the Wendland kernel; the rolling tank: the turning frame's
body forces; the breaking wave: the damping-free flume with a free surface) at 1 and 3 ranks for --steps steps
with each binary, and requires the last snapshots' positions, velocities and densities to be identical.

  scripts/bitwise_compare.py BIN_A BIN_B [--steps 300] [--out /tmp/sphwave_bitwise] [--extra "-sph_simd false"]
      [--cases piston,dambreak]
"""
import argparse
import os
import subprocess
import sys

import numpy as np

import sphout

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('bin_a')
ap.add_argument('bin_b')
ap.add_argument('--steps', type=int, default=300)
ap.add_argument('--out', default='/tmp/sphwave_bitwise')
ap.add_argument('--extra', default='', help='options added to every case (e.g. to hold a loop both builds have)')
ap.add_argument('--cases', default='', help='comma-separated subset of the cases (default: all)')
a = ap.parse_args()
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
CASES = {
    'dambreak': ['-options_file', 'input/dambreak.opts', '-sph_dx', '0.004'],
    'piston': ['-options_file', 'input/piston.opts', '-sph_dx', '0.01'],
    'slosh_roll': ['-options_file', 'input/slosh_roll.opts', '-sph_dx', '0.02'],
    'breaking': ['-options_file', 'input/breaking.opts', '-sph_dx', '0.04'],
}
ok = True
for name, opts in CASES.items():
    if a.cases and name not in a.cases.split(','):
        continue
    opts = opts + a.extra.split()
    for np_ in (1, 3):
        snaps = []
        for tag, binary in (('a', a.bin_a), ('b', a.bin_b)):
            out = os.path.join(a.out, f'{name}_np{np_}_{tag}')
            cmd = ['mpirun', '-n', str(np_), '--oversubscribe', os.path.abspath(binary)] + opts + [
                '-sph_max_steps', str(a.steps), '-sph_tfinal', '100', '-output_interval', '100', '-output_dir', out, '-quiet']
            r = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
            if r.returncode != 0:
                sys.exit(f'FAIL: {" ".join(cmd)} exited {r.returncode}\n{r.stdout}{r.stderr}')
            s = sphout.load_snapshot(sphout.snapshots(out)[-1])
            o = np.argsort(s['GlobalID'])
            snaps.append({k: s[k][o] for k in ('GlobalID', 'Coordinates', 'Velocity', 'Density')})
        same = all(np.array_equal(snaps[0][k], snaps[1][k]) for k in snaps[0])
        ok &= same
        print(f'{name} at {np_} ranks, {a.steps} steps: {"bitwise the same" if same else "DIFFERENT"}')
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
