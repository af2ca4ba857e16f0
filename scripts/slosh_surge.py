#!/usr/bin/python3
"""Forced surge of Faltinsen et al. (2000) (input/slosh_surge.opts: L = 1.73 m, h = 0.6 m, A = 0.032 m, T = 1.3 s):
the elevation 0.05 m from the left wall against the measured record (tests/data/faltinsen_2000_sloshing_eta.csv,
digitised from their Fig. 7) at each resolution. For every measured crest and trough of at least a quarter of
the record's largest (sphout.crests_and_troughs) it prints the computed extreme's error, then the mean and largest
error in size of crests and troughs and the wall time; writes bench/slosh_surge.csv and bench/slosh_surge.png.

--linear compares instead with the exact linear solution (scripts/slosh_linear.py) for the run's own drive and
tank as laid: with a small --amplitude this measures the scheme apart from the nonlinear physics and from the
record's start. Beside the crests and troughs it prints the error in wave height (crest to following trough, in
which the second-order set-up of crests and troughs cancels) and the record's rms error over the rms of the
reference. --gauge top reads the highest particle above the gauge (gauges_top.csv, PySPH's convention) instead of
the kernel gauge (gauges.csv, fluid fraction 1/2). --theory runs nothing: it prints the exact linear solution
against the record for several starts of the tank (from rest at X = A, the file's; from X = 0 at full speed; and
with half-cosine ramps), which measures how much the start alone moves the comparison.

  scripts/slosh_surge.py --theory
  scripts/slosh_surge.py [--dx 0.02,0.01] [--amplitude 0.032] [--linear] [--gauge kernel|top] [--np 2]
                         [--extra "..."] [--reuse] [--out bench] [--bin build/sphwave]
"""
import argparse
import json
import os
import subprocess
import time

import numpy as np

import slosh_linear  # from this folder
import sphout

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REF = os.path.join(ROOT, 'tests', 'data', 'faltinsen_2000_sloshing_eta.csv')  # a copy of ../shared/reference's


def gauge_record(outdir, gauge):
    """The first gauge's record: the kernel gauge (fluid fraction 1/2) or the highest particle above still water."""
    if gauge == 'top':
        g = sphout.read_csv(os.path.join(outdir, 'gauges_top.csv'))
        name = [k for k in g if k.startswith('top_m_at_x_')][0]
    else:
        g = sphout.read_csv(os.path.join(outdir, 'gauges.csv'))
        name = [k for k in g if k.startswith('eta_m_at_x_')][0]
    return g['t_s'], g[name], float(name.split('_at_x_')[1].rstrip('_m'))


def linear_reference(outdir, x, L, t):
    """The exact linear solution for the run's drive (its options, as the solver read them) at x from the left
    wall of the tank as laid."""
    o = sphout.run_options(outdir)
    s = sphout.summary(outdir)
    if 'slosh_surge_file' in o or 'slosh_roll_amplitude' in o:
        raise SystemExit('--linear: only the sine surge of -slosh_amplitude has a linear reference here')
    T = float(o.get('slosh_period', 1))
    ramp = float(o.get('slosh_ramp', -1))  # the solver's default: one period
    acc = slosh_linear.drive(float(o.get('slosh_amplitude', 0)), T, float(o.get('slosh_phase', 0)),
                             T if ramp < 0 else ramp)
    return dict(t_s=t, eta_m=slosh_linear.surge_eta(x, t, L, s['parameters']['H'], acc,
                                                    g=s['parameters']['g']))


def heights(rows):
    """Wave heights, crest to the following trough, reference and computed: % errors."""
    e = [100.0 * ((a['computed'] - b['computed']) / (a['reference'] - b['reference']) - 1)
         for a, b in zip(rows, rows[1:]) if a['kind'] == 'crest' and b['kind'] == 'trough']
    return np.array(e)


