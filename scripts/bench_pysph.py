#!/usr/bin/python3
"""The speed issue's side-by-side case against PySPH, on this machine, in one sitting: PySPH 1.0b2's
examples/dam_break_2d.py (WCSPH, serial, --alpha 0.1, to 0.7 s) and this code's small case of
scripts/bench_throughput.py (the seed's scheme with -sph_alpha 0.1, 1 rank) at the same particle spacing. Prints
each one's wall time of the run, steps, fluid particle-steps per second, the ratio, and each front's mean
Z/Z_MM - 1 over the Martin & Moyce points with 1 <= T <= 2.5 (tests/data/martin_moyce_1952_n2_a2.25in.csv; PySPH's
front is its own post-processing, max x of the fluid, sampled every --pfreq steps).

PySPH goes into a virtual environment (--venv, made on first use with pip: numpy < 2, Cython < 3, PySPH 1.0b2; the
newer numpy 2 and Cython 3 build a PySPH that crashes at its first step). At dx 0.015 m, the issue's spacing,
PySPH 1.0b2 built that way crashes in its linked-list neighbour search on this machine (with --nnps sfc its time
step collapses to 2e-6 s); at its default 0.03 m it runs, so that is the default here.

--scheme breaking runs both with the scheme of input/breaking.opts instead, alpha 0.01 and density diffusion 0.1
on: PySPH's WCSPH with --alpha 0.01 --delta-sph (its delta-SPH term, delta 0.1), this code with the default scheme as
breaking.opts runs it (no seed_scheme.opts: walls by continuity, diffusion with its hydrostatic part) and -sph_alpha 0.01 -sph_delta 0.1.
PySPH has no breaking-wave scene, so the dam break carries the comparison of the scheme's cost.

  scripts/bench_pysph.py [--dx 0.03] [--scheme seed|breaking] [--bin build/sphwave] [--venv /tmp/pysph-venv]
      [--out bench/pysph]
"""
import argparse
import os
import subprocess
import sys

import numpy as np

import sphout  # from this folder

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('--dx', type=float, default=0.03)
ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'sphwave'))
ap.add_argument('--venv', default='/tmp/pysph-venv')
ap.add_argument('--out', default=os.path.join(ROOT, 'bench', 'pysph'))
ap.add_argument('--pfreq', type=int, default=50)
ap.add_argument('--scheme', choices=['seed', 'breaking'], default='seed')
a = ap.parse_args()
os.makedirs(a.out, exist_ok=True)
py = os.path.join(a.venv, 'bin', 'python')
if not os.path.exists(py):
    subprocess.run(['python3', '-m', 'venv', a.venv], check=True)
    subprocess.run([os.path.join(a.venv, 'bin', 'pip'), 'install', '-q', 'numpy<2', 'cython<3', 'mako', 'cyarray',
                    'compyle', 'beaker', 'setuptools', 'wheel'], check=True)
    subprocess.run([os.path.join(a.venv, 'bin', 'pip'), 'install', '-q', '--no-build-isolation', 'pysph==1.0b2'], check=True)
example = subprocess.run([py, '-c', 'import pysph.examples.dam_break_2d as m; print(m.__file__)'], check=True,
                         capture_output=True, text=True).stdout.strip()

ref = sphout.read_csv(os.path.join(ROOT, 'tests', 'data', 'martin_moyce_1952_n2_a2.25in.csv'))
sel = (ref['T'] >= 1) & (ref['T'] <= 2.5)


def front(T, Z):
    return float(np.mean(np.interp(ref['T'][sel], T, Z) / ref['Z'][sel] - 1) * 100)


# PySPH: its own timer ("Run took"), its step count from the last output's iteration, its front from results.npz
pdir = os.path.join(a.out, f'pysph_{a.scheme}')
ALPHA = '0.1' if a.scheme == 'seed' else '0.01'
PYSPH_SCHEME = [] if a.scheme == 'seed' else ['--delta-sph', '--delta', '0.1']
OURS = (['-options_file', os.path.join(ROOT, 'input', 'seed_scheme.opts')] if a.scheme == 'seed' else ['-sph_delta', '0.1'])
p = subprocess.run([py, example, '--dx', str(a.dx), '--alpha', ALPHA, '--tf', '0.7', '--scheme', 'wcsph',
                    '--no-openmp', '-d', pdir, '--pfreq', str(a.pfreq)] + PYSPH_SCHEME, capture_output=True, text=True)
# its post-processing writes results.npz, then plots, which needs matplotlib in the venv: a failure after the
# results are written is not one of the run
if 'Run took' not in p.stdout or not os.path.exists(os.path.join(pdir, 'results.npz')):
    sys.exit(f'bench_pysph.py: PySPH failed ({p.returncode}):\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}')
tp = float([l for l in p.stdout.splitlines() if 'Run took' in l][-1].split()[2])
nf = int([l for l in p.stdout.splitlines() if 'fluid:' in l][0].split()[1])
res = np.load(os.path.join(pdir, 'results.npz'))
last = sorted(x for x in os.listdir(pdir) if x.startswith('dam_break_2d_') and x.endswith('.npz'))[-1]
steps_p = int(last[len('dam_break_2d_'):-4])
fp = front(res['t'], res['x_max'])

# this code
sdir = os.path.join(a.out, f'sphwave_{a.scheme}')
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
subprocess.run([a.bin, '-scene', 'dambreak', '-dambreak_width', '1', '-dambreak_height', '2', '-tank_length', '4',
                '-tank_height', '4', '-sph_dx', str(a.dx)] + OURS + [
                '-sph_alpha', ALPHA, '-sph_tfinal', '0.7', '-output_interval', '0', '-output_diag_interval', '0.01',
                '-output_dir', sdir, '-quiet'], check=True, env=env, capture_output=True)
s = sphout.summary(sdir)
fr = sphout.read_csv(os.path.join(sdir, 'front.csv'))
fs = front(fr['T'], fr['Z'])
ts = s['wall_seconds']
print(f'dx {a.dx} m, to t = 0.7 s, alpha {ALPHA}' + (', density diffusion 0.1' if a.scheme == 'breaking' else '') + ', 1 core')
print(f'PySPH 1.0b2   {nf:6d} fluid  {steps_p:6d} steps  {tp:7.2f} s  {nf * steps_p / tp / 1e6:5.2f} M/s  front {fp:+.1f} %')
print(f'sphwave       {s["fluid_particles"]:6d} fluid  {s["steps"]:6d} steps  {ts:7.2f} s  '
      f'{s["fluid_particle_steps_per_second"] / 1e6:5.2f} M/s  front {fs:+.1f} %  (sums: {s["pair_sums"]})')
print(f'ratio: {tp / ts:.2f} x in wall time, {s["fluid_particle_steps_per_second"] / (nf * steps_p / tp):.2f} x in particle-steps per second')
