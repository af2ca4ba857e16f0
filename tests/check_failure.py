#!/usr/bin/python3
"""Runs a solver command that is built to fail and checks that it fails the way a user must see it: a non-zero
exit, the expected cause in the error message, given once as the line "sphwave: error: The run failed ..." without
PETSc's banner, a last snapshot and the failure recorded in summary.json.

  tests/check_failure.py OUTDIR --expect "went through a solid" -- mpirun -n 2 build/sphwave ... -output_dir OUTDIR
"""
import argparse
import json
import os
import re
import subprocess
import sys

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('outdir')
ap.add_argument('--expect', required=True, help='regular expression the error message must contain')
argv = sys.argv[1:]
split = argv.index('--') if '--' in argv else len(argv)
a = ap.parse_args(argv[:split])
cmd = argv[split + 1:]
if not cmd:
    ap.error('give the command after --')
run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
out = run.stdout + run.stderr
fails = []
if run.returncode == 0:
    fails.append('the run exited 0')
m = re.search(r'^sphwave: error: The run failed at step \d+, t = [^:]+: .*', out, re.M)
if not m:
    fails.append('no "The run failed at step ..." message')
elif not re.search(a.expect, m.group(0)):
    fails.append(f'the message does not say {a.expect!r}: {m.group(0)[:300]}')
else:
    print(m.group(0)[:400])
try:
    s = json.load(open(os.path.join(a.outdir, 'summary.json')))
    if not re.search(a.expect, s.get('failure', '')):
        fails.append('summary.json records no matching failure')
except (OSError, ValueError) as e:
    fails.append(f'no readable summary.json ({e})')
if 'PETSC ERROR' in out or len(re.findall(r'^sphwave: error:', out, re.M)) != 1:
    fails.append(f'the diagnosis is not one "sphwave: error:" line without PETSc\'s banner:\n{out[:3000]}')
xmf = os.path.join(a.outdir, 'sphwave.xmf')
snaps = re.findall(r'snap_\d+\.h5', open(xmf).read()) if os.path.exists(xmf) else []
if not snaps or not os.path.exists(os.path.join(a.outdir, snaps[-1])):
    fails.append('no last snapshot')
for f in fails:
    print('FAIL:', f)
print(f"{0 if fails else 1} passed, {1 if fails else 0} failed")
sys.exit(1 if fails else 0)
