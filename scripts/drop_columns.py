#!/usr/bin/python3
"""Dropping columns (the seed's RESULTS): a single particle, a few (3 x 3) and a large column (input/drop_column.opts,
0.1 m x 0.2 m) dropped from rest 0.1 m above the bed, each with the options file's numerics and with the seed's own
scheme (input/seed_scheme.opts). Prints, for each, the restitution and rebound height ratio (sphout.rebound_ratio:
1 an elastic bounce, 0 a fluid that spreads), whether anything passed the boundary rows, and the wall time;
writes bench/drop_columns.csv and bench/drop_columns.png (the centroid's height against time).

  scripts/drop_columns.py [--np 2] [--out bench] [--bin build/sphwave]
"""
import argparse
import os
import subprocess
import time

import numpy as np

import sphout  # from this folder

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('--np', type=int, default=2)
ap.add_argument('--out', default=os.path.join(ROOT, 'bench'))
ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'sphwave'))
a = ap.parse_args()
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
opts = os.path.join(ROOT, 'input', 'drop_column.opts')
blocks = [('single particle', 0.005, 0.005), ('3 x 3 particles', 0.015, 0.015), ('column 20 x 40', 0.1, 0.2)]
schemes = [('drop_column.opts', []), ('seed scheme', ['-options_file', os.path.join(ROOT, 'input', 'seed_scheme.opts')])]
rows, curves = [], []
for bname, w, hgt in blocks:
    for sname, extra in schemes:
        outdir = os.path.join(a.out, 'drop', f'{bname.split()[0]}_{"seed" if extra else "opts"}')
        cmd = ['mpirun', '--oversubscribe', '-n', str(a.np), a.bin, '-options_file', opts] + extra + \
              ['-drop_width', f'{w:g}', '-drop_height', f'{hgt:g}', '-output_interval', '0', '-output_dir', outdir, '-quiet']
        t0 = time.time()
        r = subprocess.run(cmd, env=env, capture_output=True, text=True)
        wall = time.time() - t0
        d = sphout.read_csv(os.path.join(outdir, 'drop.csv'))
        ratio, e, tc = sphout.rebound_ratio(d['t'], d['y_min'], d['vy_mean'])
        s = sphout.summary(outdir)
        dx = s['parameters']['dx']
        status = 'ok' if r.returncode == 0 else 'failed: ' + str(s.get('failure', r.stderr.strip()[-200:]))[:100]
        rows.append(dict(block=bname, scheme=sname, fluid=int(d['n_fluid'][0]), restitution=e, rebound_ratio=ratio,
                         lowest_m=float(d['y_min'].min()), passed_rows='yes' if d['y_min'].min() < -0.5 * dx else 'no',
                         lost=int(d['n_fluid'][0] - d['n_fluid'][-1]), wall_s=wall, status=status))
        curves.append((bname, sname, d['t'], d['y_centroid']))
        print(f'{bname:16s} {sname:17s} {rows[-1]["fluid"]:4d} fluid: restitution {e:.3f}, rebound height ratio {ratio:.3f}, '
              f'lowest particle {rows[-1]["lowest_m"]:+.4f} m, through the rows: {rows[-1]["passed_rows"]}, lost {rows[-1]["lost"]}, '
              f'{wall:.1f} s, {status}', flush=True)
sphout.write_rows(os.path.join(a.out, 'drop_columns.csv'), rows)
try:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for bname, sname, t, y in curves:
        ax.plot(t, y, '-' if sname.endswith('opts') else '--', label=f'{bname}, {sname}')
    ax.set_xlabel('t (s)')
    ax.set_ylabel('centroid height (m)')
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'drop_columns.png'), dpi=120)
    print(f'wrote {os.path.join(a.out, "drop_columns.csv")} and drop_columns.png')
except ImportError:
    print(f'wrote {os.path.join(a.out, "drop_columns.csv")} (no matplotlib: no plot)')
