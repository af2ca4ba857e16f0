#!/usr/bin/python3
"""Validate sphwave snapshot output: <dir>/sphwave.xmf plus the snap_*.h5 files it references.

1. h5py: every snapshot in the XDMF collection exists, has all datasets with a consistent particle count N,
   distinct GlobalIDs, z = 0 and increasing Time attributes that match the XDMF <Time> values.
2. ParaView (pvpython, if installed): XDMFReader opens the collection, sees the same timesteps, point counts
   and point arrays.

Usage: check_output.py DIR [--expect-snapshots K] [--expect-n N] [--require-paraview]
Exit status 0 on success (one summary line), 1 on any mismatch or failure, 2 on bad usage.
"""
# Uses /usr/bin/python3 on purpose: the Debian python3-h5py is built against the system HDF5.
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import h5py
import numpy as np

DATASETS = {  # name -> (number of columns or None for 1-D, allowed numpy dtype)
    "Coordinates": (3, np.float64),
    "Velocity": (3, np.float64),
    "Density": (None, np.float64),
    "Pressure": (None, np.float64),
    "Kind": (None, np.int32),
    "GlobalID": (None, np.int64),
    "Rank": (None, np.int32),
}
POINT_ARRAYS = ["Density", "Pressure", "Velocity", "Kind", "GlobalID", "Rank"]
MARKER = "CHECK_OUTPUT_RESULT:"  # lets us find our JSON line among ParaView's own chatter

# Runs inside pvpython. It only reports what ParaView sees; comparisons happen in this script.
PV_SCRIPT = r"""
import json, sys
from paraview.simple import XDMFReader
r = XDMFReader(FileNames=[sys.argv[1]])
r.UpdatePipelineInformation()
out = {"times": [float(t) for t in r.TimestepValues], "steps": []}
for t in out["times"] or [0.0]:
    r.UpdatePipeline(t)
    di = r.GetDataInformation()
    pd = r.GetPointDataInformation()
    names = [pd.GetArray(i).GetName() for i in range(pd.GetNumberOfArrays())]
    out["steps"].append({"time": t, "npoints": int(di.GetNumberOfPoints()), "arrays": names,
                         "bounds": list(di.GetBounds())})
print("%s%s" % (sys.argv[2], json.dumps(out)))
sys.stdout.flush()
"""


class CheckError(Exception):
    pass


def fail(msg):
    raise CheckError(msg)


