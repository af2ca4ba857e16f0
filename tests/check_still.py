#!/usr/bin/python3
"""Still water must stay still: max |v| < 2 % of sqrt(gH) at every diagnostics row, no particle through a wall,
and the pressure of the lowest fluid row within 3 % of hydrostatic rho0 g (H - y) in the last snapshot.
Usage: PYTHONPATH=scripts tests/check_still.py OUTDIR [--vtol 0.02] [--ptol 0.03]"""
import argparse
import os
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('outdir')
ap.add_argument('--vtol', type=float, default=0.02)
ap.add_argument('--ptol', type=float, default=0.03)
a = ap.parse_args()

s = sphout.summary(a.outdir)
par = s['parameters']
H, dx, g, rho0 = par['H'], par['dx'], par['g'], par['rho0']
diag = sphout.read_csv(os.path.join(a.outdir, 'diagnostics.csv'))
vref = np.sqrt(g * H)
vmax = diag['max_speed_m_s'].max()
leaked = diag['leaked_particles'].max()
snap = sphout.load_snapshot(sphout.snapshots(a.outdir)[-1])
x, y = snap['Coordinates'][:, 0], snap['Coordinates'][:, 1]
fluid = snap['Kind'] == 0
L = x[fluid].max() + 0.5 * dx
# lowest row, away from the side walls' corners
row = fluid & (y < dx) & (x > 3 * dx) & (x < L - 3 * dx)
p = snap['Pressure'][row]
phyd = rho0 * g * (H - y[row])
mean_err = abs(p.mean() / phyd.mean() - 1)
max_err = np.abs(p / phyd - 1).max()
print(f"still water: t = {snap['Time']:.3f} s, H = {H} m, dx = {dx} m (H/dx = {H / dx:.0f}), {s['ranks']} ranks, "
      f"{s['wall_seconds']:.1f} s wall")
print(f"  max |v| / sqrt(gH) = {vmax / vref:.4f} (limit {a.vtol}); leaked particles {leaked:.0f}")
print(f"  bed row pressure / hydrostatic - 1: mean {mean_err:.4f}, worst particle {max_err:.4f} (limit {a.ptol} on the mean)")
ok = vmax < a.vtol * vref and mean_err < a.ptol and leaked == 0 and row.sum() > 5
print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
sys.exit(0 if ok else 1)
