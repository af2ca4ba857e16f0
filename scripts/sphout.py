#!/usr/bin/python3
"""Small readers for sphwave's output folder, shared by the check and plot scripts (scripts/*.py import it from
their own folder; tests/*.py find it through PYTHONPATH=scripts, which tests/CMakeLists.txt sets)."""
import json
import math
import os
import re
import sys

import h5py
import numpy as np


def read_csv(path):
    """A CSV with one header row (lines starting with # are comments) as a dict of numpy columns."""
    lines = [l for l in open(path) if l.strip() and not l.startswith('#')]
    names = lines[0].strip().split(',')
    data = np.array([[float(v) for v in l.split(',')] for l in lines[1:]])
    return {n: data[:, i] for i, n in enumerate(names)}


def summary(outdir):
    with open(os.path.join(outdir, 'summary.json')) as f:
        return json.load(f)


def parse_options(text):
    """A PETSc options string ("-sph_dx 0.01 -sph_kgc -sph_max_steps -1 ...") as a dict of name without the dash ->
    value string, '' for a flag given without one. Like PETSc, a token is a name when a letter follows its dash (so
    -1 and -.5 are values) and the last occurrence of a name wins."""
    opts, name = {}, None
    for tok in text.split():
        if len(tok) > 1 and tok[0] == '-' and tok.lstrip('-')[:1].isalpha():
            name = tok.lstrip('-')
            opts[name] = ''
        elif name is not None:  # a value with spaces (quoted in an options file) comes back as several tokens
            opts[name] = f'{opts[name]} {tok}' if opts[name] else tok
    return opts


def run_options(outdir):
    """The options a run used (its command line and any -options_file), from summary.json's "options"."""
    return parse_options(summary(outdir).get('options', ''))


def floats(text):
    """A comma-separated PETSc array option ("0.2,0,0.4,0.08") as a list of floats."""
    return [float(v) for v in text.split(',') if v]


def flag(text):
    """A PETSc boolean option: given without a value, or with true/yes/1, means on."""
    return text.lower() in ('', 'true', 'yes', 'on', '1')


REQUIRED = object()


def missing(what, cli=None):
    """Stop the checker (exit status 1) naming what neither its command line nor the run's summary.json gave."""
    sys.exit(f'{os.path.basename(sys.argv[0])}: the run\'s summary.json gives no {what}'
             + (f' and {cli} is not given' if cli else ''))


def option(opts, name, type=float, default=REQUIRED, cli=None):
    """Option -name of a run converted by type (float, int, str, floats, flag); default if the run did not give it,
    and with no default stop naming the missing option (and the checker's flag that could give it instead)."""
    if name not in opts:
        if default is REQUIRED:
            missing(f'-{name}', cli)
        return default
    try:
        return type(opts[name])
    except ValueError:
        sys.exit(f'{os.path.basename(sys.argv[0])}: -{name} {opts[name]!r} in summary.json is not a {type.__name__}')


def still_depth(s):
    """Still-water depth d of a flume or still run: the scheme's H, that is -tank_depth rounded to -sph_dx."""
    if s.get('scene') not in ('flume', 'still') or 'H' not in s.get('parameters', {}):
        missing(f'still-water depth (-tank_depth of a flume or still scene; this is a {s.get("scene")} run)', '--depth')
    return s['parameters']['H']


def tank_length(s, opts, cli=None):
    """Interior tank length as the solver makes it: -tank_length (default per scene, src/scenes/*.c) rounded to a
    multiple of -sph_dx, half away from zero as C's round()."""
    defaults = {'flume': 4.0, 'still': 0.8, 'slosh': 1.73, 'dambreak': 8.0 * option(opts, 'dambreak_width', float, 0.05715)}
    L = option(opts, 'tank_length', float, defaults.get(s.get('scene')))
    if L is None:
        missing('-tank_length', cli)
    dx = s['parameters']['dx']
    return max(1.0, math.floor(L / dx + 0.5)) * dx


