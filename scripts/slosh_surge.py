#!/usr/bin/python3
"""Forced surge of Faltinsen et al. (2000) (input/slosh_surge.opts: L = 1.73 m, h = 0.6 m, A = 0.032 m, T = 1.3 s):
the elevation 0.05 m from the left wall against the measured record (tests/data/faltinsen_2000_sloshing_eta.csv,
digitised from their Fig. 7) at each resolution. For every measured crest and trough of at least a quarter of
the record's largest (sphout.crests_and_troughs) it prints the computed extreme's error, then the mean and largest
error in size of crests and troughs and the wall time; writes bench/slosh_surge.csv and bench/slosh_surge.png.

  scripts/slosh_surge.py [--dx 0.02,0.01] [--np 2] [--extra "..."] [--reuse] [--out bench] [--bin build/sphwave]
"""
import argparse
import json
import os
import subprocess
import time

import numpy as np

import sphout  # from this folder

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REF = os.path.join(ROOT, 'tests', 'data', 'faltinsen_2000_sloshing_eta.csv')  # a copy of ../shared/reference's


def errors(outdir, ref):
    g = sphout.read_csv(os.path.join(outdir, 'gauges.csv'))
    name = [k for k in g if k.startswith('eta_m_at_x_')][0]
    rows = sphout.crests_and_troughs(ref['t_s'], ref['eta_m'], g['t_s'], g[name])
    out = {}
    for kind in ('crest', 'trough'):
        e = np.array([r['error_pct'] for r in rows if r['kind'] == kind])
        out[kind] = (float(np.mean(np.abs(e))), float(np.max(np.abs(e))), float(np.mean(e)), len(e))
    return rows, out, g['t_s'], g[name]


if __name__ == '__main__':
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--dx', default='0.02,0.01')
    ap.add_argument('--np', type=int, default=2)
    ap.add_argument('--extra', default='', help='options added to every run, and to the output folder\'s name')
    ap.add_argument('--reuse', action='store_true', help='analyse runs already in OUT instead of running them')
    ap.add_argument('--out', default=os.path.join(ROOT, 'bench'))
    ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'sphwave'))
    ap.add_argument('--ref', default=REF)
    a = ap.parse_args()
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    ref = sphout.read_csv(a.ref)
    table, curves = [], []
    tag = '_'.join(a.extra.replace('-', '').split())
    for dx in [float(v) for v in a.dx.split(',')]:
        outdir = os.path.join(a.out, 'slosh_surge', f'dx{dx:g}' + (f'_{tag}' if tag else ''))
        if not a.reuse:
            cmd = ['mpirun', '--oversubscribe', '-n', str(a.np), a.bin, '-options_file',
                   os.path.join(ROOT, 'input', 'slosh_surge.opts'), '-sph_dx', f'{dx:g}', '-output_interval', '0',
                   '-output_dir', outdir, '-quiet'] + a.extra.split()
            t0 = time.time()
            subprocess.run(cmd, env=env, check=True)
            print(f'dx {dx:g}: {time.time() - t0:.1f} s', flush=True)
        s = sphout.summary(outdir)
        L = sphout.tank_length(s, sphout.run_options(outdir))
        rows, e, t, eta = errors(outdir, ref)
        for r in rows:
            print(f'  {r["kind"]:6s} t = {r["t"]:5.2f} s: measured {r["reference"]:+.4f} m, computed {r["computed"]:+.4f} m, '
                  f'{r["error_pct"]:+6.1f} %')
        print(f'dx {dx:g} m (h/dx {0.6 / dx:.0f}, tank laid {L:.3f} m, {s.get("fluid_particles", "?")} fluid particles, '
              f'{s.get("steps", "?")} steps, {s["wall_seconds"]:.0f} s at {s.get("ranks", a.np)} ranks): crests mean '
              f'{e["crest"][0]:.1f} %, largest {e["crest"][1]:.1f} % (mean signed {e["crest"][2]:+.1f} %, {e["crest"][3]}); '
              f'troughs mean {e["trough"][0]:.1f} %, largest {e["trough"][1]:.1f} % (signed {e["trough"][2]:+.1f} %, {e["trough"][3]})',
              flush=True)
        table.append(dict(dx_m=dx, h_over_dx=0.6 / dx, tank_laid_m=L, fluid_particles=s.get('fluid_particles', ''),
                          steps=s.get('steps', ''), ranks=s.get('ranks', a.np), wall_s=s['wall_seconds'],
                          crest_mean_pct=e['crest'][0], crest_max_pct=e['crest'][1], crest_signed_pct=e['crest'][2],
                          trough_mean_pct=e['trough'][0], trough_max_pct=e['trough'][1], trough_signed_pct=e['trough'][2],
                          options=a.extra))
        curves.append((dx, t, eta))
    os.makedirs(a.out, exist_ok=True)
    base = os.path.join(a.out, 'slosh_surge' + (f'_{tag}' if tag else ''))
    sphout.write_rows(base + '.csv', table)
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(9, 3.5))
        ax.plot(ref['t_s'], ref['eta_m'], 'ko', ms=3, label='Faltinsen et al. (2000), measured')
        for dx, t, eta in curves:
            ax.plot(t, eta, lw=1, label=f'sphwave dx {dx:g} m')
        ax.set_xlabel('t (s)')
        ax.set_ylabel('elevation 0.05 m from the wall (m)')
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(base + '.png', dpi=120)
    except ImportError:
        pass
    print(f'wrote {base}.csv' + (' and .png' if curves else ''))
