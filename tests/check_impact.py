#!/usr/bin/python3
"""Dam-break wall pressure, checked with physics stated without experimental data (the set-up of Lobovsky et al.
2014: a column H high against the upstream wall, pressure probes on the downstream wall):
  1. arrival: each sensor's impact (its pressure first above --onset rho0 g H) comes when the front reaches the
     wall (front.csv) and has run up to the sensor at the front's speed, t_front + y / u_front, within --arrival
     of the front's own arrival time;
  2. noise: over --window seconds from --noise-from s after the arrival, the record's change from one sample to
     the next (RMS / sqrt 2: for white noise its standard deviation; a smooth load has almost none) stays below
     --noise rho0 g H, so an engineer can read a load from it (sample the probes every 0.5 ms, as the laboratory);
  3. settled: over the last --settled seconds, the mean wall pressure equals rho0 g (level - y), the level from
     the gauge nearest the wall, within --tol, at every sensor more than two spacings under water;
and reports each sensor's peak and its time, and the end-wall force (forces.csv) against the integral of the
wall probes. --sensors picks the probes (heights in m) checked; all probes on the wall enter the integral.

  PYTHONPATH=scripts tests/check_impact.py OUTDIR [--sensors 0.003,0.015,0.03,0.08] [--no-settled]
"""
import argparse
import re
import sys

import numpy as np
import sphout

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('outdir')
ap.add_argument('--sensors', default='0.003,0.015,0.03,0.08', help='heights of the checked wall probes (m)')
ap.add_argument('--onset', type=float, default=0.05, help='impact: pressure above this many rho0 g H')
ap.add_argument('--arrival', type=float, default=0.05, help='relative to the front arrival time')
ap.add_argument('--noise', type=float, default=0.1, help='rho0 g H')
ap.add_argument('--noise-from', type=float, default=0.2, help='s after the arrival (after the impact peak)')
ap.add_argument('--window', type=float, default=0.3, help='s')
ap.add_argument('--settled', type=float, default=0.5, help='s at the end of the run')
ap.add_argument('--tol', type=float, default=0.05)
ap.add_argument('--no-settled', action='store_true', help='a run too short to settle: skip check 3')
a = ap.parse_args()

s = sphout.summary(a.outdir)
opts = sphout.run_options(a.outdir)
par = s['parameters']
rho0, g, dx = par['rho0'], par['g'], par['dx']
H = par['H']  # the column height (the scheme's representative depth)
L = sphout.tank_length(s, opts)
pgh = rho0 * g * H
p = sphout.read_csv(a.outdir + '/probes.csv')
t = p['t_s']
front = sphout.read_csv(a.outdir + '/front.csv')
reach = np.nonzero(front['x_front'] >= L - 0.5 * dx)[0]
if not reach.size:
    sys.exit('check_impact.py: the front never reached the end wall')
t_front = front['t'][reach[0]]
# the front's speed over the 20 ms before it reaches the wall: the run-up climbs the wall about as fast
late = (front['t'] >= t_front - 0.02) & (front['t'] <= t_front)
u_front = np.polyfit(front['t'][late], front['x_front'][late], 1)[0] if late.sum() >= 2 else np.inf
wall = {}
for name in p:
    m = re.match(r'p_Pa_at_x_(.+)_y_(.+)_m', name)
    if m and abs(float(m.group(1)) - L) < 0.5 * dx:
        wall[float(m.group(2))] = p[name]
sensors = [float(v) for v in a.sensors.split(',')]
nfail = npass = 0


def verdict(ok):
    global nfail, npass
    nfail += not ok
    npass += bool(ok)
    return 'ok' if ok else 'FAIL'


print(f"front reaches the wall (x = {L:g} m) at t = {t_front:.4f} s at {u_front:.2f} m/s; rho0 g H = {pgh:.1f} Pa; {s['fluid_particles']} fluid "
      f"particles, {s['ranks']} ranks, {s['wall_seconds']:.0f} s wall")
for y in sensors:
    key = min(wall, key=lambda k: abs(k - y))
    if abs(key - y) > 1e-9:
        sys.exit(f'check_impact.py: no wall probe at y = {y} m')
    rec = wall[key]
    on = np.nonzero(rec > a.onset * pgh)[0]
    if not on.size:
        print(f"y = {y:.3f} m: never wet: {verdict(False)}")
        continue
    ta = t[on[0]]
    te = t_front + y / u_front
    ipk = int(np.argmax(rec))
    line = f"y = {y:.3f} m: impact at {ta:.4f} s, expected {te:.4f} s ({100 * (ta - te) / t_front:+.1f} % of the front's arrival) {verdict(abs(ta - te) <= a.arrival * t_front)}"
    line += f"; peak {rec[ipk] / pgh:.2f} rho0 g H ({rec[ipk]:.0f} Pa) at {t[ipk]:.4f} s"
    w = (t >= ta + a.noise_from) & (t <= ta + a.noise_from + a.window)
    noise = np.sqrt(0.5 * np.mean(np.diff(rec[w]) ** 2)) / pgh if w.sum() > 10 else np.nan
    line += f"; noise {noise:.3f} rho0 g H over {ta + a.noise_from:.2f}-{ta + a.noise_from + a.window:.2f} s {verdict(noise <= a.noise)}"
    if not a.no_settled:
        gz = sphout.read_csv(a.outdir + '/gauges.csv')
        gname = min((n for n in gz if n != 't_s'), key=lambda n: abs(sphout.gauge_x(n) - L))
        tw = t >= t[-1] - a.settled
        level = np.interp(t[tw], gz['t_s'], gz[gname])
        want = rho0 * g * np.clip(level - y, 0, None)
        if level.mean() - y > 2 * dx:
            err = (rec[tw].mean() - want.mean()) / want.mean()
            line += f"; settled (last {a.settled} s, level {level.mean():.4f} m from the gauge at x = {sphout.gauge_x(gname):g} m) {rec[tw].mean():.0f} Pa against rho0 g (level - y) {want.mean():.0f} Pa ({100 * err:+.1f} %) {verdict(abs(err) <= a.tol)}"
    print(line)
# force on the end wall against the integral of the wall probes (trapezoid over the probes' heights)
try:
    f = sphout.read_csv(a.outdir + '/forces.csv')
    ys = np.array(sorted(wall))
    prof = np.array([wall[y] for y in ys])
    integral = np.trapz(prof, ys, axis=0)
    Fx = np.interp(t, f['t_s'], f['Fx_end_wall_N_per_m'])
    late = t >= t[-1] - a.settled
    ipk = int(np.argmax(Fx))
    print(f"end-wall force: peak {Fx[ipk]:.1f} N/m at {t[ipk]:.4f} s (probe integral there {integral[ipk]:.1f} N/m); "
          f"last {a.settled} s mean {Fx[late].mean():.1f} N/m against the probe integral {integral[late].mean():.1f} N/m "
          f"({len(ys)} probes from {ys.min():g} to {ys.max():g} m)")
except (OSError, KeyError) as e:
    print(f"end-wall force not compared ({e})")
print(f"{npass} passed, {nfail} failed")
sys.exit(1 if nfail else 0)
