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
