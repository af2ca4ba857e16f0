#!/usr/bin/python3
"""Solitary wave against theory: the crest's arrival times at the gauges give its speed (least squares of x
against t), which must be within --ctol of sqrt(g (d + H)); the crest height at the gauge --travel depths
beyond --x0 (the initial crest, or the paddle) must be within --htol of H. Crest times and heights are refined
by a parabola through the three samples around each gauge's maximum.
The depth, g, H/d and x0 come from the run's summary.json (Goring's piston: -wavemaker_hd, x0 = 0; a wave placed in
the basin: -solitary_hd, -solitary_x); the flags override them.
Usage: PYTHONPATH=scripts tests/check_solitary.py OUTDIR [--travel 10] [--ctol 0.03] [--htol 0.10]
           [--depth D] [--hd H/d] [--x0 X0] [--g G]"""
import argparse
import os
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('outdir')
ap.add_argument('--depth', type=float, default=None, help='still-water depth (default: the run\'s)')
ap.add_argument('--hd', type=float, default=None, help='H/d (default: the run\'s wave)')
ap.add_argument('--x0', type=float, default=None, help='initial crest or paddle (default: the run\'s)')
ap.add_argument('--travel', type=float, default=10.0)
ap.add_argument('--ctol', type=float, default=0.03)
ap.add_argument('--htol', type=float, default=0.10)
ap.add_argument('--g', type=float, default=None, help='gravity (default: the run\'s)')
a = ap.parse_args()

run = sphout.summary(a.outdir)
opts = sphout.run_options(a.outdir)
if a.depth is None:
    a.depth = sphout.still_depth(run)
if a.g is None:
    a.g = run['parameters']['g']
goring = (sphout.option(opts, 'wavemaker', str, 'none').lower() == 'piston'
          and sphout.option(opts, 'wavemaker_stroke_type', str, 'periodic').lower() == 'solitary')
if goring:  # the wave made by the paddle from its rest position; the solver's default H/d (src/scenes/wavemaker.c)
    hd, x0 = sphout.option(opts, 'wavemaker_hd', float, 0.2), 0.0
else:  # a wave placed in the basin, by default its front tail at the left wall (src/scenes/flume.c)
    hd, x0 = sphout.option(opts, 'solitary_hd', float, 0.0), sphout.option(opts, 'solitary_x', float, -1.0)
    if hd > 0 and x0 < 0:
        x0 = 3.8 / np.sqrt(3 * hd * a.depth / (4 * a.depth ** 3))
if a.hd is None:
    if hd <= 0:
        sphout.missing('-solitary_hd (nor -wavemaker piston -wavemaker_stroke_type solitary)', '--hd')
    a.hd = hd
if a.x0 is None:
    if x0 < 0:
        sphout.missing('-solitary_x', '--x0')
    a.x0 = x0

d, H = a.depth, a.hd * a.depth
c_th = np.sqrt(a.g * (d + H))
gz = sphout.read_csv(os.path.join(a.outdir, 'gauges.csv'))
t = gz['t_s']
xs, tc, hc = [], [], []
for name, eta in gz.items():
    if name == 't_s':
        continue
    x = sphout.gauge_x(name)
    e = np.where(np.isfinite(eta), eta, -np.inf)
    i = int(np.argmax(e))
    if i == 0 or i == len(e) - 1:
        print(f'gauge x = {x:.4f} m: crest not inside the record (sample {i}); skipped')
        continue
    y0, y1, y2 = e[i - 1], e[i], e[i + 1]
    den = y0 - 2 * y1 + y2
    s = 0.5 * (y0 - y2) / den if den < 0 else 0.0
    xs.append(x)
    tc.append(t[i] + s * 0.5 * (t[i + 1] - t[i - 1]))
    hc.append(y1 - 0.25 * (y0 - y2) * s)
xs, tc, hc = map(np.array, (xs, tc, hc))
ok = True
far = xs >= a.x0 + 0.99 * a.travel * d
if len(xs) < 3 or not far.any():
    print(f'need three gauges with a crest, one at least {a.travel} depths beyond x0 = {a.x0} m')
    sys.exit(1)
fit = xs > a.x0 + 2.0 * d  # away from where the wave is made
c = np.polyfit(tc[fit], xs[fit], 1)[0]
j = int(np.argmax(far))
print(f'd = {d} m, H = {H} m: theory c = {c_th:.4f} m/s')
for x, tt, h in zip(xs, tc, hc):
    print(f'  gauge x = {x:.4f} m ({(x - a.x0) / d:5.1f} depths): crest at t = {tt:.4f} s, height {h * 1e3:.3f} mm ({(h / H - 1) * 100:+.1f} %)')
cerr, herr = c / c_th - 1, hc[j] / H - 1
ok = abs(cerr) <= a.ctol and abs(herr) <= a.htol
print(f'crest speed {c:.4f} m/s ({cerr * 100:+.2f} %, tolerance {a.ctol * 100:.0f} %); height after {(xs[j] - a.x0) / d:.1f} depths {hc[j] * 1e3:.3f} mm ({herr * 100:+.2f} %, tolerance {a.htol * 100:.0f} %)')
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