def parse_xmf(path):
    """Return a list of dicts (name, time, n, refs) for the inner grids of the temporal collection."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        fail("cannot parse %s: %s" % (path, e))
    if root.tag != "Xdmf":
        fail("%s: root element is <%s>, expected <Xdmf>" % (path, root.tag))
    coll = root.find("Domain/Grid")
    if coll is None or coll.get("GridType") != "Collection" or coll.get("CollectionType") != "Temporal":
        fail("%s: no temporal collection Domain/Grid" % path)
    grids = []
    for g in coll.findall("Grid"):
        name = g.get("Name", "?")
        tm, topo, geo = g.find("Time"), g.find("Topology"), g.find("Geometry")
        if tm is None or topo is None or geo is None:
            fail("%s: grid %s lacks Time, Topology or Geometry" % (path, name))
        if topo.get("TopologyType") != "Polyvertex" or geo.get("GeometryType") != "XYZ":
            fail("%s: grid %s: expected Polyvertex topology and XYZ geometry" % (path, name))
        n = int(topo.get("NumberOfElements", "-1"))
        if topo.get("Dimensions") is not None and int(topo.get("Dimensions")) != n:
            fail("%s: grid %s: Topology NumberOfElements %d != Dimensions %s" % (path, name, n, topo.get("Dimensions")))
        refs = {}  # dataset name -> (h5 file, h5 path, Dimensions string, NumberType, Precision)
        items = [("Coordinates", geo.find("DataItem"))]
        items += [(a.get("Name"), a.find("DataItem")) for a in g.findall("Attribute")]
        for aname, di in items:
            if di is None or di.get("Format") != "HDF" or ":" not in (di.text or ""):
                fail("%s: grid %s: attribute %s has no HDF DataItem" % (path, name, aname))
            h5file, h5path = di.text.strip().split(":", 1)
            refs[aname] = (h5file, h5path, di.get("Dimensions", ""), di.get("NumberType", "Float"),
                           int(di.get("Precision", "4")))
        missing = [a for a in DATASETS if a not in refs]
        if missing:
            fail("%s: grid %s: missing attributes %s" % (path, name, ", ".join(missing)))
        grids.append({"name": name, "time": float(tm.get("Value")), "n": n, "refs": refs})
    return grids


def check_h5(outdir, grid):
    """Check one snapshot with h5py; returns (N, time, coordinate bounds or None)."""
    n_xmf, name = grid["n"], grid["name"]
    files = {ref[0] for ref in grid["refs"].values()}
    if len(files) != 1:
        fail("grid %s references several files: %s" % (name, sorted(files)))
    h5name = files.pop()
    if os.path.isabs(h5name):
        fail("grid %s: HDF path %s is absolute, expected relative to the .xmf" % (name, h5name))
    h5path = os.path.join(outdir, h5name)
    try:
        f = h5py.File(h5path, "r")
    except OSError as e:
        fail("cannot open %s: %s" % (h5path, e))
    with f:
        groups = {os.path.dirname(ref[1]) for ref in grid["refs"].values()}
        if len(groups) != 1:
            fail("grid %s references several groups: %s" % (name, sorted(groups)))
        gpath = groups.pop()
        if gpath not in f:
            fail("%s: group %s missing" % (h5path, gpath))
        g = f[gpath]
        if "Time" not in g.attrs:
            fail("%s:%s has no Time attribute" % (h5path, gpath))
        t = float(np.asarray(g.attrs["Time"]).reshape(-1)[0])
        if not np.isclose(t, grid["time"], rtol=1e-12, atol=1e-300):
            fail("%s:%s Time %r differs from the XDMF Time %r" % (h5path, gpath, t, grid["time"]))
        data = {}
        for dname, (ncol, dtype) in DATASETS.items():
            full = gpath + "/" + dname
            if full not in f:
                fail("%s: dataset %s missing" % (h5path, full))
            ds = f[full]
            want = (n_xmf,) if ncol is None else (n_xmf, ncol)
            if ds.shape != want:
                fail("%s: %s has shape %s, XDMF says %s" % (h5path, full, ds.shape, want))
            if ds.dtype != np.dtype(dtype):
                fail("%s: %s has type %s, expected %s" % (h5path, full, ds.dtype, np.dtype(dtype)))
            ref = grid["refs"][dname]
            if ref[1] != full:
                fail("grid %s: XDMF path %s for %s, expected %s" % (name, ref[1], dname, full))
            if [int(x) for x in ref[2].split()] != list(want):
                fail("grid %s: XDMF Dimensions '%s' for %s, dataset shape %s" % (name, ref[2], dname, want))
            xtype = ("Int" if np.dtype(dtype).kind == "i" else "Float", np.dtype(dtype).itemsize)
            if (ref[3], ref[4]) != xtype:
                fail("grid %s: XDMF says %s/%d for %s, dataset is %s/%d" % (name, ref[3], ref[4], dname, *xtype))
            data[dname] = ds[()]
        gid = data["GlobalID"]
        if np.unique(gid).size != n_xmf:
            fail("%s: GlobalID has %d distinct values for N = %d" % (h5path, np.unique(gid).size, n_xmf))
        for v in ("Coordinates", "Velocity"):
            if n_xmf and np.any(data[v][:, 2] != 0.0):
                fail("%s: %s has non-zero z components" % (h5path, v))
            if not np.all(np.isfinite(data[v])):
                fail("%s: %s has non-finite values" % (h5path, v))
        if n_xmf and data["Rank"].min() < 0:
            fail("%s: negative Rank values" % h5path)
        bounds = None
        if n_xmf:
            c = data["Coordinates"]
            bounds = [c[:, 0].min(), c[:, 0].max(), c[:, 1].min(), c[:, 1].max(), 0.0, 0.0]
        return n_xmf, t, bounds


def pvpython_commands(pv):
    """Invocations to try, in order. We only read data, which needs no render window, so pvpython runs without an
    X display here (Debian 5.11, flag or not). Rendering would be different: that build is X/GLX only and
    segfaults in XSync without a display even with --force-offscreen-rendering; only xvfb-run -a renders."""
    cmds = [[pv, "--force-offscreen-rendering"], [pv]]
    xvfb = shutil.which("xvfb-run")
    if xvfb:
        cmds.append([xvfb, "-a", pv, "--force-offscreen-rendering"])
    return cmds


def run_paraview(pv, xmf, timeout):
    """Run the embedded script under pvpython; return its decoded report or raise CheckError."""
    with tempfile.TemporaryDirectory(prefix="check_output_pv_") as tmp:
        script = os.path.join(tmp, "pvcheck.py")
        with open(script, "w") as fh:
            fh.write(PV_SCRIPT)
        env = dict(os.environ)
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")  # pvpython links Open MPI, which refuses root by default
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        attempts = []
        for cmd in pvpython_commands(pv):
            full = cmd + [script, os.path.abspath(xmf), MARKER]
            try:
                p = subprocess.run(full, capture_output=True, text=True, timeout=timeout, cwd=tmp, env=env,
                                   stdin=subprocess.DEVNULL)
            except subprocess.TimeoutExpired:
                attempts.append("%s: timed out after %ds" % (" ".join(cmd), timeout))
                continue
            except OSError as e:
                attempts.append("%s: %s" % (" ".join(cmd), e))
                continue
            for line in p.stdout.splitlines():
                if line.startswith(MARKER) and p.returncode == 0:
                    return json.loads(line[len(MARKER):]), " ".join(cmd)
            tail = "\n    ".join((p.stdout + p.stderr).strip().splitlines()[-15:])
            attempts.append("%s: exit %d%s" % (" ".join(cmd), p.returncode, "\n    " + tail if tail else ""))
        fail("pvpython is installed but could not read %s:\n  " % xmf + "\n  ".join(attempts))


def check_paraview(report, grids, counts, bounds):
    times = report["times"]
    if len(times) != len(grids):
        fail("ParaView sees %d timesteps, the XDMF file has %d grids" % (len(times), len(grids)))
    if not np.allclose(times, [g["time"] for g in grids], rtol=1e-9, atol=1e-12):
        fail("ParaView timesteps %s differ from the XDMF times %s" % (times, [g["time"] for g in grids]))
    for i, step in enumerate(report["steps"]):
        if step["npoints"] != counts[i]:
            fail("ParaView: t = %g has %d points, h5py says %d" % (step["time"], step["npoints"], counts[i]))
        if counts[i] == 0:
            continue  # ParaView drops the (empty) arrays of an empty grid; nothing more to compare
        missing = [a for a in POINT_ARRAYS if a not in step["arrays"]]
        if missing:
            fail("ParaView: t = %g lacks point arrays %s (has %s)" % (step["time"], missing, step["arrays"]))
        if not np.allclose(step["bounds"], bounds[i], rtol=1e-9, atol=1e-12):
            fail("ParaView: t = %g bounds %s differ from h5py %s" % (step["time"], step["bounds"], bounds[i]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", help="output directory holding sphwave.xmf")
    ap.add_argument("--expect-snapshots", type=int, metavar="K", help="require exactly K snapshots")
    ap.add_argument("--expect-n", type=int, metavar="N", help="require N particles in every snapshot")
    ap.add_argument("--require-paraview", action="store_true", help="fail if pvpython is not available")
    ap.add_argument("--pvpython", default=None, help="pvpython executable (default: from PATH)")
    ap.add_argument("--timeout", type=int, default=300, help="seconds allowed per pvpython attempt")
    args = ap.parse_args()

    try:
        xmf = os.path.join(args.dir, "sphwave.xmf")
        if not os.path.isfile(xmf):
            fail("%s does not exist" % xmf)
        grids = parse_xmf(xmf)
        if args.expect_snapshots is not None and len(grids) != args.expect_snapshots:
            fail("%s has %d snapshots, expected %d" % (xmf, len(grids), args.expect_snapshots))
        if not grids:
            fail("%s references no snapshots" % xmf)
        counts, times, bounds = [], [], []
        for g in grids:
            n, t, b = check_h5(args.dir, g)
            if args.expect_n is not None and n != args.expect_n:
                fail("grid %s has N = %d, expected %d" % (g["name"], n, args.expect_n))
            counts.append(n)
            times.append(t)
            bounds.append(b)
        if any(b <= a for a, b in zip(times, times[1:])):
            fail("Time attributes do not increase: %s" % times)

        pv = args.pvpython or shutil.which("pvpython")
        if pv:
            report, how = run_paraview(pv, xmf, args.timeout)
            check_paraview(report, grids, counts, bounds)
            pvnote = "ParaView OK (%s)" % how
        elif args.require_paraview:
            fail("pvpython not found on PATH and --require-paraview given (Debian: apt-get install python3-paraview)")
        else:
            print("check_output: note: pvpython not found, skipping the ParaView check")
            pvnote = "ParaView skipped"
    except CheckError as e:
        print("check_output: FAIL: %s" % e, file=sys.stderr)
        return 1
    print("check_output: OK: %s: %d snapshots, t = %g..%g, N = %s; h5py OK; %s"
          % (args.dir, len(grids), times[0], times[-1],
             counts[0] if len(set(counts)) == 1 else "%d..%d" % (min(counts), max(counts)), pvnote))
    return 0


if __name__ == "__main__":
    sys.exit(main())
