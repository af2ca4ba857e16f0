#!/usr/bin/python3
"""Dam break against Martin & Moyce (1952): for 1 <= T <= 2.5 the front Z(T) may lead the experiment by at most
--lead (20 %), the runs at dx and dx/2 must agree within --conv (3 %), and no fluid particle may pass a wall.
This inviscid scheme has no gate or bed friction, so it leads the experiment: the lead is reported, not tuned.
Usage: PYTHONPATH=scripts tests/check_dambreak.py OUTDIR_COARSE OUTDIR_FINE --reference martin_moyce.csv [--plot front.png]"""
import argparse
import os
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument('coarse')
ap.add_argument('fine')
ap.add_argument('--reference', required=True)
ap.add_argument('--lead', type=float, default=0.20)
ap.add_argument('--conv', type=float, default=0.03)
ap.add_argument('--plot')
a = ap.parse_args()

ref = sphout.read_csv(a.reference)
T = np.linspace(1.0, 2.5, 31)
Zref = np.interp(T, ref['T'], ref['Z'])
ok = True
curves = {}
for d in (a.coarse, a.fine):
    s = sphout.summary(d)
    f = sphout.read_csv(os.path.join(d, 'front.csv'))
    diag = sphout.read_csv(os.path.join(d, 'diagnostics.csv'))
    if f['T'].max() < 2.5:
        print(f"{d}: front.csv ends at T = {f['T'].max():.2f} < 2.5")
        ok = False
    Z = np.interp(T, f['T'], f['Z'])
    lead = Z / Zref - 1
    leaked = diag['leaked_particles'].max()
    curves[d] = (f, Z, s)
    print(f"{d}: dx = {s['parameters']['dx']:.6g} m, {s['fluid_particles']} fluid, {s['ranks']} ranks, "
          f"{s['wall_seconds']:.1f} s wall, {s['fluid_particle_steps_per_second']:.3g} particle-steps/s")
    print(f"  lead over Martin & Moyce for 1 <= T <= 2.5: mean {100 * lead.mean():+.1f} %, "
          f"min {100 * lead.min():+.1f} %, max {100 * lead.max():+.1f} % (limit +{100 * a.lead:.0f} %); leaked {leaked:.0f}")
    ok &= lead.max() <= a.lead and leaked == 0
diff = np.abs(curves[a.coarse][1] / curves[a.fine][1] - 1).max()
print(f"  coarse vs fine: max |Z_dx / Z_dx/2 - 1| = {100 * diff:.2f} % (limit {100 * a.conv:.0f} %)")
ok &= diff <= a.conv
if a.plot:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(ref['T'], ref['Z'], 'ko', label='Martin & Moyce 1952 (a = 2.25 in)')
    for d, (f, _, s) in curves.items():
        ax.plot(f['T'], f['Z'], label=f"sphwave dx = {s['parameters']['dx']:.4g} m ({s['wall_seconds']:.0f} s)")
    ax.set_xlim(0, 4); ax.set_ylim(1, 5.5)
    ax.set_xlabel('T = t sqrt(2g/a)'); ax.set_ylabel('Z = x_front / a'); ax.legend(); ax.grid(alpha=.3)
    fig.tight_layout(); fig.savefig(a.plot, dpi=120)
    print(f"  plot: {a.plot}")
print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
sys.exit(0 if ok else 1)
