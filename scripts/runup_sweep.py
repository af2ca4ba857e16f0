#!/usr/bin/python3
"""Solitary-wave run-up on a plane beach (default the 1:19.85 beach of Synolakis 1987) for a list of H/d.

Each wave is placed in the basin (crest --tail/k from the left wall, 3.8/k by default so its tail starts at
eta/H = 0.002), its front tail at the beach toe; the beach rises well above the run-up the law predicts. The measured maximum run-up R/d
(runup.csv) is printed next to Synolakis' law R/d = 2.831 sqrt(cot beta) (H/d)^(5/4), valid only where the wave
does not break (H/d < 0.8183 (cot beta)^(-10/9)), and next to his measurements (tests/data). Writes
bench/runup_cot<cot>_dpd<N>.csv and .png, with wall times.

  scripts/runup_sweep.py [--hd 0.02,0.04,0.1,0.3] [--cot 19.85] [--depth 0.1] [--dpd 20] [--np 2]
      [--tail 3.8] [--after 3] [--extra "-sph_kgc -sph_hcoef 2"]
"""
import argparse
import os
import subprocess
import time

import numpy as np

import sphout  # from this folder

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('--hd', default='0.02,0.04,0.1,0.3')
ap.add_argument('--cot', type=float, default=19.85)
ap.add_argument('--depth', type=float, default=0.1)
ap.add_argument('--dpd', type=float, default=20)
ap.add_argument('--np', type=int, default=2)
ap.add_argument('--alpha', type=float, default=0.01)
ap.add_argument('--delta', type=float, default=0.1)
ap.add_argument('--tail', type=float, default=3.8, help='crest at tail/k from the left wall, toe at 2 tail/k (1)')
ap.add_argument('--after', type=float, default=3.0, help='run on for after * d cot / sqrt(g d) once the crest is at the toe (1)')
ap.add_argument('--extra', default='')
ap.add_argument('--out', default=os.path.join(ROOT, 'bench'))
a = ap.parse_args()

g, d, cot = 9.81, a.depth, a.cot
dx = d / a.dpd
os.makedirs(a.out, exist_ok=True)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
lab = sphout.read_csv(os.path.join(ROOT, 'tests', 'data', 'synolakis_1987_runup_nonbreaking.csv'))
hd_break = 0.8183 * cot ** (-10 / 9)
rows = []
for hd in [float(v) for v in a.hd.split(',')]:
    H = hd * d
    k = np.sqrt(3 * H / (4 * d ** 3))
    c = np.sqrt(g * (d + H))
    law = 2.831 * np.sqrt(cot) * hd ** 1.25
    x0 = a.tail / k
    toe = np.ceil((x0 + a.tail / k) / dx) * dx
    ytop = d + max(3 * law * d, 0.5 * d)
    L = np.ceil((toe + ytop * cot) / dx) * dx
    tend = (toe - x0) / c + a.after * d * cot / np.sqrt(g * d)
    outdir = os.path.join(a.out, f'runup_cot{cot:g}_hd{hd:g}_dpd{a.dpd:g}' + ('_kgc' if '-sph_kgc' in a.extra else ''))
    cmd = ['mpirun', '--oversubscribe', '-n', str(a.np), os.path.join(ROOT, 'build', 'sphwave'), '-scene', 'flume',
           '-tank_length', f'{L:.6g}', '-tank_height', f'{ytop + d:.6g}', '-tank_depth', f'{d:g}', '-sph_dx', f'{dx:.6g}',
           '-beach_toe', f'{toe:.6g}', '-beach_cot', f'{cot:g}', '-solitary_hd', f'{hd:g}', '-solitary_x', f'{x0:.6g}',
           '-sph_alpha', f'{a.alpha:g}', '-sph_delta', f'{a.delta:g}', '-sph_tfinal', f'{tend:.6g}',
           '-measure_interval', f'{0.02 * np.sqrt(d / g):.6g}', '-output_dir', outdir, '-quiet'] + a.extra.split()
    print(f'H/d = {hd:g}: toe {toe:.3f} m, tank {L:.3f} m, t = {tend:.2f} s ({"non-breaking" if hd < hd_break else "breaking"} by H/d < {hd_break:.4f})', flush=True)
    t0 = time.time()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    wall = time.time() - t0
    s = sphout.summary(outdir)
    ru = sphout.read_csv(os.path.join(outdir, 'runup.csv'))
    R = np.nanmax(ru['max_runup_m'])
    rows.append(dict(H_d=hd, R_d=R / d, R_d_law=law, law_error_pct=(R / d / law - 1) * 100, breaking=int(hd >= hd_break),
                     d_over_dx=a.dpd, R_over_dx=R / dx, fluid=s['fluid_particles'], ranks=a.np, wall_s=wall))
    r = rows[-1]
    print(f'   max run-up R/d = {r["R_d"]:.4f} (law {law:.4f}, {r["law_error_pct"]:+.1f} %), R = {r["R_over_dx"]:.1f} dx; {r["fluid"]} fluid, {wall:.0f} s wall on {a.np} ranks', flush=True)
tag = f'runup_cot{cot:g}_dpd{a.dpd:g}' + ('_kgc' if '-sph_kgc' in a.extra else '')
sphout.write_rows(os.path.join(a.out, tag + '.csv'), rows)
try:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    hh = np.geomspace(0.004, max(0.5, max(r['H_d'] for r in rows)), 100)
    ax.loglog(hh, 2.831 * np.sqrt(cot) * hh ** 1.25, 'k-', label='Synolakis law (non-breaking)')
    if abs(cot - 19.85) < 1e-9:
        ax.loglog(lab['H_d'], lab['R_d'], 'ks', mfc='none', label='Synolakis 1987, measured')
    ax.loglog([r['H_d'] for r in rows], [r['R_d'] for r in rows], 'ro', label=f'sphwave, d/dx = {a.dpd:g}')
    ax.axvline(hd_break, color='0.6', ls='--')
    ax.set_xlabel('H/d')
    ax.set_ylabel('R/d')
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, tag + '.png'), dpi=100)
except ImportError:
    pass
print(f'wrote {os.path.join(a.out, tag + ".csv")}')
