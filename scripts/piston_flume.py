#!/usr/bin/python3
"""A shipped paddle file in a flume 4.2 wavelengths long: how much of the wave's height survives 1, 2 and 3
wavelengths down it, and how much particle noise the scheme leaves.

Runs sphwave with an options file (default input/piston.opts) in a 2.64 m flume whose last wavelength is a damping
zone (-tank_length 2.64 -tank_damping_length 0.6283) to 7.5 s, gauges at 1, 2 and 3 wavelengths; fits the first
harmonic at each gauge from the ramped front (at the group velocity) plus one period to the end, against the
-wavemaker_height the file asks for (Biesel's transfer sets the stroke). Also reports the kinetic energy at 2, 4 and
7.5 s (linear theory's wave over the 2 m before the zone: about 0.12 J/m), the part of it in velocities off their
2 cm cell's mean in the last snapshot (particle noise), the steps, the wall guard's events and the wall time.
Appends a row to bench/piston_flume.csv.

  scripts/piston_flume.py [--opts input/piston.opts] [--np 2] [--tag NAME] [--extra "-sph_dx 0.005"] [--reuse]
      [--bin build/sphwave]
"""
import argparse
import os
import shlex
import subprocess
import time

import numpy as np

import sphout  # from this folder

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FLUME = ['-tank_length', '2.64', '-tank_damping_length', '0.6283', '-sph_tfinal', '7.5',
         '-gauge_x', '0.6283,1.2566,1.885', '-output_interval', '2.5']

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('--opts', default=os.path.join(ROOT, 'input', 'piston.opts'))
ap.add_argument('--np', type=int, default=2)
ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'sphwave'))
ap.add_argument('--tag', default='shipped')
ap.add_argument('--extra', default='', help='options after the file\'s and the flume\'s')
ap.add_argument('--out', default=os.path.join(ROOT, 'bench'))
ap.add_argument('--reuse', action='store_true', help='analyse the output of an earlier run of this tag')
a = ap.parse_args()

outdir = os.path.join(a.out, 'piston_flume_' + a.tag)
if not a.reuse:
    os.makedirs(a.out, exist_ok=True)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    cmd = (['mpirun', '--oversubscribe', '-n', str(a.np), os.path.abspath(a.bin), '-options_file', a.opts]
           + FLUME + shlex.split(a.extra) + ['-output_dir', outdir, '-quiet'])
    print(' '.join(cmd), flush=True)
    t0 = time.time()
    subprocess.run(cmd, check=True, env=env)
    print(f'{time.time() - t0:.0f} s', flush=True)

run = sphout.summary(outdir)
opts = sphout.run_options(outdir)
d, g = sphout.still_depth(run), run['parameters']['g']
T = sphout.option(opts, 'wavemaker_period', float)
H = sphout.option(opts, 'wavemaker_height', float)
ramp = sphout.option(opts, 'wavemaker_ramp', float, -1.0)
ramp = 2 * T if ramp < 0 else ramp
k, lam, cg = sphout.linear_wave(T, d, g)
gz = sphout.read_csv(os.path.join(outdir, 'gauges.csv'))
t = gz['t_s']
errs = []
for name, eta in gz.items():
    if name == 't_s':
        continue
    x = sphout.gauge_x(name)
    sel = (t >= ramp + x / cg + T) & np.isfinite(eta)
    h, _ = sphout.first_harmonic(t[sel], eta[sel], T)
    errs.append((x / lam, 100 * (h / H - 1)))

diag = sphout.read_csv(os.path.join(outdir, 'diagnostics.csv'))
ke = [diag['kinetic_J_per_m'][np.argmin(abs(diag['t_s'] - tt))] for tt in (2.0, 4.0, 7.5)]

snap = sphout.load_snapshot(sphout.snapshots(outdir)[-1])
fluid = snap['Kind'].ravel() == 0
X, V = snap['Coordinates'][fluid, :2], snap['Velocity'][fluid, :2]
cell = np.floor(X / 0.02).astype(np.int64)
_, inv = np.unique(cell[:, 0] * 100000 + cell[:, 1], return_inverse=True)
n = np.bincount(inv)
mean = np.stack([np.bincount(inv, V[:, c]) / n for c in range(2)], axis=1)
m = run['parameters']['rho0'] * run['parameters']['dx'] ** 2
noise = 0.5 * m * ((V - mean[inv]) ** 2).sum()

print(f"{a.tag}: d/dx {d / run['parameters']['dx']:.0f}, first harmonic against Biesel at "
      + ' / '.join(f'{x:.0f}' for x, _ in errs) + ' wavelengths: ' + ' / '.join(f'{e:+.1f}' for _, e in errs) + ' %')
print(f"  kinetic energy at 2 / 4 / 7.5 s: {ke[0]:.3f} / {ke[1]:.3f} / {ke[2]:.3f} J/m, noise at {snap['Time']:.1f} s "
      f"{noise:.3f} J/m; {run['steps']} steps, {run['wall_guarded']} guard events, {run['wall_seconds']:.0f} s at "
      f"{run['ranks']} ranks")
csv = os.path.join(a.out, 'piston_flume.csv')
new = not os.path.exists(csv)
with open(csv, 'a') as f:
    if new:
        f.write('tag,dpd,err_1,err_2,err_3,ke_2s,ke_4s,ke_7p5s,noise_J_per_m,steps,guard,wall_s,ranks,extra\n')
    f.write(f"{a.tag},{d / run['parameters']['dx']:.0f}," + ','.join(f'{e:.2f}' for _, e in errs[:3])
            + f",{ke[0]:.4f},{ke[1]:.4f},{ke[2]:.4f},{noise:.4f},{run['steps']},{run['wall_guarded']},"
            f"{run['wall_seconds']:.0f},{run['ranks']},\"{a.extra}\"\n")
