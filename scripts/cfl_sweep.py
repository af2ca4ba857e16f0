#!/usr/bin/python3
"""The largest time-step factor (-sph_cfl) a shipped scene can take: the scene's options file run at a ladder of
CFL numbers, each run's measured records against the run at the smallest (default 0.1), and the largest CFL whose
records all stay within --tol (default 1 %) of it, next to each run's wall time and steps.

What is compared, where the run writes it:
  front.csv    the dam-break front x over time: largest |x - x_ref| over the largest x_ref;
  gauges.csv   every gauge's elevation: rms of the difference over the rms of the reference record;
  period       with -slosh_tilt, the first mode's fitted period (sphout.damped_period): relative difference;
  runup.csv    the largest waterline run-up: relative difference.

  scripts/cfl_sweep.py --opts input/dambreak.opts [--cfl 0.1,0.2,0.3,0.4,0.5,0.6,0.7] [--tol 0.01] [--np 2]
                       [--extra "-sph_tfinal 0.1"] [--reuse] [--out bench] [--bin build/sphwave]
Writes OUT/cfl_<scene file>.csv.
"""
import argparse
import os
import subprocess
import time

import numpy as np

import sphout  # from this folder

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def records(outdir):
    """The records a run wrote that this script compares, as name -> (t, values) or name -> number."""
    out = {}
    p = os.path.join(outdir, 'front.csv')
    if os.path.exists(p):
        f = sphout.read_csv(p)
        xk = [k for k in f if k.startswith('x')]
        if xk:
            out['front'] = (f['t'] if 't' in f else f[list(f)[0]], f[xk[0]])
    p = os.path.join(outdir, 'gauges.csv')
    if os.path.exists(p):
        g = sphout.read_csv(p)
        for k in g:
            if k != 't_s':
                out[k] = (g['t_s'], g[k])
        if 'slosh_tilt' in sphout.run_options(outdir):
            name = [k for k in g if k != 't_s'][0]
            try:
                out['period'] = sphout.damped_period(g['t_s'], g[name] - np.nanmean(g[name]))[0]
            except ValueError:
                pass
    p = os.path.join(outdir, 'runup.csv')
    if os.path.exists(p):
        r = sphout.read_csv(p)
        if 'film_runup_m' in r:
            out['runup'] = float(np.nanmax(r['film_runup_m']))
    return out


def difference(name, a, ref):
    """Relative difference of a record (or number) from the reference run's."""
    if not isinstance(ref, tuple):
        return abs(a / ref - 1)
    t, v = a
    tr, vr = ref
    m = (tr >= max(t[0], tr[0])) & (tr <= min(t[-1], tr[-1])) & np.isfinite(vr)
    vi = np.interp(tr[m], t, v)
    if name == 'front':
        return float(np.max(np.abs(vi - vr[m])) / np.max(np.abs(vr[m])))
    return float(np.sqrt(np.nanmean((vi - vr[m]) ** 2) / np.nanmean(vr[m] ** 2)))


if __name__ == '__main__':
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--opts', required=True)
    ap.add_argument('--cfl', default='0.1,0.2,0.3,0.4,0.5,0.6,0.7')
    ap.add_argument('--tol', type=float, default=0.01)
    ap.add_argument('--np', type=int, default=2)
    ap.add_argument('--extra', default='')
    ap.add_argument('--reuse', action='store_true')
    ap.add_argument('--out', default=os.path.join(ROOT, 'bench'))
    ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'sphwave'))
    a = ap.parse_args()
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    scene = os.path.splitext(os.path.basename(a.opts))[0]
    cfls = sorted(float(c) for c in a.cfl.split(','))
    runs = []
    for c in cfls:
        outdir = os.path.join(a.out, 'cfl', f'{scene}_cfl{c:g}')
        if not a.reuse:
            cmd = ['mpirun', '--oversubscribe', '-n', str(a.np), a.bin, '-options_file', a.opts, '-sph_cfl', f'{c:g}',
                   '-output_interval', '0', '-output_dir', outdir, '-quiet'] + a.extra.split()
            t0 = time.time()
            ok = subprocess.run(cmd, env=env).returncode == 0
            print(f'cfl {c:g}: {"ran" if ok else "FAILED"} in {time.time() - t0:.1f} s', flush=True)
            if not ok:
                runs.append(dict(cfl=c, ok=False))
                continue
        s = sphout.summary(outdir)
        runs.append(dict(cfl=c, ok=True, rec=records(outdir), wall=s['wall_seconds'], steps=s.get('steps', '')))
    ref = runs[0]
    if not ref['ok']:
        raise SystemExit(f'the reference run at CFL {cfls[0]:g} failed')
    rows, best, kept = [], cfls[0], True
    print(f'{scene}: each run against CFL {cfls[0]:g} (limit {100 * a.tol:g} %)')
    for r in runs:  # ascending CFL: the answer is the last one before the first failure or departure
        if not r['ok']:
            print(f'  cfl {r["cfl"]:g}: the run failed')
            rows.append(dict(cfl=r['cfl'], steps='', wall_s='', largest_diff_pct='', status='failed', details=''))
            kept = False
            continue
        diffs = {k: difference(k, r['rec'][k], ref['rec'][k]) for k in ref['rec'] if k in r['rec']}
        worst = max(diffs.values()) if diffs else float('nan')
        kept = kept and worst <= a.tol
        if kept:
            best = r['cfl']
        detail = '; '.join(f'{k} {100 * v:.2f} %' for k, v in diffs.items())
        print(f'  cfl {r["cfl"]:g}: {r["steps"]} steps, {r["wall"]:.1f} s; largest difference {100 * worst:.2f} % ({detail})')
        rows.append(dict(cfl=r['cfl'], steps=r['steps'], wall_s=float(r['wall']), largest_diff_pct=100 * worst,
                         status='ok', details=detail))
    print(f'{scene}: the largest CFL within {100 * a.tol:g} % of CFL {cfls[0]:g} at every CFL up to it: {best:g}')
    os.makedirs(a.out, exist_ok=True)
    sphout.write_rows(os.path.join(a.out, f'cfl_{scene}.csv'), rows)
