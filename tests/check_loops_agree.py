#!/usr/bin/python3
"""Two ways of evaluating the same sums give the same run, to round-off: the dam break of input/dambreak.opts at a
coarse spacing for --steps steps, at each rank count; the last snapshots' positions, matched by global id, must
agree to --tol m.
  --compare list  the pair list kept across steps (-sph_list_steps 1000: for as long as no particle has moved half
                  the list's skin and none has changed rank) against one listed anew at every step
                  (-sph_list_steps 1). A list kept past its skin misses pairs that came within 2h and departs by
                  millimetres within a few hundred steps.
  --compare simd  the listed sums four pairs at a time (-sph_simd true, summary.json "pair_sums": "vector4")
                  against the scalar loop (-sph_simd false), for the shipped scheme (viscosity, diffusion with
                  its hydrostatic part, extrapolated walls), the seed's scheme (inviscid, no diffusion, dynamic
                  walls), the plain diffusion (-sph_delta_hydrostatic false, alpha 0) and the laminar viscosity
                  (-sph_nu 1e-3, alpha 0), and the wave set's kernel gradient correction with both viscosities
                  (-sph_kgc, Wendland, h = 2 dx, -sph_nu 1e-4): every term of the vector loop. A wrong or missed
                  term departs by far more than round-off.

Usage: PYTHONPATH=scripts tests/check_loops_agree.py BIN OUTDIR [--compare list|simd] [--ranks 1,2]
       [--steps 1500] [--tol 1e-10]"""
import argparse
import os
import subprocess
import sys

import numpy as np

import sphout

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('bin')
ap.add_argument('out')
ap.add_argument('--compare', choices=['list', 'simd'], default='list')
ap.add_argument('--ranks', default='1,2')
ap.add_argument('--steps', type=int, default=1500)
ap.add_argument('--tol', type=float, default=1e-10)
a = ap.parse_args()
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
scene = ['-options_file', os.path.join(root, 'input', 'dambreak.opts'), '-sph_dx', '0.0025', '-sph_max_steps',
         str(a.steps), '-sph_tfinal', '100', '-output_interval', '100', '-output_diag_interval', '100', '-quiet']
# (name, options of the scheme, options of run A, options of run B)
if a.compare == 'list':
    cases = [('kept list', [], ['-sph_list_steps', '1'], ['-sph_list_steps', '1000'])]
else:
    seed = ['-options_file', os.path.join(root, 'input', 'seed_scheme.opts')]
    plain = ['-sph_delta_hydrostatic', 'false', '-sph_alpha', '0']
    laminar = ['-sph_alpha', '0', '-sph_nu', '1e-3']
    corrected = ['-sph_kgc', '-sph_kernel', 'wendland', '-sph_hcoef', '2', '-sph_nu', '1e-4']
    cases = [(name, opts, ['-sph_simd', 'false'], ['-sph_simd', 'true'])
             for name, opts in [('shipped scheme', []), ('seed scheme', seed), ('plain diffusion', plain),
                                ('laminar viscosity', laminar), ('kernel gradient correction', corrected)]]


def run(tag, np_, opts):
    out = os.path.join(a.out, f'{tag}_np{np_}')
    cmd = ['mpirun', '-n', str(np_), '--oversubscribe', a.bin] + scene + opts + ['-output_dir', out]
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f'FAIL: {" ".join(cmd)} exited {r.returncode}\n{r.stdout}\n{r.stderr}')
    s = sphout.summary(out)
    snap = sphout.load_snapshot(sphout.snapshots(out)[-1])
    o = np.argsort(snap['GlobalID'])
    return snap['GlobalID'][o], snap['Coordinates'][o], s


ok = True
for k, (name, opts, oa, ob) in enumerate(cases):
    for n in [int(r) for r in a.ranks.split(',')]:
        ga, xa, sa = run(f'case{k}a', n, opts + oa)
        gb, xb, sb = run(f'case{k}b', n, opts + ob)
        if sa['steps'] != a.steps or sb['steps'] != a.steps or not np.array_equal(ga, gb):
            print(f'FAIL: {name}, {n} ranks: the runs made {sa["steps"]} and {sb["steps"]} steps of {a.steps}, or hold other particles')
            ok = False
            continue
        if a.compare == 'simd' and sb['pair_sums'] == 'listed':
            print('SKIP: this build has no vector loop (compiled without AVX2)')
            sys.exit(77)
        d = float(np.abs(xa - xb).max())
        print(f'{name}, {n} ranks: {" ".join(ob)} ({sb["pair_sums"]}) against {" ".join(oa)} ({sa["pair_sums"]}): '
              f'largest position difference {d:.3g} m over {a.steps} steps; pair list reuses {sa["pair_list_reuses"]} -> {sb["pair_list_reuses"]}')
        if not d <= a.tol:
            print(f'FAIL: {name}, {n} ranks: {d:.3g} m > {a.tol:g} m')
            ok = False
        if a.compare == 'list' and sb['pair_list_reuses'] <= sa['pair_list_reuses']:
            print(f'FAIL: {n} ranks: the list was never kept across steps: the test did not exercise it')
            ok = False
        if a.compare == 'simd' and (sa['pair_sums'] != 'listed' or sb['pair_sums'] != 'vector4'):
            print(f'FAIL: {name}, {n} ranks: the runs used the loops "{sa["pair_sums"]}" and "{sb["pair_sums"]}", '
                  'not "listed" and "vector4"')
            ok = False
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
