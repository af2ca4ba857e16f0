#!/usr/bin/python3
"""Run time against error: every validation case of sphwave at a ladder of resolutions (dx halving), with the
scheme's options varied one at a time, each run's error against its reference next to its wall time, particles,
steps, throughput and peak memory. One table, a work-precision plot and a convergence plot.

Cases and their error (all in %; "error" is the absolute value, "signed" keeps the sign):
  dambreak_front        Martin & Moyce (1952), a = 2.25 in, n^2 = 2 (tests/data/martin_moyce_1952_n2_a2.25in.csv): the
                        run goes to T = t sqrt(2g/a) = 3.5; error = mean over the measured points with 1 <= T <= 3.5
                        (T = 1.22, 2.00, 2.55, 3.35) of |Z_sph(T) / Z_measured - 1|, Z = x_front / a (front.csv,
                        interpolated in T). Resolution a/dx.
  still_bed_pressure    still water H = 0.1 m in a 2H-long tank for 1 s = 10 sqrt(H/g): |mean p / mean rho0 g (H - y) - 1|
                        over the lowest fluid row (3 dx clear of the side walls) in the last snapshot, as
                        tests/check_still.py. Resolution H/dx.
  still_spurious_velocity  the same runs: max |v| over the last fifth of the run (diagnostics.csv), in % of sqrt(gH).
  solitary_celerity     Goring's piston (H/d = 0.2, d = 0.1 m) as tests/check_solitary.py: crest speed fitted to the crest
                        times at the gauges more than 2 d from the paddle, against sqrt(g (d + H)). Resolution d/dx.
  solitary_height       the same runs: crest height at the gauge 10 depths from the paddle against H.
  piston_height         periodic piston waves, k d = 1, H = 10 mm, d = 0.1 m (the validation test's set-up, as
                        tests/check_paddle_waves.py): first-harmonic height one wavelength from the paddle, in the
                        window after the ramped front and before the end wall's reflection, against Biesel's H/S times
                        the stroke (tests/data/biesel_transfer_functions_computed.csv). Resolution d/dx.
  runup_nonbreaking     solitary wave H/d = 0.02 placed in the basin (crest 2.5/k from the left wall, toe 2.5/k ahead of
                        it; Synolakis' set-up has the toe at arccosh(sqrt 20)/k = 2.09/k) on a 1:19.85 beach: maximum
                        run-up (runup.csv) against Synolakis' law R/d = 2.831 sqrt(cot beta) (H/d)^1.25 (see
                        scripts/runup_sweep.py). Resolution d/dx.
  runup_breaking        the same at H/d = 0.3 (breaks: the law holds below H/d = 0.045): R/d reported, no error.
  runup_breaking_film   the same runs, run-up as the waterline of the connected water body: where the film joined to
                        the water below first thins below 2 mm (-runup_film, 0.02 d), its surface's height
                        (runup.csv's film_runup_m; sph_runup.h): a lone particle or a drop ahead does not count.
  sloshing_period       free sloshing of the first mode in a closed tank L = 0.4 m, h = 0.2 m from a tilted surface
                        (a = 0.01 m, as the slosh_free ctest) for 2.3 s: period of a damped sinusoid fitted to the
                        gauge 0.02 m from the left wall against linear theory (scripts/sphout.py). Resolution h/dx.

Option sets, every scheme option given explicitly on the command line (no options file is read): base = -sph_alpha
0.01 -sph_beta 0 -sph_delta 0.1 -sph_delta_hydrostatic true -sph_kgc false -sph_hcoef 1.3 -sph_wall_rows 3 -sph_cfl
0.3 -sph_visc_boundary 1 -sph_boundary_clamp false -sph_wall adami -sph_wall_guard true -sph_bcoef 200 -sph_max_density_dev 0.2;
seed = base with alpha 0, delta 0 and the dynamic walls without the guard (the paper's scheme, density limit 0.3 as
input/seed_scheme.opts); and one-at-a-time variations of base: alpha0, alpha0.1, delta0, kgc, dynamic (-sph_wall
dynamic -sph_wall_guard false, the seed's walls), h2 (-sph_hcoef
2, with 4 wall rows), rows4, cfl0.2, cfl0.4, freeslip (-sph_visc_boundary 0: no viscosity between fluid and walls).

Full form: four resolutions per case; base at 2 ranks on all four and at 1 rank on the coarser three, every other set
at 2 ranks on the coarser three, except: piston, the coarser two; run-up at H/d = 0.02, only base and freeslip
(freeslip at d/dx = 12 and 24: below, the run-up is under a spacing); breaking run-up, the sets on the coarser two
and freeslip on all four. 189 runs, about 100 minutes on an idle 2-core machine by the model (--dry-run prints the
run list and the estimate). --quick: two resolutions, fewer cases and sets, about 3
minutes on an idle 2-core machine. One solver job at a time. Runs go to OUT/accuracy/<case>_<set>_r<res>_np<ranks>;
--reuse analyses a run whose output is there (summary.json) instead of running it again (failed runs too), and with
--only-finished the table and plots cover only what is done.

Peak memory: the largest rank's maximum resident set size (GNU time's %M around each rank, files maxrss_kB.<rank> in
the run's folder, with the rank's CPU seconds). Wall time: the solver's own (summary.json wall_seconds, set-up
excluded); mpirun_s is the whole job's. Both depend on what else runs on the machine: each row has the 1-minute load
average at its start. A run the solver stops ("The run failed at step ...", non-zero exit) stays in the table as
failed with its cause and an empty error; the sets go on.

Writes OUT/accuracy_<form>.csv, OUT/accuracy_<form>_work_precision.png (error against wall time, log-log, a panel
per case, a line per option set) and OUT/accuracy_<form>_convergence.png (error against resolution), prints the
table, the observed orders log2(e(dx) / e(dx/2)) and, per case, the cheapest option set reaching 5 % and 10 %.

  scripts/bench_accuracy.py [--quick] [--dry-run] [--reuse] [--bin build/sphwave] [--out bench]
      [--only-finished] [--cases dambreak,still,...] [--sets base,kgc,...] [--levels N] [--ranks 1,2] [--timeout-factor 8]
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

import numpy as np

import sphout  # from this folder

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
G = 9.81

# ---- option sets: every scheme option explicit ----
BASE = dict(sph_kernel='cubic', sph_alpha=0.01, sph_beta=0, sph_nu=0, sph_nu_alpha=0, sph_delta=0.1, sph_delta_hydrostatic='true', sph_kgc='false', sph_hcoef=1.3,
            sph_wall_rows=3, sph_cfl=0.3, sph_visc_boundary=1, sph_boundary_clamp='false', sph_wall='adami', sph_wall_guard='true',
            sph_bcoef=200, sph_max_density_dev=0.2)
VARIATIONS = {
    'base': {},
    'seed': dict(sph_alpha=0, sph_delta=0, sph_max_density_dev=0.3, sph_wall='dynamic', sph_wall_guard='false', sph_wall_rows=2),  # as input/seed_scheme.opts
    'alpha0': dict(sph_alpha=0),
    'alpha0.1': dict(sph_alpha=0.1),
    'delta0': dict(sph_delta=0),
    'kgc': dict(sph_kgc='true'),
    'dynamic': dict(sph_wall='dynamic', sph_wall_guard='false', sph_wall_rows=2),  # the seed's walls
    'h2': dict(sph_hcoef=2.0, sph_wall_rows=4),  # with the rows that fill its support
    'rows4': dict(sph_wall_rows=4),
    'cfl0.2': dict(sph_cfl=0.2),
    'cfl0.4': dict(sph_cfl=0.4),
    'freeslip': dict(sph_visc_boundary=0),  # walls without viscosity: what run-up loses to them
    # the wave set of input/piston.opts: Wendland at h = 2 dx, correction, laminar nu = 0.0023 h c0 / 8, free-slip
    'wave': dict(sph_kernel='wendland', sph_hcoef=2.0, sph_wall_rows=4, sph_kgc='true', sph_alpha=0,
                 sph_nu_alpha=0.0023, sph_visc_boundary=0),
}
SET_NAMES = list(VARIATIONS)


def option_set(name):
    o = dict(BASE)
    o.update(VARIATIONS[name])
    return o


def opt_args(o):
    return sum([[f'-{k}', f'{v:g}' if isinstance(v, float) else str(v)] for k, v in o.items()], [])


# ---- cases ----
A_DB = 0.05715  # Martin & Moyce's a = 2.25 in
T_DB = 3.5      # dam break runs to T = t sqrt(2g/a) = 3.5
D = 0.1         # depth of the still tank and the flume cases


def solitary_k(hd, d=D):
    return math.sqrt(3 * hd / 4) / d


def runup_geometry(hd, tail=2.5, after=2.5, beach_top=None):
    """Crest at tail/k, toe tail/k ahead of it (rounded up to a multiple of d, so every dx of the ladder lays the same
    beach), beach to beach_top above the bed, run for (toe - x0)/c + after d cot / sqrt(g d)."""
    cot = 19.85
    k = solitary_k(hd)
    x0 = tail / k
    toe = math.ceil(2 * x0 / D - 1e-9) * D
    law = 2.831 * math.sqrt(cot) * hd ** 1.25
    if beach_top is None:
        beach_top = D + max(3 * law * D, 0.5 * D)
    L = math.ceil((toe + beach_top * cot) / D - 1e-9) * D
    c = math.sqrt(G * D * (1 + hd))
    tend = (toe - x0) / c + after * D * cot / math.sqrt(G * D)
    return dict(cot=cot, x0=x0, toe=toe, L=L, top=beach_top, tend=tend, law=law, hd=hd,
                area=toe * D + 0.5 * D * D * cot)


RU_NB = runup_geometry(0.02)
RU_BR = runup_geometry(0.3, beach_top=2.5 * D)
PISTON = dict(T=0.7269, stroke=0.010185, L=1.75, tend=4.25, gauges=(0.3142, 0.6283))


def case_dambreak(dx):
    return (['-scene', 'dambreak', '-dambreak_width', f'{A_DB:g}', '-dambreak_height', f'{2 * A_DB:g}',
             '-tank_length', f'{8 * A_DB:g}', '-tank_height', f'{3 * A_DB:g}', '-sph_dx', f'{dx:.8g}',
             '-sph_tfinal', f'{T_DB / math.sqrt(2 * G / A_DB):.6g}', '-output_diag_interval', '0.001'],
            T_DB / math.sqrt(2 * G / A_DB), 2 * A_DB * A_DB, 2 * A_DB)


def case_still(dx):
    return (['-scene', 'still', '-tank_length', f'{2 * D:g}', '-tank_height', f'{1.5 * D:g}', '-tank_depth', f'{D:g}',
             '-sph_dx', f'{dx:.8g}', '-sph_tfinal', '1', '-output_interval', '1', '-output_diag_interval', '0.01'],
            1.0, 2 * D * D, D)


def case_solitary(dx):
    return (['-scene', 'flume', '-tank_length', '1.5', '-tank_height', f'{2 * D:g}', '-tank_depth', f'{D:g}',
             '-sph_dx', f'{dx:.8g}', '-wavemaker', 'piston', '-wavemaker_stroke_type', 'solitary', '-wavemaker_hd', '0.2',
             '-sph_tfinal', '2.05', '-gauge_x', '0.3,0.5,0.7,0.9,1.0,1.1', '-measure_interval', '0.005'],
            2.05, 1.5 * D, D)


def case_piston(dx):
    p = PISTON
    return (['-scene', 'flume', '-tank_length', f'{p["L"]:g}', '-tank_height', f'{2 * D:g}', '-tank_depth', f'{D:g}',
             '-sph_dx', f'{dx:.8g}', '-wavemaker', 'piston', '-wavemaker_stroke_type', 'periodic',
             '-wavemaker_period', f'{p["T"]:g}', '-wavemaker_stroke', f'{p["stroke"]:g}', '-wavemaker_ramp', f'{p["T"]:g}',
             '-sph_tfinal', f'{p["tend"]:g}', '-gauge_x', ','.join(f'{x:g}' for x in p['gauges']), '-measure_interval', '0.005'],
            p['tend'], p['L'] * D, D)


def case_slosh(dx):
    return (['-scene', 'slosh', '-tank_length', '0.4', '-tank_height', '0.4', '-tank_depth', '0.2', '-slosh_tilt', '0.01',
             '-sph_dx', f'{dx:.8g}', '-sph_tfinal', '2.3', '-gauge_x', '0.02', '-measure_interval', '0.005',
             '-output_interval', '0'], 2.3, 0.4 * 0.2, 0.2)


def runup_args(r, dx):
    return (['-scene', 'flume', '-tank_length', f'{r["L"]:.6g}', '-tank_height', f'{r["top"] + D:.6g}',
             '-tank_depth', f'{D:g}', '-sph_dx', f'{dx:.8g}', '-beach_toe', f'{r["toe"]:.6g}', '-beach_cot', f'{r["cot"]:g}',
             '-solitary_hd', f'{r["hd"]:g}', '-solitary_x', f'{r["x0"]:.6g}', '-sph_tfinal', f'{r["tend"]:.6g}',
             '-measure_interval', f'{0.02 * math.sqrt(D / G):.6g}'],
            r['tend'], r['area'], D)


# name: builder(dx), length the resolution divides, its label, full ladder, quick ladder, option sets in quick,
# metrics it gives
CASES = {
    'dambreak': dict(build=case_dambreak, length=A_DB, res='a/dx', full=[10, 20, 40, 80], quick=[10, 20],
                     quick_sets=['base', 'seed', 'kgc', 'h2', 'cfl0.4', 'dynamic'], metrics=['dambreak_front']),
    'still': dict(build=case_still, length=D, res='H/dx', full=[10, 20, 40, 80], quick=[10, 20],
                  quick_sets=['base', 'seed', 'delta0', 'rows4'], metrics=['still_bed_pressure', 'still_spurious_velocity']),
    'solitary': dict(build=case_solitary, length=D, res='d/dx', full=[5, 10, 20, 40], quick=[5, 10],
                     quick_sets=['base', 'alpha0', 'kgc'], metrics=['solitary_celerity', 'solitary_height']),
    'piston': dict(build=case_piston, length=D, res='d/dx', full=[5, 10, 20, 40], quick=[5, 10],
                   quick_sets=['base', 'kgc', 'h2'], metrics=['piston_height'], var_levels=(0, 1)),
    'slosh': dict(build=case_slosh, length=0.2, res='h/dx', full=[10, 20, 40, 80], quick=[10, 20],
                  quick_sets=['base', 'kgc'], metrics=['sloshing_period'], var_levels=(0, 1), set_levels={'kgc': (0, 1, 2)}),
    # at d/dx = 3 the law's run-up is a third of a spacing, below what runup.csv reads for still water: no set but
    # base is run there
    'runup': dict(build=lambda dx: runup_args(RU_NB, dx), length=D, res='d/dx', full=[3, 6, 12, 24], quick=[3, 6],
                  quick_sets=['base'], metrics=['runup_nonbreaking'], full_sets=['base', 'freeslip'],
                  set_levels={'freeslip': (2, 3)}),
    'runup_break': dict(build=lambda dx: runup_args(RU_BR, dx), length=D, res='d/dx', full=[3, 6, 12, 24], quick=None,
                        quick_sets=[], metrics=['runup_breaking', 'runup_breaking_film'], var_levels=(0, 1),
                        set_levels={'freeslip': (0, 1, 2, 3), 'wave': (0, 1, 2, 3)}),
}
METRICS = [m for c in CASES.values() for m in c['metrics']]
REPORT_ONLY = ('runup_breaking', 'runup_breaking_film')  # values without a reference: R/d


# ---- analysis: each returns {metric: (value, reference, error_pct or None, signed_pct or None)} ----
def crest(t, eta):
    """Time and height of the maximum, refined by a parabola through the three samples around it (None at an end)."""
    e = np.where(np.isfinite(eta), eta, -np.inf)
    i = int(np.argmax(e))
    if i == 0 or i == len(e) - 1:
        return None
    y0, y1, y2 = e[i - 1], e[i], e[i + 1]
    den = y0 - 2 * y1 + y2
    s = 0.5 * (y0 - y2) / den if den < 0 else 0.0
    return t[i] + s * 0.5 * (t[i + 1] - t[i - 1]), y1 - 0.25 * (y0 - y2) * s


def pct(v, ref):
    e = (v / ref - 1) * 100
    return abs(e), e


def an_dambreak(outdir, s):
    ref = sphout.read_csv(os.path.join(ROOT, 'tests', 'data', 'martin_moyce_1952_n2_a2.25in.csv'))
    f = sphout.read_csv(os.path.join(outdir, 'front.csv'))
    sel = (ref['T'] >= 1.0) & (ref['T'] <= T_DB)
    if f['T'].max() < ref['T'][sel].max():
        raise ValueError(f'front.csv ends at T = {f["T"].max():.2f}')
    Z = np.interp(ref['T'][sel], f['T'], f['Z'])
    rel = Z / ref['Z'][sel] - 1
    return {'dambreak_front': (Z.mean(), ref['Z'][sel].mean(), 100 * np.abs(rel).mean(), 100 * rel.mean())}


def an_still(outdir, s):
    par = s['parameters']
    H, dx, g, rho0 = par['H'], par['dx'], par['g'], par['rho0']
    diag = sphout.read_csv(os.path.join(outdir, 'diagnostics.csv'))
    t = diag['t_s']
    vmax = diag['max_speed_m_s'][t >= 0.8 * t[-1]].max()
    snap = sphout.load_snapshot(sphout.snapshots(outdir)[-1])
    x, y = snap['Coordinates'][:, 0], snap['Coordinates'][:, 1]
    fluid = snap['Kind'] == 0
    L = x[fluid].max() + 0.5 * dx
    row = fluid & (y < dx) & (x > 3 * dx) & (x < L - 3 * dx)
    if row.sum() < 2:
        raise ValueError('bed row has fewer than 2 particles')
    p, ph = snap['Pressure'][row].mean(), (rho0 * g * (H - y[row])).mean()
    e, es = pct(p, ph)
    vr = math.sqrt(g * H)
    return {'still_bed_pressure': (p, ph, e, es), 'still_spurious_velocity': (vmax, vr, 100 * vmax / vr, 100 * vmax / vr)}


def an_solitary(outdir, s):
    d, g = s['parameters']['H'], s['parameters']['g']
    H = 0.2 * d
    gz = sphout.read_csv(os.path.join(outdir, 'gauges.csv'))
    xs, tc, hc = [], [], []
    for name, eta in gz.items():
        if name == 't_s':
            continue
        c = crest(gz['t_s'], eta)
        if c is not None:
            xs.append(sphout.gauge_x(name)); tc.append(c[0]); hc.append(c[1])
    xs, tc, hc = map(np.array, (xs, tc, hc))
    far = xs >= 0.99 * 10 * d
    fit = xs > 2 * d
    if fit.sum() < 3 or not far.any():
        raise ValueError('fewer than three crests, or none 10 depths out')
    c = np.polyfit(tc[fit], xs[fit], 1)[0]
    cth = math.sqrt(g * (d + H))
    h = hc[int(np.argmax(far))]
    return {'solitary_celerity': (c, cth) + pct(c, cth), 'solitary_height': (h, H) + pct(h, H)}


def an_piston(outdir, s):
    p = PISTON
    d, g = s['parameters']['H'], s['parameters']['g']
    k, lam, cg = sphout.linear_wave(p['T'], d, g)
    ref = sphout.read_csv(os.path.join(ROOT, 'tests', 'data', 'biesel_transfer_functions_computed.csv'))
    Hth = np.interp(k * d, ref['kh'], ref['HS_piston']) * p['stroke']
    gz = sphout.read_csv(os.path.join(outdir, 'gauges.csv'))
    t = gz['t_s']
    name = min((n for n in gz if n != 't_s'), key=lambda n: abs(sphout.gauge_x(n) - lam))
    x = sphout.gauge_x(name)
    t0, t1 = p['T'] + x / cg + p['T'], min((2 * p['L'] - x) / cg, t[-1])
    sel = (t >= t0) & (t <= t1) & np.isfinite(gz[name])
    if t1 - t0 < 2 * p['T'] or sel.sum() < 20:
        raise ValueError('window shorter than two periods')
    Hm, _ = sphout.first_harmonic(t[sel], gz[name][sel], p['T'])
    return {'piston_height': (Hm, Hth) + pct(Hm, Hth)}


def an_slosh(outdir, s):
    g = sphout.read_csv(os.path.join(outdir, 'gauges.csv'))
    name = [n for n in g if n != 't_s'][0]
    if not np.all(np.isfinite(g[name])):
        raise ValueError('the surface left the gauge')
    T, _, _ = sphout.damped_period(g['t_s'], g[name])
    ref = sphout.sloshing_period_linear(sphout.tank_length(s, sphout.run_options(outdir)), s['parameters']['H'], G)
    return {'sloshing_period': (T, ref, 100 * abs(T / ref - 1), 100 * (T / ref - 1))}


def an_runup(geo, metric, report_only):
    def one(outdir, s, ru, col):
        # the highest run-up once the crest has reached the toe; if it never exceeds what runup.csv reads for the still
        # water at t = 0 (the top fluid particle at the shoreline, a quarter spacing above it at d/dx = 3 and 6) the run
        # cannot resolve it; a maximum at the end means run longer
        d = s['parameters']['H']
        t = ru['t_s']
        late = t >= (geo['toe'] - geo['x0']) / math.sqrt(G * d * (1 + geo['hd']))
        R = np.nanmax(ru[col][late]) / d
        if R * d <= ru[col][0] + 0.02 * s['parameters']['dx']:
            ke = sphout.read_csv(os.path.join(outdir, 'diagnostics.csv'))['kinetic_J_per_m']
            raise ValueError(f'unresolved: the run-up never rises above the still-water reading at t = 0 '
                             f'({ru[col][0] / s["parameters"]["dx"]:.2f} dx; the law\'s R is {geo["law"] * d / s["parameters"]["dx"]:.2f} dx); '
                             f'kinetic energy at the end {100 * ke[-1] / ke[0]:.1f} % of the initial wave\'s')
        if t[late][int(np.nanargmax(ru[col][late]))] > t[0] + 0.97 * (t[-1] - t[0]):
            raise ValueError('the run-up is still rising at the end of the run')
        if report_only:
            return (R, geo['law'], None, None)
        return (R, geo['law']) + pct(R, geo['law'])

    def an(outdir, s):
        # each measure on its own: the highest particle (runup_m), and, in runs that have it, the waterline of the
        # connected body (film_runup_m); a measure without a result is its reason, the other still counts
        ru = sphout.read_csv(os.path.join(outdir, 'runup.csv'))
        out = {}
        for col, m in (('runup_m', metric), ('film_runup_m', metric + '_film')):
            if col not in ru:
                continue
            try:
                out[m] = one(outdir, s, ru, col)
            except ValueError as e:
                out[m] = str(e)
        if not any(isinstance(v, tuple) for v in out.values()):
            raise ValueError(out.get(metric, 'no run-up record'))
        return out
    return an


ANALYSE = {'slosh': an_slosh, 'dambreak': an_dambreak, 'still': an_still, 'solitary': an_solitary, 'piston': an_piston,
           'runup': an_runup(RU_NB, 'runup_nonbreaking', False), 'runup_break': an_runup(RU_BR, 'runup_breaking', True)}


# ---- the plan ----
def plan(a):
    runs = []
    cases = a.cases.split(',') if a.cases else list(CASES)
    for cname in cases:
        c = CASES[cname]
        ladder = c['quick'] if a.quick else c['full']
        if ladder is None:
            continue
        if a.levels:
            ladder = ladder[:a.levels]
        sets = c['quick_sets'] if a.quick else c.get('full_sets', SET_NAMES)
        if a.sets:
            sets = [s for s in a.sets.split(',') if a.sets_override or s in sets]
        if a.ladder:  # resolutions beyond the form's: every chosen set at each, at 2 ranks
            for sname in sets:
                for res in a.ladder:
                    if 2 in a.ranks:
                        runs.append(dict(case=cname, set=sname, res=res, ranks=2))
            continue
        for sname in sets:
            for i, res in enumerate(ladder):
                ranks = [2, 1] if sname == 'base' else [2]
                if not a.quick and i == len(c['full']) - 1:  # the finest: base (and sets asking for it) at 2 ranks only
                    if sname != 'base' and i not in c.get('set_levels', {}).get(sname, ()):
                        continue
                    ranks = [2]
                levels = c.get('set_levels', {}).get(sname, c.get('var_levels', (0, 1, 2)))
                if not a.quick and sname != 'base' and i not in levels:
                    continue
                if a.quick and cname == 'runup' and i == 1:
                    ranks = [2]
                for np_ in ranks:
                    if np_ in a.ranks:
                        runs.append(dict(case=cname, set=sname, res=res, ranks=np_))
    return runs


def run_dir(a, r):
    return os.path.join(a.out, 'accuracy', f'{r["case"]}_{r["set"]}_r{r["res"]:g}_np{r["ranks"]}')


def model_seconds(r):
    """Solver wall seconds of a run on an idle machine: fluid particles (fluid area / dx^2) x steps (t_end c0 / (cfl h),
    the acoustic limit) over 2.2e6 fluid particle-steps/s on 2 ranks (1.2e6 on 1), divided by (hcoef/1.3)^2 for the
    neighbours and by 1.25 with the kernel gradient correction."""
    c = CASES[r['case']]
    o = option_set(r['set'])
    dx = c['length'] / r['res']
    _, tend, area, H = c['build'](dx)
    steps = tend * math.sqrt(o['sph_bcoef'] * G * H) / (o['sph_cfl'] * o['sph_hcoef'] * dx)
    thr = (2.2e6 if r['ranks'] >= 2 else 1.2e6) / (o['sph_hcoef'] / 1.3) ** 2 / (1.25 if o['sph_kgc'] == 'true' else 1)
    return area / dx ** 2 * steps / thr


def estimate(a, r, done):
    """Wall seconds of a planned run: the model (model_seconds) times the median ratio measured / modelled of the
    finished runs of the same case, set and ranks (else the same case and ranks, else the same ranks), so it carries
    the load those runs had; plus 1 s of start-up. Small runs are overhead-bound, so the ratio of coarse runs
    overestimates fine ones."""
    for key in (('case', 'set', 'ranks'), ('case', 'ranks'), ('ranks',)):
        ratios = [x['wall'] / model_seconds(x) for x in done if all(x[k] == r[k] for k in key)]
        if ratios:
            return model_seconds(r) * float(np.median(ratios)) + 1
    return model_seconds(r) + 1


def finished(a, r):
    return os.path.exists(os.path.join(run_dir(a, r), 'summary.json'))


def scan_done(a):
    """Finished runs under OUT/accuracy (for the estimate)."""
    done = []
    base = os.path.join(a.out, 'accuracy')
    if not os.path.isdir(base):
        return done
    for n in os.listdir(base):
        m = re.match(r'(.+)_(' + '|'.join(re.escape(s) for s in SET_NAMES) + r')_r([0-9.]+)_np(\d+)$', n)
        p = os.path.join(base, n, 'summary.json')
        if m and m.group(1) in CASES and os.path.exists(p):
            s = json.load(open(p))
            if 'failure' not in s and s.get('wall_seconds'):
                done.append(dict(case=m.group(1), set=m.group(2), res=float(m.group(3)), ranks=int(m.group(4)),
                                 wall=s['wall_seconds']))
    return done


# ---- running one ----
def execute(a, r, est):
    outdir = run_dir(a, r)
    c = CASES[r['case']]
    dx = c['length'] / r['res']
    args = c['build'](dx)[0] + opt_args(option_set(r['set'])) + ['-output_dir', outdir, '-quiet']
    os.makedirs(outdir, exist_ok=True)
    for f in os.listdir(outdir):  # a stale summary.json or maxrss file must not pass for this run's
        if f == 'summary.json' or f.startswith('maxrss_kB.') or f == 'bench_run.json':
            os.remove(os.path.join(outdir, f))
    # idle ranks yield the core (as tests/CMakeLists.txt runs them): the machine may be shared
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1', OMPI_MCA_mpi_yield_when_idle='1')
    cmd = ['mpirun', '--oversubscribe', '-n', str(r['ranks']), 'sh', '-c',
           'exec /usr/bin/time -f "%M %U %S" -o "$0.$OMPI_COMM_WORLD_RANK" "$@"', os.path.join(outdir, 'maxrss_kB'),
           a.bin] + args
    timeout = max(300.0, a.timeout_factor * est)
    load = os.getloadavg()[0]
    t0 = time.time()
    status = 'ok'
    try:
        p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout,
                           start_new_session=True)
        out, rc = p.stdout, p.returncode
    except subprocess.TimeoutExpired as e:
        out, rc = (e.stdout or b'').decode() if isinstance(e.stdout, bytes) else (e.stdout or ''), -1
        status = f'timeout after {timeout:.0f} s'
    wall = time.time() - t0
    open(os.path.join(outdir, 'log.txt'), 'w').write(' '.join(cmd) + '\n' + out)
    if rc != 0 and status == 'ok':
        m = re.search(r'The run failed at step [^\n]*', out)
        status = 'failed: ' + (m.group(0) if m else f'exit status {rc}: ' + ' '.join(out.strip().splitlines()[-1:]))
    json.dump(dict(status=status, mpirun_s=wall, load_at_start=load, returncode=rc, command=cmd), open(os.path.join(outdir, 'bench_run.json'), 'w'))


def collect(a, r):
    """Rows of the table for one run (one per metric)."""
    outdir = run_dir(a, r)
    c = CASES[r['case']]
    info = {}
    if os.path.exists(os.path.join(outdir, 'bench_run.json')):
        info = json.load(open(os.path.join(outdir, 'bench_run.json')))
    status = info.get('status', 'ok')
    s = {}
    try:
        s = sphout.summary(outdir)
    except (OSError, ValueError):
        if status == 'ok':
            status = 'no summary.json'
    if 'failure' in s and not status.startswith('failed'):
        status = 'failed: ' + s['failure']
    rss, cpu = [], []
    for f in os.listdir(outdir) if os.path.isdir(outdir) else []:
        if f.startswith('maxrss_kB.'):  # GNU time's "%M %U %S" (kB, user s, system s); older runs: "%M"
            lines = [l.split() for l in open(os.path.join(outdir, f)).read().split('\n')
                     if l.strip() and l.split()[0].isdigit()]
            if lines:
                rss.append(int(lines[-1][0]))
                if len(lines[-1]) == 3:
                    cpu.append(float(lines[-1][1]) + float(lines[-1][2]))
    res = {}
    if status == 'ok':
        try:
            res = ANALYSE[r['case']](outdir, s)
        except (ValueError, KeyError, OSError, IndexError) as e:
            status = f'no result: {e}'
    rows = []
    for m in c['metrics']:
        v = res.get(m)
        mstatus = status
        if isinstance(v, str):  # this measure has no result, the run's others do
            mstatus, v = f'no result: {v}', None
        rows.append(dict(case=m, option_set=r['set'], resolution_name=c['res'], resolution=r['res'],
                         dx_m=c['length'] / r['res'], fluid_particles=s.get('fluid_particles', ''),
                         boundary_particles=s.get('boundary_particles', ''), steps=s.get('steps', ''),
                         ranks=r['ranks'], wall_s=float(s['wall_seconds']) if 'wall_seconds' in s else '',
                         mpirun_s=float(info['mpirun_s']) if 'mpirun_s' in info else '',
                         fluid_particle_steps_per_s=float(s['fluid_particle_steps_per_second']) if s.get('fluid_particle_steps_per_second') else '',
                         peak_rss_MB_largest_rank=float(max(rss) / 1024) if rss else '',
                         cpu_s_all_ranks=float(sum(cpu)) if cpu else '',
                         load_1min_at_start=float(info['load_at_start']) if 'load_at_start' in info else '',
                         value=float(v[0]) if v else '', reference=float(v[1]) if v else '',
                         error_pct=float(v[2]) if v and v[2] is not None else '',
                         signed_pct=float(v[3]) if v and v[3] is not None else '',
                         status=(mstatus if v is None or v[2] is not None else 'ok (report only)').replace(',', ';').replace('\n', ' ')[:300],
                         run=os.path.basename(outdir)))
    return rows


# ---- main ----
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('--quick', action='store_true', help='two resolutions, a subset of cases and option sets (< 5 min)')
ap.add_argument('--dry-run', action='store_true', help='print the run list and its estimated time, run nothing')
ap.add_argument('--reuse', action='store_true', help='analyse runs whose output is there instead of running them again')
ap.add_argument('--only-finished', action='store_true', help='with --reuse: leave out the planned runs not done yet (a partial table)')
ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'sphwave'))
ap.add_argument('--out', default=os.path.join(ROOT, 'bench'))
ap.add_argument('--cases', default='', help=f'comma-separated subset of {",".join(CASES)}')
ap.add_argument('--sets', default='', help=f'comma-separated subset of {",".join(SET_NAMES)}')
ap.add_argument('--sets-override', action='store_true', help='--sets replaces the form\'s sets instead of filtering them')
ap.add_argument('--levels', type=int, default=0, help='only the N coarsest resolutions of each ladder')
ap.add_argument('--ranks', default='1,2')
ap.add_argument('--ladder', default='', help='comma-separated resolutions replacing each chosen case\'s ladder '
                '(every chosen set at each, 2 ranks; e.g. --cases runup_break --sets base,freeslip --ladder 48)')
ap.add_argument('--timeout-factor', type=float, default=8.0, help='a run is stopped after this times its estimate (at least 300 s)')
ap.add_argument('--markdown', action='store_true', help='also write OUT/accuracy_<form>.md: the tables for the README')
ap.add_argument('--tag', default='', help='name of the table and plots (default quick or full)')
a = ap.parse_args()
a.ranks = [int(v) for v in a.ranks.split(',')]
a.ladder = [float(v) for v in a.ladder.split(',')] if a.ladder else []
a.bin = os.path.abspath(a.bin)
form = a.tag or ('quick' if a.quick else 'full')

runs = plan(a)
if a.reuse and a.only_finished:
    runs = [r for r in runs if finished(a, r)]
done = scan_done(a)
todo = [r for r in runs if not (a.reuse and finished(a, r))]
ests = {id(r): estimate(a, r, done) for r in runs}
total = sum(ests[id(r)] for r in todo)
print(f'{form} form: {len(runs)} runs, {len(runs) - len(todo)} reused, {len(todo)} to run, estimated {total / 60:.1f} min '
      f'of solver time on this machine (one job at a time)', flush=True)
if a.dry_run:
    by = {}
    for r in runs:
        k = r['case']
        by.setdefault(k, [0, 0.0, 0.0])
        by[k][0] += 1
        by[k][1] += ests[id(r)]
        by[k][2] += ests[id(r)] if r in todo else 0.0
    for r in runs:
        print(f'  {r["case"]:12s} {r["set"]:9s} {CASES[r["case"]]["res"]} = {r["res"]:<4g} np {r["ranks"]}: '
              f'~{ests[id(r)]:7.1f} s{"  (done)" if r not in todo else ""}')
    for k, (n, t, left) in by.items():
        print(f'  {k:12s}: {n:3d} runs, ~{t / 60:6.1f} min ({left / 60:.1f} min left to run)')
    print(f'estimated total {sum(v[1] for v in by.values()) / 60:.1f} min, {total / 60:.1f} min left to run '
          f'(calibrated on {len(done)} finished runs, under the load they ran with)')
    print(f'the model alone (an idle machine, 2.2e6 fluid particle-steps/s on 2 ranks): '
          f'{sum(model_seconds(r) + 1 for r in runs) / 60:.1f} min')
    sys.exit(0)
if not a.reuse or todo:
    if not os.path.exists(a.bin):
        sys.exit(f'bench_accuracy.py: no solver binary {a.bin} (give --bin)')
t_start = time.time()
rows = []
for i, r in enumerate(runs):
    if r in todo:
        print(f'[{i + 1}/{len(runs)}] {r["case"]} {r["set"]} {CASES[r["case"]]["res"]} = {r["res"]:g} on {r["ranks"]} '
              f'rank(s), ~{ests[id(r)]:.0f} s ...', end=' ', flush=True)
        execute(a, r, ests[id(r)])
    else:
        print(f'[{i + 1}/{len(runs)}] {r["case"]} {r["set"]} {CASES[r["case"]]["res"]} = {r["res"]:g} on {r["ranks"]} rank(s) (reused)', end=' ')
    rr = collect(a, r)
    rows += rr
    print('; '.join(f'{x["case"]} {x["error_pct"]:.2f} %' if x['error_pct'] != '' else
                    (f'{x["case"]} {x["value"]:.4g}' if x['value'] != '' else f'{x["case"]} {x["status"][:150]}') for x in rr)
          + (f' [{rr[0]["wall_s"]:.1f} s]' if rr[0]['wall_s'] != '' else ''), flush=True)
elapsed = time.time() - t_start
os.makedirs(a.out, exist_ok=True)
csv = os.path.join(a.out, f'accuracy_{form}.csv')
sphout.write_rows(csv, rows)

# ---- the table ----
def f(v, fmt):
    return format(v, fmt) if v != '' else '-'


print(f'\n{"case":24s} {"set":9s} {"res":>9s} {"fluid":>7s} {"steps":>7s} {"np":>2s} {"wall s":>7s} {"p-steps/s":>9s} '
      f'{"MB":>5s} {"value":>10s} {"error %":>8s}  status')
for x in rows:
    print(f'{x["case"]:24s} {x["option_set"]:9s} {x["resolution_name"]:>4s}={x["resolution"]:<4g} {x["fluid_particles"]:>7} '
          f'{x["steps"]:>7} {x["ranks"]:>2} {f(x["wall_s"], "7.1f")} {f(x["fluid_particle_steps_per_s"], "9.3g")} '
          f'{f(x["peak_rss_MB_largest_rank"], "5.0f")} {f(x["value"], "10.4g")} {f(x["error_pct"], "8.2f")}  {x["status"]}')

ok = [x for x in rows if x['status'] == 'ok' and x['error_pct'] != '']
print('\nobserved order of convergence, log2(e(dx) / e(dx/2)) between successive resolutions:')
for m in METRICS:
    for sname in SET_NAMES:
        for np_ in (2, 1):
            sel = sorted([x for x in ok if x['case'] == m and x['option_set'] == sname and x['ranks'] == np_],
                         key=lambda x: x['resolution'])
            if len(sel) < 2:
                continue
            parts = []
            for p, q in zip(sel, sel[1:]):
                if abs(q['resolution'] / p['resolution'] - 2) < 1e-6 and p['error_pct'] > 0 and q['error_pct'] > 0:
                    parts.append(f'{p["resolution"]:g}->{q["resolution"]:g}: {math.log2(p["error_pct"] / q["error_pct"]):+.2f}')
            errs = ', '.join(f'{x["error_pct"]:.3g}' for x in sel)
            flag = '' if all(q['error_pct'] < p['error_pct'] for p, q in zip(sel, sel[1:])) else '   <- error does not fall with resolution'
            print(f'  {m:24s} {sname:9s} np {np_}: errors {errs} %; orders {"; ".join(parts)}{flag}')
print('\ncheapest run (solver wall time) reaching the error, over the option sets tried:')
for m in METRICS:
    if m in REPORT_ONLY:
        print(f'  {m:24s} report only (R/d, no reference for a breaking wave)')
        continue
    for lim in (5, 10):
        sel = [x for x in ok if x['case'] == m and x['error_pct'] <= lim and x['wall_s'] != '']
        # kept: the same set at every finer resolution tried (same ranks) stays within the limit too, so a coarse run
        # that is close by a lucky cancellation does not count
        kept = [x for x in sel if all(y['error_pct'] <= lim for y in ok if y['case'] == m and y['option_set'] == x['option_set']
                                      and y['ranks'] == x['ranks'] and y['resolution'] > x['resolution'])]
        out = []
        for what, cand in (('reached', sel), ('kept at every finer resolution', kept)):
            if cand:
                b = min(cand, key=lambda x: x['wall_s'])
                out.append(f'{what}: {b["option_set"]} at {b["resolution_name"]} = {b["resolution"]:g}, {b["ranks"]} rank(s), '
                           f'{b["wall_s"]:.1f} s ({b["error_pct"]:.2f} %)')
            else:
                out.append(f'{what}: none of the tried ones')
        print(f'  {m:24s} {lim:2d} %  ' + ';  '.join(out))
failed = [x for x in rows if x['status'].startswith(('failed', 'timeout', 'no '))]
if failed:
    print(f'\n{len({x["run"] for x in failed})} run(s) without a result:')
    for x in {x['run']: x for x in failed}.values():
        print(f'  {x["run"]}: {x["status"]}')

# ---- markdown for the README: base at every resolution, the sets side by side, the cheapest per level ----
if a.markdown:
    md = []
    md.append('| case | resolution | fluid particles | steps | error % (signed) | wall s, 2 ranks | wall s, 1 rank | M fluid particle-steps/s, 2 ranks | peak MB |')
    md.append('| --- | --- | --- | --- | --- | --- | --- | --- | --- |')
    for m in METRICS:
        for res in sorted({x['resolution'] for x in rows if x['case'] == m and x['option_set'] == 'base'}):
            r2 = [x for x in rows if x['case'] == m and x['option_set'] == 'base' and x['resolution'] == res and x['ranks'] == 2]
            r1 = [x for x in rows if x['case'] == m and x['option_set'] == 'base' and x['resolution'] == res and x['ranks'] == 1]
            if not r2:
                continue
            x = r2[0]
            if x['status'].startswith('ok') and x['signed_pct'] != '':
                err = f'{x["error_pct"]:.2f} ({x["signed_pct"]:+.2f})'
            elif x['value'] != '':
                err = f'R/d {x["value"]:.3f} (report only)'
            else:
                err = x['status'][:60]
            md.append(f'| {m} | {x["resolution_name"]} {res:g} | {x["fluid_particles"]} | {x["steps"]} | {err} | '
                      f'{f(x["wall_s"], ".1f")} | {f(r1[0]["wall_s"], ".1f") if r1 else "-"} | '
                      f'{f(x["fluid_particle_steps_per_s"] / 1e6 if x["fluid_particle_steps_per_s"] != "" else "", ".2f")} | '
                      f'{f(x["peak_rss_MB_largest_rank"], ".0f")} |')
    md.append('')
    md.append('Option sets at 2 ranks, error % (wall s); "-" not run, "fail" stopped by the health check:')
    md.append('')
    md.append('| case | resolution | ' + ' | '.join(SET_NAMES) + ' |')
    md.append('| --- | --- | ' + ' | '.join('---' for _ in SET_NAMES) + ' |')
    for m in METRICS:
        for res in sorted({x['resolution'] for x in rows if x['case'] == m and x['option_set'] != 'base'}):
            cells = []
            for sname in SET_NAMES:
                sel = [x for x in rows if x['case'] == m and x['option_set'] == sname and x['resolution'] == res and x['ranks'] == 2]
                if not sel:
                    cells.append('-')
                elif sel[0]['status'].startswith('failed'):
                    cells.append('fail')
                elif sel[0]['error_pct'] != '':
                    cells.append(f'{sel[0]["error_pct"]:.2f} ({sel[0]["wall_s"]:.0f})')
                elif sel[0]['value'] != '':
                    cells.append(f'R/d {sel[0]["value"]:.3f} ({sel[0]["wall_s"]:.0f})')
                else:
                    cells.append(sel[0]['status'][:20])
            md.append(f'| {m} | {CASES[[k for k, c in CASES.items() if m in c["metrics"]][0]]["res"]} {res:g} | ' + ' | '.join(cells) + ' |')
    mdp = os.path.join(a.out, f'accuracy_{form}.md')
    open(mdp, 'w').write('\n'.join(md) + '\n')
    print(f'wrote {mdp}')

# ---- the plots ----
try:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    import matplotlib.ticker
    colours = dict(zip(SET_NAMES, [plt.cm.tab20(k / 20.0) for k in (0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 1, 3, 5, 7)]))
    panels = [m for m in METRICS if any(x['case'] == m and x['status'].startswith('ok') for x in rows)]
    for kind in ('work_precision', 'convergence'):
        n = len(panels)
        nc = min(3, n)
        nr = max(1, math.ceil(n / nc))
        fig, axs = plt.subplots(nr, nc, figsize=(4.6 * nc, 3.6 * nr), squeeze=False)
        for ax, m in zip(axs.flat, panels):
            key = 'value' if m in REPORT_ONLY else 'error_pct'
            for sname in SET_NAMES:
                for np_, ls in ((2, '-'), (1, ':')):
                    sel = sorted([x for x in rows if x['case'] == m and x['option_set'] == sname and x['ranks'] == np_
                                  and x['status'].startswith('ok') and x[key] != '' and x[key] > 0],
                                 key=lambda x: x['resolution'])
                    if not sel or (np_ == 1 and sname != 'base'):
                        continue
                    xs = [x['wall_s'] for x in sel] if kind == 'work_precision' else [x['resolution'] for x in sel]
                    ax.plot(xs, [x[key] for x in sel], ls, marker='o', ms=4, color=colours[sname],
                            label=sname + (' (1 rank)' if np_ == 1 else ''))
            if kind == 'convergence' and key == 'error_pct':
                rs = sorted({x['resolution'] for x in rows if x['case'] == m and x['resolution'] != ''})
                es = [x['error_pct'] for x in ok if x['case'] == m]
                if len(rs) > 1 and es:
                    e0 = max(es)
                    for order, lst in ((1, '--'), (2, '-.')):
                        ax.plot(rs, [e0 * (rs[0] / r) ** order for r in rs], lst, color='0.6', lw=0.8,
                                label=f'order {order}')
            if key == 'error_pct':
                for lim in (5, 10):
                    ax.axhline(lim, color='0.8', lw=0.8)
            ax.set_xscale('log'); ax.set_yscale('linear' if key == 'value' else 'log')
            for axis in (ax.xaxis, ax.yaxis) if key != 'value' else (ax.xaxis,):
                axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
                axis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f'{v:g}'))
            if kind == 'convergence':
                rs = sorted({x['resolution'] for x in rows if x['case'] == m and x['resolution'] != ''})
                ax.set_xticks(rs)
            ax.set_title(m, fontsize=9)
            ax.set_xlabel('solver wall time (s)' if kind == 'work_precision' else f'resolution {CASES[[k for k, c in CASES.items() if m in c["metrics"]][0]]["res"]}')
            ax.set_ylabel('R/d (report only)' if key == 'value' else 'error (%)')
            ax.grid(alpha=0.3, which='both')
            ax.legend(fontsize=6)
        for ax in list(axs.flat)[n:]:
            ax.axis('off')
        fig.suptitle(f'sphwave {"work-precision: error against wall time" if kind == "work_precision" else "convergence: error against resolution"} ({form})', fontsize=10)
        fig.tight_layout()
        png = os.path.join(a.out, f'accuracy_{form}_{kind}.png')
        fig.savefig(png, dpi=100)
        print(f'wrote {png}')
except ImportError:
    pass
print(f'wrote {csv}; {elapsed / 60:.1f} min wall for this invocation')
