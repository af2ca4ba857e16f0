#!/usr/bin/python3
"""Periodic paddle waves against linear wavemaker theory: at every gauge one to two wavelengths from the paddle,
the first-harmonic wave height (least-squares fit at the paddle frequency over the window after the ramped front
has passed and before the reflection from the end wall returns, both at the linear group velocity) must be within
--tol of Biesel's H/S times the stroke, and the period of the best-fitting sinusoid over that window within 2 % of the paddle period.
Biesel's values are interpolated from the reference table (tests/data/biesel_transfer_functions_computed.csv).
The paddle, depth, g, period, stroke (or the -wavemaker_height asked for), ramp, start and tank length come from the
run's summary.json, with the solver's defaults (src/scenes/wavemaker.c); the flags override them.
Usage: PYTHONPATH=scripts tests/check_paddle_waves.py OUTDIR [--tol 0.1]
           [--paddle piston|flap] [--depth D] [--period T] [--stroke S] [--length L] [--ramp R] [--g G]"""
import argparse
import os
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('outdir')
ap.add_argument('--paddle', choices=['piston', 'flap'], default=None, help='default: the run\'s -wavemaker')
ap.add_argument('--depth', type=float, default=None, help='still-water depth (default: the run\'s)')
ap.add_argument('--period', type=float, default=None, help='default: the run\'s -wavemaker_period')
ap.add_argument('--stroke', type=float, default=None, help='default: the run\'s -wavemaker_stroke')
ap.add_argument('--length', type=float, default=None, help='tank length (m): where the reflection comes from (default: the run\'s)')
ap.add_argument('--ramp', type=float, default=None, help='ramp time (s); default the run\'s, two periods if it gave none')
ap.add_argument('--tol', type=float, default=0.10)
ap.add_argument('--g', type=float, default=None, help='gravity (default: the run\'s)')
a = ap.parse_args()

run = sphout.summary(a.outdir)
opts = sphout.run_options(a.outdir)
if a.paddle is None:
    a.paddle = sphout.option(opts, 'wavemaker', str, cli='--paddle').lower()
    if a.paddle not in ('piston', 'flap'):
        sphout.missing(f'piston or flap -wavemaker (it has -wavemaker {a.paddle})', '--paddle')
if sphout.option(opts, 'wavemaker_stroke_type', str, 'periodic').lower() != 'periodic':
    sys.exit('check_paddle_waves.py: the run\'s wavemaker is not periodic (-wavemaker_stroke_type)')
d = sphout.still_depth(run) if a.depth is None else a.depth
g = run['parameters']['g'] if a.g is None else a.g
T = sphout.option(opts, 'wavemaker_period', float, 1.0) if a.period is None else a.period
L = sphout.tank_length(run, opts, '--length') if a.length is None else a.length
start = sphout.option(opts, 'wavemaker_start', float, 0.0)  # the paddle is still before it: the windows shift by it
k, lam, cg = sphout.linear_wave(T, d, g)
kd = k * d
ref = sphout.read_csv(os.path.join(os.path.dirname(os.path.abspath(__file__)), 'data', 'biesel_transfer_functions_computed.csv'))
hs = np.interp(kd, ref['kh'], ref['HS_piston' if a.paddle == 'piston' else 'HS_flap'])
if a.stroke is not None or 'wavemaker_height' not in opts:
    stroke = sphout.option(opts, 'wavemaker_stroke', cli='--stroke') if a.stroke is None else a.stroke
    Hth = hs * stroke
else:  # the run asked for this height and the solver set the stroke by Biesel's transfer function
    Hth = sphout.option(opts, 'wavemaker_height')
ramp = sphout.option(opts, 'wavemaker_ramp', float, -1.0) if a.ramp is None else a.ramp
if ramp < 0:  # the solver's default: two periods
    ramp = 2 * T
print(f'kd = {kd:.3f}, wavelength {lam:.4f} m, cg {cg:.4f} m/s, Biesel H/S = {hs:.4f}: expected H = {Hth * 1e3:.3f} mm')

gz = sphout.read_csv(os.path.join(a.outdir, 'gauges.csv'))
t = gz['t_s']
ok, checked = True, 0
for name, eta in gz.items():
    if name == 't_s':
        continue
    x = sphout.gauge_x(name)
    if not (0.99 * lam <= x <= 2.01 * lam):
        continue
    t0 = start + ramp + x / cg + T
    t1 = min(start + (2 * L - x) / cg, t[-1])
    sel = (t >= t0) & (t <= t1) & np.isfinite(eta)
    if t1 - t0 < 2.0 * T or sel.sum() < 20:
        print(f'gauge x = {x:.4f} m: window [{t0:.2f}, {t1:.2f}] s shorter than 2 periods: run longer or lengthen the tank')
        ok = False
        continue
    H, Tm = sphout.first_harmonic(t[sel], eta[sel], T)
    err = H / Hth - 1
    good = abs(err) <= a.tol and abs(Tm / T - 1) <= 0.02
    ok &= bool(good)
    checked += 1
    print(f'gauge x = {x:.4f} m ({x / lam:.2f} wavelengths), window [{t0:.2f}, {t1:.2f}] s: H = {H * 1e3:.3f} mm ({err * 100:+.1f} %), period {Tm:.4f} s ({(Tm / T - 1) * 100:+.2f} %) {"ok" if good else "FAIL"}')
if checked == 0:
    print('no gauge between one and two wavelengths from the paddle')
    ok = False
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
