#!/usr/bin/python3
"""Periodic paddle waves against Biesel's linear wavemaker theory over a range of k d.

For each k d the script picks the period from the dispersion relation, a tank long enough that the reflection
from the end wall reaches the farthest gauge only after the measuring window, gauges at 1, 1.5 and 2 wavelengths
from the paddle (or, with --damping, a tank that ends in a damping zone from half a wavelength past the last
gauge), runs sphwave, and measures the first-harmonic wave height over the window (after the ramped front has
passed at the group velocity), and also the crest-to-trough height of the phase-averaged wave (the two differ
where the second harmonic is strong, k d = 0.5 at H/d = 0.1). Prints and writes bench/paddle_<paddle>.csv and .png
with the wall time next to the error. --reuse analyses a finished run's output instead of running it.

  scripts/paddle_sweep.py [--paddle piston|flap] [--kd 0.5,1,1.5,2] [--dpd 20] [--hd 0.1] [--np 2]
      [--alpha 0.01] [--delta 0.1] [--damping 1] [--extra "-sph_hcoef 1.5"] [--reuse]
"""
import argparse
import json
import os
import subprocess
import time

import numpy as np

import sphout  # from this folder

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('--paddle', choices=['piston', 'flap'], default='piston')
ap.add_argument('--kd', default='0.5,1,1.5,2')
ap.add_argument('--depth', type=float, default=0.1)
ap.add_argument('--dpd', type=float, default=20, help='depth over particle spacing')
ap.add_argument('--hd', type=float, default=0.1, help='wave height over depth (capped at steepness H/L = 0.03)')
ap.add_argument('--np', type=int, default=2)
ap.add_argument('--alpha', type=float, default=0.01)
ap.add_argument('--delta', type=float, default=0.1)
ap.add_argument('--damping', type=float, default=0,
                help='damping zone at the far end, in wavelengths (0: none, and a tank long enough that the end wall\'s '
                     'reflection arrives after the window); the zone starts half a wavelength past the last gauge')
ap.add_argument('--extra', default='')
ap.add_argument('--out', default=os.path.join(ROOT, 'bench'))
ap.add_argument('--reuse', action='store_true', help='analyse the output of a finished run (summary.json present) again')
a = ap.parse_args()

g, d = 9.81, a.depth
dx = d / a.dpd
os.makedirs(a.out, exist_ok=True)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
ref = sphout.read_csv(os.path.join(ROOT, 'tests', 'data', 'biesel_transfer_functions_computed.csv'))
rows = []
for kd in [float(v) for v in a.kd.split(',')]:
    k = kd / d
    T = 2 * np.pi / np.sqrt(g * k * np.tanh(kd))
    _, lam, cg = sphout.linear_wave(T, d, g)
    H = min(a.hd * d, 0.03 * lam)
    hs = np.interp(kd, ref['kh'], ref['HS_piston' if a.paddle == 'piston' else 'HS_flap'])
    S = H / hs
    ramp = 2 * T
    xs = [1.0 * lam, 1.5 * lam, 2.0 * lam]
    t1 = ramp + xs[-1] / cg + 4 * T
    if a.damping > 0:
        L = np.ceil((xs[-1] + (0.5 + a.damping) * lam) / dx) * dx
    else:
        L = np.ceil((t1 * cg + xs[-1]) / 2 / dx + 4) * dx
    damping = ['-tank_damping_length', f'{a.damping * lam:.6g}'] if a.damping > 0 else []
    outdir = os.path.join(a.out, f'paddle_{a.paddle}_kd{kd:g}_dpd{a.dpd:g}' + (f'_damp{a.damping:g}' if a.damping > 0 else ''))
    cmd = ['mpirun', '--oversubscribe', '-n', str(a.np), os.path.join(ROOT, 'build', 'sphwave'), '-scene', 'flume',
           '-tank_length', f'{L:.6g}', '-tank_height', f'{2.5 * d:.6g}', '-tank_depth', f'{d:g}', '-sph_dx', f'{dx:.6g}',
           '-wavemaker', a.paddle, '-wavemaker_period', f'{T:.8g}', '-wavemaker_stroke', f'{S:.8g}',
           '-wavemaker_ramp', f'{ramp:.8g}', '-sph_alpha', f'{a.alpha:g}', '-sph_delta', f'{a.delta:g}',
           '-sph_tfinal', f'{t1:.6g}', '-gauge_x', ','.join(f'{x:.6g}' for x in xs), '-measure_interval', f'{T / 40:.6g}',
           '-output_dir', outdir, '-quiet'] + damping + a.extra.split()
    print(f'k d = {kd:g}: T = {T:.4f} s, wavelength {lam:.4f} m, H = {H * 1e3:.2f} mm, stroke {S * 1e3:.2f} mm, tank {L:.3f} m, t = {t1:.2f} s', flush=True)
    if a.reuse and os.path.exists(os.path.join(outdir, 'summary.json')):
        s = sphout.summary(outdir)
        wall = s['wall_seconds']
    else:
        t0 = time.time()
        subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
        wall = time.time() - t0
        s = sphout.summary(outdir)
    gz = sphout.read_csv(os.path.join(outdir, 'gauges.csv'))
    t = gz['t_s']
    for name, eta in gz.items():
        if name == 't_s':
            continue
        x = sphout.gauge_x(name)
        sel = (t >= ramp + x / cg + T) & (t <= t1) & np.isfinite(eta)
        Hm, Tm = sphout.first_harmonic(t[sel], eta[sel], T)
        Hp = sphout.phase_averaged_height(t[sel], eta[sel], T)
        rows.append(dict(kd=kd, x_over_L=x / lam, H_theory_mm=H * 1e3, H_mm=Hm * 1e3, error_pct=(Hm / H - 1) * 100,
                         H_crest_trough_mm=Hp * 1e3, crest_trough_error_pct=(Hp / H - 1) * 100,
                         period_error_pct=(Tm / T - 1) * 100, d_over_dx=a.dpd, fluid=s['fluid_particles'],
                         ranks=a.np, wall_s=wall))
        r = rows[-1]
        print(f'   gauge {r["x_over_L"]:.1f} wavelengths: first harmonic H = {r["H_mm"]:.3f} mm ({r["error_pct"]:+.1f} %), crest to trough {r["H_crest_trough_mm"]:.3f} mm ({r["crest_trough_error_pct"]:+.1f} %), period {r["period_error_pct"]:+.2f} %; {r["fluid"]} fluid particles, {wall:.0f} s wall on {a.np} ranks', flush=True)
csv = os.path.join(a.out, f'paddle_{a.paddle}_dpd{a.dpd:g}.csv')
sphout.write_rows(csv, rows)
try:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for xl in sorted({r['x_over_L'] for r in rows}):
        sel = [r for r in rows if r['x_over_L'] == xl]
        ax.plot([r['kd'] for r in sel], [r['error_pct'] for r in sel], 'o-', label=f'{xl:.1f} wavelengths')
    ax.axhspan(-10, 10, color='0.9')
    ax.set_xlabel('k d')
    ax.set_ylabel('H / H_Biesel - 1 (%)')
    ax.set_title(f'{a.paddle}, d/dx = {a.dpd:g}')
    ax.legend()
    fig.tight_layout()
    fig.savefig(csv[:-4] + '.png', dpi=100)
except ImportError:
    pass
print(f'wrote {csv}')