def errors(ref, t, eta):
    rows = sphout.crests_and_troughs(ref['t_s'], ref['eta_m'], t, eta)
    out = {}
    for kind in ('crest', 'trough'):
        e = np.array([r['error_pct'] for r in rows if r['kind'] == kind])
        out[kind] = (float(np.mean(np.abs(e))), float(np.max(np.abs(e))), float(np.mean(e)), len(e))
    hh = heights(rows)
    out['height'] = (float(np.mean(np.abs(hh))) if len(hh) else float('nan'),
                     float(np.max(np.abs(hh))) if len(hh) else float('nan'),
                     float(np.mean(hh)) if len(hh) else float('nan'), len(hh))
    m = (ref['t_s'] >= t[0]) & (ref['t_s'] <= t[-1])
    diff = np.interp(ref['t_s'][m], t, eta) - ref['eta_m'][m]
    out['rms_pct'] = float(100.0 * np.sqrt(np.mean(diff ** 2) / np.mean(ref['eta_m'][m] ** 2)))
    return rows, out


if __name__ == '__main__':
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--dx', default='0.02,0.01')
    ap.add_argument('--amplitude', type=float, default=None, help='-slosh_amplitude (m); default the file\'s 0.032')
    ap.add_argument('--linear', action='store_true', help='compare with the exact linear solution, not the record')
    ap.add_argument('--gauge', choices=('kernel', 'top'), default='kernel')
    ap.add_argument('--theory', action='store_true', help='the linear solution against the record for several starts')
    ap.add_argument('--np', type=int, default=2)
    ap.add_argument('--extra', default='', help='options added to every run, and to the output folder\'s name')
    ap.add_argument('--reuse', action='store_true', help='analyse runs already in OUT instead of running them')
    ap.add_argument('--out', default=os.path.join(ROOT, 'bench'))
    ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'sphwave'))
    ap.add_argument('--ref', default=REF)
    a = ap.parse_args()
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    ref = sphout.read_csv(a.ref)
    if a.theory:
        tt = np.arange(0, 10.0 + 1e-9, 0.005)
        L, x = 1.73, 0.05  # the tank as built (the solver lays 1.725 m at dx 0.015 m, 1.73 m at dx 0.01 m)
        print(f'exact linear solution (slosh_linear.py, {L} m tank, h 0.6 m, A 0.032 m, T 1.3 s, gauge {x} m) against '
              f'the record, by the start of the tank:')
        for phase, ramp, what in ((90, 0, 'from rest at X = A (the file\'s, PySPH\'s)'), (0, 0, 'from X = 0 at full speed'),
                                  (90, 1.3, 'from rest at X = 0, ramped over 1 period'),
                                  (90, 2.6, 'from rest at X = 0, ramped over 2 periods')):
            eta = slosh_linear.surge_eta(x, tt, L, 0.6, slosh_linear.drive(0.032, 1.3, phase, ramp))
            rows, e = errors(ref, tt, eta)
            print(f'  {what:44s}: crests mean {e["crest"][0]:5.1f} % (signed {e["crest"][2]:+5.1f} %), troughs mean '
                  f'{e["trough"][0]:5.1f} % (signed {e["trough"][2]:+5.1f} %), heights mean {e["height"][0]:5.1f} % '
                  f'(signed {e["height"][2]:+5.1f} %), rms {e["rms_pct"]:5.1f} % of the record\'s')
        raise SystemExit(0)
    table, curves = [], []
    extra = a.extra + (f' -slosh_amplitude {a.amplitude:g}' if a.amplitude is not None else '')
    tag = '_'.join(extra.replace('-', '').split())
    for dx in [float(v) for v in a.dx.split(',')]:
        outdir = os.path.join(a.out, 'slosh_surge', f'dx{dx:g}' + (f'_{tag}' if tag else ''))
        if not a.reuse:
            cmd = ['mpirun', '--oversubscribe', '-n', str(a.np), a.bin, '-options_file',
                   os.path.join(ROOT, 'input', 'slosh_surge.opts'), '-sph_dx', f'{dx:g}', '-output_interval', '0',
                   '-output_dir', outdir, '-quiet'] + extra.split()
            t0 = time.time()
            subprocess.run(cmd, env=env, check=True)
            print(f'dx {dx:g}: {time.time() - t0:.1f} s', flush=True)
        s = sphout.summary(outdir)
        L = sphout.tank_length(s, sphout.run_options(outdir))
        t, eta, xg = gauge_record(outdir, a.gauge)
        if a.linear:
            ref = linear_reference(outdir, xg, L, t)
        rows, e = errors(ref, t, eta)
        for r in rows:
            print(f'  {r["kind"]:6s} t = {r["t"]:5.2f} s: {"linear" if a.linear else "measured"} {r["reference"]:+.4f} m, '
                  f'computed {r["computed"]:+.4f} m, {r["error_pct"]:+6.1f} %')
        print(f'dx {dx:g} m (h/dx {0.6 / dx:.0f}, tank laid {L:.3f} m, {s.get("fluid_particles", "?")} fluid particles, '
              f'{s.get("steps", "?")} steps, {s["wall_seconds"]:.0f} s at {s.get("ranks", a.np)} ranks): crests mean '
              f'{e["crest"][0]:.1f} %, largest {e["crest"][1]:.1f} % (mean signed {e["crest"][2]:+.1f} %, {e["crest"][3]}); '
              f'troughs mean {e["trough"][0]:.1f} %, largest {e["trough"][1]:.1f} % (signed {e["trough"][2]:+.1f} %, {e["trough"][3]}); '
              f'heights mean {e["height"][0]:.1f} %, largest {e["height"][1]:.1f} % (signed {e["height"][2]:+.1f} %, '
              f'{e["height"][3]}); rms {e["rms_pct"]:.1f} % of the {"linear solution" if a.linear else "record"}\'s '
              f'({a.gauge} gauge)', flush=True)
        table.append(dict(dx_m=dx, h_over_dx=0.6 / dx, tank_laid_m=L, fluid_particles=s.get('fluid_particles', ''),
                          steps=s.get('steps', ''), ranks=s.get('ranks', a.np), wall_s=s['wall_seconds'],
                          crest_mean_pct=e['crest'][0], crest_max_pct=e['crest'][1], crest_signed_pct=e['crest'][2],
                          trough_mean_pct=e['trough'][0], trough_max_pct=e['trough'][1], trough_signed_pct=e['trough'][2],
                          height_mean_pct=e['height'][0], height_max_pct=e['height'][1], rms_pct=e['rms_pct'],
                          reference='linear' if a.linear else 'faltinsen2000', gauge=a.gauge, options=extra))
        curves.append((dx, t, eta, ref))
    os.makedirs(a.out, exist_ok=True)
    base = os.path.join(a.out, 'slosh_surge' + (f'_{tag}' if tag else '') + ('_linear' if a.linear else '')
                        + ('_top' if a.gauge == 'top' else ''))
    sphout.write_rows(base + '.csv', table)
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(9, 3.5))
        if a.linear and curves:
            ax.plot(curves[-1][3]['t_s'], curves[-1][3]['eta_m'], 'k-', lw=1.5, label='exact linear solution')
        else:
            ax.plot(ref['t_s'], ref['eta_m'], 'ko', ms=3, label='Faltinsen et al. (2000), measured')
        for dx, t, eta, _ in curves:
            ax.plot(t, eta, lw=1, label=f'sphwave dx {dx:g} m')
        ax.set_xlabel('t (s)')
        ax.set_ylabel('elevation 0.05 m from the wall (m)')
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(base + '.png', dpi=120)
    except ImportError:
        pass
    print(f'wrote {base}.csv' + (' and .png' if curves else ''))
