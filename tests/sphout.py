"""Small readers for sphwave's output folder, shared by the check and plot scripts."""
import json
import os
import re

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

def gauge_x(name):
    """x (m) of a gauges.csv column named eta_m_at_x_<x>_m."""
    return float(name.split('_x_')[1].split('_m')[0])


def write_rows(path, rows):
    """A list of dicts with the same keys as a CSV with one header row (floats to 6 significant digits)."""
    with open(path, 'w') as f:
        f.write(','.join(rows[0].keys()) + '\n')
        for r in rows:
            f.write(','.join(f'{v:.6g}' if isinstance(v, float) else str(v) for v in r.values()) + '\n')
