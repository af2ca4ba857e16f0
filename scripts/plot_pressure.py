#!/usr/bin/python3
"""Pressure records of one or more runs as a PNG: p / (rho0 g H) against t at the chosen probes, one panel per
probe, one line per run (H: the scheme's representative depth, the column height of a dam break), and the force
on a body (forces.csv) in a last panel when the runs have one.

  scripts/plot_pressure.py OUTDIR [OUTDIR ...] [--y 0.003,0.015,0.03,0.08] [--x X] [--body end_wall] [--png FILE]

--y picks the probes by height (m), --x by abscissa (default: the rightmost probes, the end wall); the PNG goes to
the first OUTDIR as pressure.png unless --png says otherwise.
"""
import argparse
import os
import re

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import sphout  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('outdirs', nargs='+')
ap.add_argument('--y', default='0.003,0.015,0.03,0.08')
ap.add_argument('--x', type=float, default=None)
ap.add_argument('--body', default='end_wall')
ap.add_argument('--png', default=None)
a = ap.parse_args()
ys = [float(v) for v in a.y.split(',')]
fig, axes = plt.subplots(len(ys) + 1, 1, figsize=(9, 2.2 * (len(ys) + 1)), sharex=True)
for d in a.outdirs:
    s = sphout.summary(d)
    par = s['parameters']
    pgh = par['rho0'] * par['g'] * par['H']
    p = sphout.read_csv(os.path.join(d, 'probes.csv'))
    pos = {n: tuple(float(v) for v in re.match(r'p_Pa_at_x_(.+)_y_(.+)_m', n).groups()) for n in p if n != 't_s'}
    x = a.x if a.x is not None else max(xy[0] for xy in pos.values())
    label = f"{os.path.basename(os.path.normpath(d))}: dx {par['dx']:g} m, {s['ranks']} ranks, {s['wall_seconds']:.0f} s"
    for ax, y in zip(axes, ys):
        name = min(pos, key=lambda n: abs(pos[n][0] - x) + abs(pos[n][1] - y))
        ax.plot(p['t_s'], p[name] / pgh, lw=0.7, label=label)
        ax.set_ylabel(f'p/(rho0 g H)\ny = {pos[name][1]:g} m')
    fpath = os.path.join(d, 'forces.csv')
    if os.path.exists(fpath):
        f = sphout.read_csv(fpath)
        col = f'Fx_{a.body}_N_per_m'
        if col in f:
            axes[-1].plot(f['t_s'], f[col] / (pgh * par['H']), lw=0.7, label=label)
axes[-1].set_ylabel(f'Fx {a.body}\n/(rho0 g H^2)')
axes[-1].set_xlabel('t (s)')
axes[0].legend(fontsize=7)
for ax in axes:
    ax.grid(alpha=0.3)
fig.tight_layout()
png = a.png or os.path.join(a.outdirs[0], 'pressure.png')
fig.savefig(png, dpi=120)
print(f'wrote {png}')
