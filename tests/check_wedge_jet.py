#!/usr/bin/python3
"""Checks a dam break over a wedge (input/dambreak_wedge.opts): in the snapshots, the surge leaves the wedge's crest
as a jet with air under it over the lee of the wedge (sphout.cavities: columns whose top layer of fluid, at least
a few spacings thick, is clear of the bed below), at least --min-extent wide; prints the jet's widest extent, its
thickness and the time the jet first lands on the bed beyond the wedge. (The run itself stops on a leak through
any solid.)"""
import argparse
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser()
ap.add_argument('outdir')
ap.add_argument('--min-extent', type=float, default=0.1, help='widest air cavity under the jet at least this (m)')
ap.add_argument('--min-layers', type=int, default=3, help='jet at least this many spacings thick')
a = ap.parse_args()
s = sphout.summary(a.outdir)
opts = sphout.run_options(a.outdir)
dx = s['parameters']['dx']
poly = np.array(sphout.option(opts, 'obstacle_poly1', sphout.floats)).reshape(-1, 2)
apex = poly[np.argmax(poly[:, 1])]
L = sphout.tank_length(s, opts)
best, land = None, None
for p in sphout.snapshots(a.outdir):
    d = sphout.load_snapshot(p)
    f = d['Kind'] == 0
    x, y = d['Coordinates'][f, 0], d['Coordinates'][f, 1]
    xa, ya = d['Coordinates'][:, 0], d['Coordinates'][:, 1]
    cav = sphout.cavities(xa, ya, dx, s['parameters']['h'], apex[0], L, -3 * dx, sphout.option(opts, 'tank_height', float),
                          min_layers=a.min_layers)
    ext = 0.5 * dx * len(cav)
    if cav and (best is None or ext > best[1]):
        best = (float(d['Time']), ext, max(c['thick'] for c in cav), max(c['top'] for c in cav))
    if land is None and best is not None and np.any((x > apex[0] + 2 * dx) & (y < 2 * dx)):
        land = float(d['Time'])
if best is None:
    print(f'FAIL: no jet with air under it beyond the wedge crest at x = {apex[0]:g} m in any snapshot')
    sys.exit(1)
print(f'jet over the wedge (crest at x = {apex[0]:g} m, {apex[1]:g} m high): widest at t = {best[0]:.3f} s, air under it '
      f'over {best[1]:.3f} m ({best[1] / dx:.0f} spacings), jet up to {best[2] / dx:.0f} spacings thick, air gap up to '
      f'{best[3]:.3f} m high; ' + (f'first lands on the bed beyond the wedge at t = {land:.3f} s' if land else 'does not land within the run'))
if best[1] < a.min_extent:
    print(f'FAIL: the widest air cavity under the jet, {best[1]:.3f} m, is below {a.min_extent} m')
    sys.exit(1)
