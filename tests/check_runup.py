#!/usr/bin/python3
"""Run-up on a plane beach (runup.csv of a scene with -beach_toe): the waterline of the connected film
(film_runup_m, sph_runup.h) against the highest particle on the slope (runup_m). Passes if
  - still water reads within a spacing of 0 on both at t = 0;
  - the waterline climbs at least --rise (m) above still water, and never stands more than a spacing above the
    highest particle within two spacings of the slope (the film is made of such particles);
  - the waterline's x and height lie on the slope: height = (x - shoreline) tan(beta) + the film's vertical
    thickness, within a spacing;
  - it runs down again: at the end it is below --rundown of its largest.
Usage: PYTHONPATH=scripts tests/check_runup.py OUTDIR [--rise 0.01] [--rundown 0.8]"""
import argparse
import math
import os
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('outdir')
ap.add_argument('--rise', type=float, default=0.01)
ap.add_argument('--rundown', type=float, default=0.8)
a = ap.parse_args()
s = sphout.summary(a.outdir)
o = sphout.run_options(a.outdir)
dx, d = s['parameters']['dx'], s['parameters']['H']
slope = 1.0 / float(o['beach_cot'])
toe = float(o['beach_toe'])
thick = float(o.get('runup_film', 0.02 * d))
r = sphout.read_csv(os.path.join(a.outdir, 'runup.csv'))
R, Rf, xf = r['runup_m'], r['film_runup_m'], r['film_x_m']
fails = []
if not np.all(np.isfinite(Rf)):
    fails.append(f'the waterline is undefined at {int(np.sum(~np.isfinite(Rf)))} samples')
if abs(R[0]) > dx or abs(Rf[0]) > dx:
    fails.append(f'still water at t = 0 reads {R[0]:.4f} m (highest particle) and {Rf[0]:.4f} m (waterline), '
                 f'more than a spacing ({dx:g} m) from 0')
top = np.nanmax(Rf)
k = int(np.nanargmax(Rf))
print(f'run-up: largest waterline {top:.4f} m (R/d {top / d:.3f}) at t = {r["t_s"][k]:.2f} s, x = {xf[k]:.3f} m; '
      f'highest particle {np.nanmax(R):.4f} m (R/d {np.nanmax(R) / d:.3f}); at the end {Rf[-1]:.4f} m; dx {dx:g} m, '
      f'film {thick:g} m')
if top < a.rise:
    fails.append(f'the waterline rises only {top:.4f} m above still water (at least {a.rise:g} m)')
above = Rf - R
if np.nanmax(above) > dx:
    j = int(np.nanargmax(above))
    fails.append(f'at t = {r["t_s"][j]:.3f} s the waterline ({Rf[j]:.4f} m) stands {above[j]:.4f} m above the highest '
                 f'particle on the slope ({R[j]:.4f} m)')
shore = toe + d / slope
geo = (xf - shore) * slope + thick * math.sqrt(1 + slope * slope)
off = np.nanmax(np.abs(geo - Rf))
print(f'  the waterline\'s height against its x on the slope: within {off:.2e} m')
if off > dx:
    fails.append(f'the waterline\'s height and x disagree with the slope by {off:.4f} m')
if Rf[-1] > a.rundown * top:
    fails.append(f'the waterline does not run down: {Rf[-1]:.4f} m at the end, its largest {top:.4f} m')
for f in fails:
    print('FAIL:', f)
print('PASS' if not fails else 'FAIL')
sys.exit(1 if fails else 0)
