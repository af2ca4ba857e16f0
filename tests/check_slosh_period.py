#!/usr/bin/python3
"""Free sloshing of the first mode (-scene slosh -slosh_tilt a): the period of the surface elevation at the first
gauge (gauges.csv), from a damped sinusoid c + exp(-lambda t) (p cos(omega t) + q sin(omega t)) fitted to the whole
record by least squares (omega and lambda by search, the rest linear; the periods between downward zero crossings
are printed too), against linear theory
omega^2 = g k tanh(k h), k = pi / L (L, h: -tank_length, -tank_depth as the run rounded them, from summary.json's
options and parameters). Passes if the mean period is within --tol (a fraction) and the surface never left the
gauge's reach; prints the amplitude of each half-cycle too (its decay is the scheme's damping).
Usage: PYTHONPATH=scripts tests/check_slosh_period.py OUTDIR [--tol 0.02] [--skip 0]"""
import argparse
import math
import os
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('outdir')
ap.add_argument('--tol', type=float, default=0.02)
ap.add_argument('--skip', type=int, default=0, help='first crossings left out (the start-up)')
a = ap.parse_args()
s = sphout.summary(a.outdir)
opts = sphout.run_options(a.outdir)
par = s['parameters']
dx, g = par['dx'], par['g']
L = max(1.0, round(sphout.option(opts, 'tank_length', default=1.73) / dx)) * dx
h = par['H']
k = math.pi / L
T = 2 * math.pi / math.sqrt(g * k * math.tanh(k * h))
d = sphout.read_csv(os.path.join(a.outdir, 'gauges.csv'))
t = d['t_s']
name = [n for n in d if n != 't_s'][0]
e = d[name] - np.nanmean(d[name])
ok = bool(np.all(np.isfinite(e)))
z = [t[i - 1] + (t[i] - t[i - 1]) * e[i - 1] / (e[i - 1] - e[i]) for i in range(1, len(e)) if e[i - 1] > 0 >= e[i]]
z = np.array(z[a.skip:])
if len(z) < 2:
    print(f'FAIL: fewer than two downward crossings at {name} over {t[-1]:.2f} s')
    sys.exit(1)
P = np.diff(z)


def fit(w, lam):
    A = np.column_stack([np.ones_like(t), np.exp(-lam * t) * np.cos(w * t), np.exp(-lam * t) * np.sin(w * t)])
    c, res, _, _ = np.linalg.lstsq(A, e, rcond=None)
    return float(np.sum((A @ c - e) ** 2)), c


w0 = 2 * math.pi / P.mean()
best = (float('inf'), w0, 0.0)
for w in np.linspace(0.8 * w0, 1.2 * w0, 401):
    for lam in np.linspace(0, 2.0, 41):
        r, _ = fit(w, lam)
        if r < best[0]:
            best = (r, w, lam)
for w in np.linspace(best[1] * 0.998, best[1] * 1.002, 81):  # refine
    for lam in np.linspace(max(0, best[2] - 0.05), best[2] + 0.05, 21):
        r, _ = fit(w, lam)
        if r < best[0]:
            best = (r, w, lam)
Tfit = 2 * math.pi / best[1]
err = Tfit / T - 1
print(f'sloshing: L = {L:g} m, h = {h:g} m, dx = {dx:g} m (h/dx = {h / dx:.0f}), {s["ranks"]} rank(s), {s["wall_seconds"]:.1f} s wall')
print(f'  linear theory T1 = {T:.4f} s; fitted period at {name} {Tfit:.4f} s, error {100 * err:+.2f} % (limit '
      f'{100 * a.tol:g} %), decay rate {best[2]:.3f} 1/s; between zero crossings: {", ".join(f"{p:.4f}" for p in P)} s')
amp = [float(np.max(np.abs(e[(t >= p) & (t < q)]))) for p, q in zip(np.r_[0, z[:-1]], z)]
print(f'  largest |eta| per period: {", ".join(f"{1000 * v:.2f}" for v in amp)} mm')
ok = ok and abs(err) <= a.tol
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
