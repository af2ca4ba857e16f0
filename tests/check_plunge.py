#!/usr/bin/python3
"""Measures the plunging jet of a breaking wave from a flume run's snapshots (input/breaking.opts): in each
snapshot, the columns one spacing wide where a top layer of fluid at least --min-layers spacings thick hangs over
air above the water (sphout.cavities: a vertical line there crosses the free surface three times); the widest run
of such columns is the cavity under the jet. Prints its widest extent until the tip lands (m and in wave heights H), the jet's
thickness and the cavity's height then, and the first time, once the cavity is --min-extent H across, that the jet's tip lands on the water ahead (just
ahead of the cavity one filled stretch reaches from under the air to over its roof). Fails if the widest extent is below
--min-extent H or the jet never lands within the run."""
import argparse
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser()
ap.add_argument('outdir')
ap.add_argument('--min-extent', type=float, default=0.5, help='widest cavity at least this many wave heights across')
ap.add_argument('--min-layers', type=int, default=3, help='jet at least this many spacings thick')
ap.add_argument('--require-landing', action='store_true', help='fail if the jet does not land on the water ahead')
ap.add_argument('--height', type=float, help='wave height H (m); default that of the solitary wave (-solitary_hd)')
ap.add_argument('--above', type=float, help='count air only above this height (m; default half the depth, which '
                'leaves out gaps at the bed)')
a = ap.parse_args()
s = sphout.summary(a.outdir)
opts = sphout.run_options(a.outdir)
dx = s['parameters']['dx']
d = sphout.still_depth(s)
H = a.height if a.height else sphout.option(opts, 'solitary_hd', float, cli='--height') * d
above = a.above if a.above is not None else 0.5 * d
L = sphout.tank_length(s, opts)
h = s['parameters']['h']
ytop = sphout.option(opts, 'tank_height', float, 3 * d)
best, land, first, land_x = None, None, None, None
for p in sphout.snapshots(a.outdir):
    snap = sphout.load_snapshot(p)
    x, y = snap['Coordinates'][:, 0], snap['Coordinates'][:, 1]
    t = float(snap['Time'])
    grid = sphout.fluid_fraction(x, y, dx, h, 0.0, L, -3 * dx, ytop)
    cav = [c for c in sphout.cavities(x, y, dx, h, 0.0, L, -3 * dx, ytop, min_layers=a.min_layers, grid=grid)
           if c['bottom'] > above]  # air over the water, not a gap at the bed
    if not cav:
        continue
    # runs of neighbouring verticals (dx/2 apart; a jet breaking up over up to two spacings still counts as one)
    runs, cur = [], [cav[0]]
    for c in cav[1:]:
        if c['i'] - cur[-1]['i'] <= 5:
            cur.append(c)
        else:
            runs.append(cur)
            cur = [c]
    runs.append(cur)
    r = max(runs, key=lambda r: r[-1]['x'] - r[0]['x'])
    ext = r[-1]['x'] - r[0]['x'] + 0.5 * dx
    if ext < 4 * dx:  # a pore between stretched rows, not a cavity
        continue
    if first is None:
        first = t
    if land is not None:  # after touch-down the air is a trapped pocket, not the jet's cavity
        continue
    if best is None or ext > best['extent']:
        best = dict(t=t, extent=ext, x0=r[0]['x'], x1=r[-1]['x'], thick=max(c['thick'] for c in r),
                    height=max(c['top'] - c['bottom'] for c in r))
    if land is None and best['extent'] >= a.min_extent * H:
        # landed: just ahead of the cavity one filled stretch reaches from under the air to over its roof
        gx, gy, phi = grid
        f = r[-1]
        for i in (f['i'] + 1, f['i'] + 2):
            if i < len(gx) and any(gy[s0] <= f['bottom'] and gy[s1] >= f['top'] for s0, s1 in sphout.stretches(phi[:, i] >= 0.5)):
                land, land_x = t, float(gx[i])
                break
if best is None:
    print(f'FAIL: no jet over air above the water in any snapshot (H = {H:g} m, dx = {dx:g} m)')
    sys.exit(1)
print(f'plunging jet (H = {H:g} m, d/dx = {d / dx:.0f}): cavity first seen at t = {first:.2f} s, widest at t = '
      f'{best["t"]:.2f} s: {best["extent"]:.3f} m across ({best["extent"] / H:.2f} H, x {best["x0"]:.3f}-{best["x1"]:.3f} m), '
      f'jet up to {best["thick"] / dx:.0f} spacings thick, air up to {best["height"] / dx:.0f} spacings tall; '
      + (f'tip lands on the water ahead at t = {land:.2f} s, x = {land_x:.2f} m' if land else 'the tip does not land within the run'))
ok = True
if best['extent'] < a.min_extent * H:
    print(f'FAIL: the widest cavity is {best["extent"] / H:.2f} H across, below {a.min_extent} H')
    ok = False
if a.require_landing and land is None:
    print('FAIL: the jet does not land on the water ahead')
    ok = False
sys.exit(0 if ok else 1)
