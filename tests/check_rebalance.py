#!/usr/bin/python3
"""Dynamic load balance: the same dam break at 4 ranks with the first cuts kept (-sph_rebalance 0) and with new cuts
on the work of particles and their listed pairs (at t = 0 and whenever the work passes -sph_rebalance). The balanced
run must have cut anew, have spent the run better balanced (summary.json imbalance_work_over_run: the largest rank's
work over the mean, summed over the steps) by the given factor, and give the same front (front.csv) as the fixed
run: the cuts may only change where the work is done. With --restart, the balanced run's options (after --) are run
again in WORKDIR, stopped by -sph_max_steps past the first checkpoint and continued from it: the continued run must
cut anew after the restart and end with the balanced run's diagnostics.csv and front.csv, bit for bit (the cuts are
a function of the particles, not of the run's history).

  check_rebalance.py FIXED_DIR BALANCED_DIR [--restart SPHWAVE MPIEXEC WORKDIR] [--ranks 4] [--stop-step 2300]
      [--factor 0.9] [--front-tol 1e-3] [-- OPTIONS]
"""
import argparse
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

import sphout

argv = sys.argv[1:]
opts = argv[argv.index('--') + 1:] if '--' in argv else []
argv = argv[:argv.index('--')] if '--' in argv else argv
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('fixed')
ap.add_argument('balanced')
ap.add_argument('--restart', nargs=3, metavar=('SPHWAVE', 'MPIEXEC', 'WORKDIR'))
ap.add_argument('--ranks', type=int, default=4)
ap.add_argument('--stop-step', type=int, default=2300, help='the stopped run ends here, past its first checkpoint')
ap.add_argument('--factor', type=float, default=0.9, help='balanced work imbalance at most this times the fixed one')
ap.add_argument('--front-tol', type=float, default=1e-3, help='largest relative difference of the fronts')
a = ap.parse_args(argv)
f, b = sphout.summary(a.fixed), sphout.summary(a.balanced)
ok = True
fi, bi = f['imbalance_work_over_run'], b['imbalance_work_over_run']
print(f'fixed cuts: {f["rebalances"]} new cuts, work imbalance over the run {fi:.3f} (at the end: pairs '
      f'{f["imbalance_pairs_max_over_mean"]:.3f}, particles {f["imbalance_particles_max_over_mean"]:.3f}); '
      f'-sph_rebalance {b["parameters"]["rebalance"]:g}: {b["rebalances"]} new cuts, {bi:.3f} (pairs '
      f'{b["imbalance_pairs_max_over_mean"]:.3f}, particles {b["imbalance_particles_max_over_mean"]:.3f}); '
      f'{b["migrations"]} migrations, each checked')
if f['rebalances'] != 0 or b['rebalances'] < 1:
    print('FAIL: the fixed run must not cut anew and the balanced one must')
    ok = False
if not bi <= a.factor * fi:
    print(f'FAIL: work imbalance {bi:.3f} is not below {a.factor:g} x {fi:.3f}')
    ok = False
ff, fb = sphout.read_csv(a.fixed + '/front.csv'), sphout.read_csv(a.balanced + '/front.csv')
n = min(len(ff['x_front']), len(fb['x_front']))
d = float(np.max(np.abs(fb['x_front'][:n] / ff['x_front'][:n] - 1)))
print(f'fronts differ by at most {d:.2e} (relative) over {n} rows')
if not (n > 10 and d <= a.front_tol):
    print(f'FAIL: fronts differ by more than {a.front_tol:g}')
    ok = False
if a.restart:
    sphwave, mpiexec, work = a.restart
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run = [mpiexec, '-n', str(a.ranks), '--oversubscribe', sphwave] + opts + ['-output_dir', work]
    p = subprocess.run(run + ['-sph_max_steps', str(a.stop_step)], capture_output=True, text=True, timeout=600)
    ck = os.path.join(work, 'checkpoint.h5')
    if p.returncode != 0 or not os.path.exists(ck):
        print(f'FAIL: the stopped run (exit {p.returncode}) left no checkpoint:\n{p.stdout}{p.stderr}')
        sys.exit(1)
    with h5py.File(ck, 'r') as h:
        ck_t, ck_step, ck_cuts = float(h.attrs['t']), int(h.attrs['step']), int(h.attrs['nrebalance'])
    p = subprocess.run(run + ['-restart', ck], capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        print(f'FAIL: the restart exited {p.returncode}:\n{p.stdout}{p.stderr}')
        sys.exit(1)
    r = sphout.summary(work)
    print(f'stopped at step {a.stop_step}, restarted from the checkpoint at t = {ck_t:g} s (step {ck_step}, '
          f'{ck_cuts} new cuts by then): {r["rebalances"]} in all, {r["steps"]} steps; the run never stopped: '
          f'{b["rebalances"]}, {b["steps"]}')
    if r['restarts'] < 1 or r['steps'] != b['steps'] or r['rebalances'] != b['rebalances'] or not r['rebalances'] > ck_cuts:
        print('FAIL: the continued run must cut anew after the restart, and take the steps and new cuts of the run never stopped')
        ok = False
    for name in ('diagnostics.csv', 'front.csv'):
        ra = open(os.path.join(a.balanced, name)).read()
        rb = open(os.path.join(work, name)).read()
        same = ra == rb
        print(f'{name}: {"the same bytes" if same else "DIFFERS"} ({ra.count(chr(10))} rows against {rb.count(chr(10))})')
        ok = ok and same
print('PASS' if ok else 'FAILED')
sys.exit(0 if ok else 1)