def snapshots(outdir):
    """Snapshot files in time order, as listed in sphwave.xmf."""
    xmf = open(os.path.join(outdir, 'sphwave.xmf')).read()
    files = []
    for name in re.findall(r'>\s*([^<>:]+\.h5):/', xmf):
        if name not in files:
            files.append(name)
    return [os.path.join(outdir, f) for f in files]


def load_snapshot(path):
    """Fields of one snapshot as a dict (Coordinates, Velocity, Density, Pressure, Kind, GlobalID, Rank, Time)."""
    with h5py.File(path, 'r') as f:
        g = f[list(f.keys())[0]]
        d = {k: g[k][:] for k in g.keys()}
        d['Time'] = float(g.attrs['Time'])
    return d


def linear_wave(period, depth, g=9.81):
    """Wavenumber k (omega^2 = g k tanh(k d), Newton), wavelength and group velocity of a linear wave."""
    w = 2 * np.pi / period
    k = w * w / g / np.sqrt(np.tanh(w * w / g * depth))
    for _ in range(100):
        k -= (g * k * np.tanh(k * depth) - w * w) / (g * np.tanh(k * depth) + g * k * depth / np.cosh(k * depth) ** 2)
    kd = k * depth
    return k, 2 * np.pi / k, 0.5 * w / k * (1 + 2 * kd / np.sinh(2 * kd))


def fourier_fit(t, eta, w, harmonics):
    """Least-squares coefficients [mean, cos w t, sin w t, cos 2w t, sin 2w t, ...] of eta(t) up to the given harmonic."""
    cols = [np.ones_like(t)]
    for n in range(1, harmonics + 1):
        cols += [np.cos(n * w * t), np.sin(n * w * t)]
    return np.linalg.lstsq(np.column_stack(cols), eta, rcond=None)[0]


def first_harmonic(t, eta, period):
    """Height 2|a| of the least-squares fit eta ~ a cos(wt) + b sin(wt) + c at the paddle frequency, and the period
    of the best-fitting sinusoid (frequency scanned within 20 % of the paddle's, refined by a parabola): steadier
    over a window of two or three periods than counting zero crossings."""
    def fit(w):
        c = fourier_fit(t, eta, w, 1)
        return 2 * np.hypot(c[1], c[2])
    w0 = 2 * np.pi / period
    ws = w0 * np.linspace(0.8, 1.2, 401)
    amp = np.array([fit(w) for w in ws])
    i = int(np.clip(np.argmax(amp), 1, len(ws) - 2))
    y0, y1, y2 = amp[i - 1], amp[i], amp[i + 1]
    den = y0 - 2 * y1 + y2
    wbest = ws[i] + (0.5 * (y0 - y2) / den if den < 0 else 0.0) * (ws[1] - ws[0])
    return fit(w0), 2 * np.pi / wbest


def phase_averaged_height(t, eta, period, harmonics=4):
    """Crest-to-trough height of the phase-averaged wave: the least-squares Fourier series at the paddle frequency
    and its first harmonics, then max - min over one period. What a laboratory's wave height means for a steady
    train, and robust to particle noise; for steep or shallow waves it differs from the first harmonic, because
    the second harmonic carries energy."""
    w = 2 * np.pi / period
    c = fourier_fit(t, eta, w, harmonics)
    tp = np.linspace(0.0, period, 721)
    wave = c[0] + sum(c[2 * n - 1] * np.cos(n * w * tp) + c[2 * n] * np.sin(n * w * tp) for n in range(1, harmonics + 1))
    return wave.max() - wave.min()

def sloshing_period_linear(L, h, g=9.81, n=1):
    """Period of sloshing mode n in a rectangular tank by linear theory: omega^2 = g k tanh(k h), k = n pi / L."""
    k = n * np.pi / L
    return 2 * np.pi / np.sqrt(g * k * np.tanh(k * h))


