#!/usr/bin/python3
"""Free sloshing of the first mode (-scene slosh -slosh_tilt a): the period of the surface elevation at the first
gauge (gauges.csv), from a damped sinusoid c + exp(-lambda t) (p cos(omega t) + q sin(omega t)) fitted to the whole
record by least squares (omega and lambda by search, the rest linear; the periods between downward zero crossings
are printed too), against linear theory
omega^2 = g k tanh(k h), k = pi / L (L, h: -tank_length, -tank_depth as the solver rounded them, sphout.tank_length
and summary.json's H). Passes if the mean period is within --tol (a fraction) and the surface never left the
gauge's reach; prints the amplitude of each half-cycle too (its decay is the scheme's damping).
Usage: PYTHONPATH=scripts tests/check_slosh_period.py OUTDIR [--tol 0.02]"""
import argparse
import os
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('outdir')
ap.add_argument('--tol', type=float, default=0.02)
a = ap.parse_args()
s = sphout.summary(a.outdir)
opts = sphout.run_options(a.outdir)
par = s['parameters']
dx, g = par['dx'], par['g']
L = sphout.tank_length(s, opts)
h = par['H']
T = sphout.sloshing_period_linear(L, h, g)
d = sphout.read_csv(os.path.join(a.outdir, 'gauges.csv'))
t = d['t_s']
name = [n for n in d if n != 't_s'][0]
e = d[name] - np.nanmean(d[name])
if not np.all(np.isfinite(e)):
    print(f'FAIL: the surface left the reach of the gauge {name}')
    sys.exit(1)
try:
    Tfit, lam, P = sphout.damped_period(t, e)
except ValueError as err:
    print(f'FAIL: {err} at {name} over {t[-1]:.2f} s')
    sys.exit(1)
err = Tfit / T - 1
print(f'sloshing: L = {L:g} m, h = {h:g} m, dx = {dx:g} m (h/dx = {h / dx:.0f}), {s["ranks"]} rank(s), {s["wall_seconds"]:.1f} s wall')
print(f'  linear theory T1 = {T:.4f} s; fitted period at {name} {Tfit:.4f} s, error {100 * err:+.2f} % (limit '
      f'{100 * a.tol:g} %), decay rate {lam:.3f} 1/s; between zero crossings: {", ".join(f"{p:.4f}" for p in P)} s')
edges = np.arange(0.0, t[-1] + Tfit, Tfit)
amp = [float(np.max(np.abs(e[(t >= p) & (t < q)]))) for p, q in zip(edges, edges[1:]) if np.any((t >= p) & (t < q))]
print(f'  largest |eta| per period: {", ".join(f"{1000 * v:.2f}" for v in amp)} mm')
ok = abs(err) <= a.tol
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