def damped_period(t, eta):
    """Period and decay rate of a damped oscillation: c + exp(-lambda t) (p cos(omega t) + q sin(omega t)) fitted
    to the record by least squares (omega and lambda by a search started from the zero crossings, the rest
    linear). Returns (period, lambda, periods between downward zero crossings)."""
    e = eta - np.nanmean(eta)
    z = np.array([t[i - 1] + (t[i] - t[i - 1]) * e[i - 1] / (e[i - 1] - e[i]) for i in range(1, len(e)) if e[i - 1] > 0 >= e[i]])
    P = np.diff(z)
    if len(P) < 1:
        raise ValueError('fewer than two downward zero crossings')

    def resid(w, lam):
        A = np.column_stack([np.ones_like(t), np.exp(-lam * t) * np.cos(w * t), np.exp(-lam * t) * np.sin(w * t)])
        c = np.linalg.lstsq(A, e, rcond=None)[0]
        return float(np.sum((A @ c - e) ** 2))

    w0 = 2 * np.pi / P.mean()
    best = min((resid(w, lam), w, lam) for w in np.linspace(0.8 * w0, 1.2 * w0, 401) for lam in np.linspace(0, 2.0, 41))
    best = min([best] + [(resid(w, lam), w, lam) for w in np.linspace(best[1] * 0.998, best[1] * 1.002, 81)
                         for lam in np.linspace(max(0.0, best[2] - 0.05), best[2] + 0.05, 21)])
    return 2 * np.pi / best[1], best[2], P


def crests_and_troughs(t_ref, eta_ref, t, eta, floor=0.25):
    """Each crest and trough of a reference record (the extreme between two of its zero crossings) against the
    computed record's extreme over the same interval, for the extremes at least floor times the record's largest
    in size (smaller ones make relative errors of noise). Returns rows (kind, t of the reference extreme, reference,
    computed, error in % of the reference: positive when the computed extreme is larger in size)."""
    zc = [0] + [i for i in range(1, len(eta_ref)) if (eta_ref[i - 1] > 0) != (eta_ref[i] > 0)] + [len(eta_ref)]
    big = np.max(np.abs(eta_ref))
    rows = []
    for a, b in zip(zc[:-1], zc[1:]):
        seg = eta_ref[a:b]
        if len(seg) == 0:
            continue
        crest = seg.mean() > 0
        k = a + int(np.argmax(seg) if crest else np.argmin(seg))
        if abs(eta_ref[k]) < floor * big:
            continue
        lo = t_ref[a - 1] if a > 0 else t_ref[0]
        hi = t_ref[b] if b < len(t_ref) else t_ref[-1]
        m = (t >= lo) & (t <= hi)
        if not m.any():
            continue
        c = float(np.max(eta[m]) if crest else np.min(eta[m]))
        rows.append(dict(kind='crest' if crest else 'trough', t=float(t_ref[k]), reference=float(eta_ref[k]), computed=c,
                         error_pct=100.0 * (abs(c) - abs(eta_ref[k])) / abs(eta_ref[k])))
    return rows


def rebound_ratio(t, y_min, vy):
    """Rebound of a dropped block (drop.csv): contact is the first low point of its lowest particle; the block's
    mean vertical velocity there, -v_in, and its largest mean upward velocity v_out within one fall time
    (t_contact - t_0) after contact, where an elastic bounce is at its apex and before a splash up the side walls,
    give the restitution e = max(v_out, 0) / v_in and the rebound height ratio e^2 (1: an elastic bounce, 0: the
    block spreads as a fluid). Returns (ratio, e, t_contact)."""
    up = np.nonzero(np.diff(y_min) > 0)[0]
    k = int(up[0]) if len(up) else len(t) - 1
    vin = -float(np.min(vy[:k + 1]))
    w = (t >= t[k]) & (t <= t[k] + 1.05 * (t[k] - t[0]))
    e = max(float(np.max(vy[w])), 0.0) / vin if vin > 0 else float('nan')
    return e * e, e, float(t[k])


def fluid_fraction(x, y, dx, h, xlo, xhi, ylo, yhi):
    """The kernel-summed fraction sum_j dx^2 W(|r - r_j|, h) of the particles (x, y) (fluid and solid together, so a
    wall counts as filled) on a grid of spacing dx/2 over [xlo, xhi] x [ylo, yhi], as the gauges sum it. Returns
    (grid x, grid y, fraction[iy, ix])."""
    g = 0.5 * dx
    pad = int(np.ceil(2 * h / g)) + 1
    gx = np.arange(xlo - pad * g, xhi + (pad + 1) * g, g)
    gy = np.arange(ylo - pad * g, yhi + (pad + 1) * g, g)
    counts, _, _ = np.histogram2d(y, x, bins=[np.append(gy - 0.5 * g, gy[-1] + 0.5 * g), np.append(gx - 0.5 * g, gx[-1] + 0.5 * g)])
    ky, kx = np.meshgrid(np.arange(-pad, pad + 1) * g, np.arange(-pad, pad + 1) * g, indexing='ij')
    q = np.sqrt(kx ** 2 + ky ** 2) / h
    w = np.where(q < 1, 1 - 1.5 * q ** 2 + 0.75 * q ** 3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0)) * 10 / (7 * np.pi * h * h)
    shape = (counts.shape[0] + w.shape[0], counts.shape[1] + w.shape[1])
    phi = np.fft.irfft2(np.fft.rfft2(counts, shape) * np.fft.rfft2(w, shape), shape)[pad:pad + counts.shape[0], pad:pad + counts.shape[1]]
    inner = (slice(pad, len(gy) - pad), slice(pad, len(gx) - pad))
    return gx[inner[1]], gy[inner[0]], dx * dx * phi[inner]


def stretches(full):
    """Runs of True in a boolean column, as (first, last) index pairs from the bottom up."""
    edges = np.nonzero(np.diff(full.astype(int)))[0]  # full[k] != full[k + 1]
    starts = ([0] if full[0] else []) + [k + 1 for k in edges if not full[k]]
    ends = [k for k in edges if full[k]] + ([len(full) - 1] if full[-1] else [])
    return list(zip(starts, ends))


def cavities(x, y, dx, h, xlo, xhi, ylo, yhi, min_layers=3, min_gap=1.5, grid=None):
    """Air under fluid (an overturning jet, a jet off an obstacle): on every vertical of the fluid fraction's grid
    (fluid_fraction of the particles (x, y), fluid and solid, at 1/2; or grid = its result), the filled stretches;
    a vertical has a cavity where its top stretch is at least min_layers dx thick and the air under it at least
    min_gap dx tall with more fluid or a solid below (the line crosses the free surface three times, or twice above
    a dry solid). Returns one dict per such vertical (dx/2 apart): its index i in the grid, x, bottom and top of
    that air, thickness of the fluid over it (m)."""
    gx, gy, phi = grid if grid is not None else fluid_fraction(x, y, dx, h, xlo, xhi, ylo, yhi)
    out = []
    for i, xc in enumerate(gx):
        st = stretches(phi[:, i] >= 0.5)
        if len(st) < 2:
            continue
        (_, below), (top0, top1) = st[-2], st[-1]
        thick = gy[top1] - gy[top0] + 0.5 * dx
        gap = gy[top0] - gy[below] - 0.5 * dx
        if thick >= min_layers * dx and gap >= min_gap * dx:
            out.append(dict(i=i, x=float(xc), bottom=float(gy[below] + 0.25 * dx), top=float(gy[top0] - 0.25 * dx),
                            thick=float(thick)))
    return out


def gauge_x(name):
    """x (m) of a gauges.csv column named eta_m_at_x_<x>_m."""
    return float(name.split('_x_')[1].split('_m')[0])


def write_rows(path, rows):
    """A list of dicts with the same keys as a CSV with one header row (floats to 6 significant digits)."""
    with open(path, 'w') as f:
        f.write(','.join(rows[0].keys()) + '\n')
        for r in rows:
            f.write(','.join(f'{v:.6g}' if isinstance(v, float) else str(v) for v in r.values()) + '\n')
