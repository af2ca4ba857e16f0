#!/usr/bin/python3
"""A real Slurm test of the job chain (scripts/cluster_submit.sh + scripts/slurm/sphwave.sbatch): starts a
one-node Slurm cluster on this machine (a private munged, slurmctld and slurmd, as root, from a slurm.conf in a
temporary directory, on free ports, so a Slurm or munge already on the machine is not touched), runs the case
once uninterrupted with mpirun, then submits the same case as a chain of 1-minute jobs that get SIGUSR1 MARGIN s
before their limit, and checks that

  - the chain needed at least one resubmission and ended with "finished" in its legs.log,
  - every job of the chain ended COMPLETED with exit code 0 (stopped by the warning signal, not killed at the limit),
  - the chain's summary.json says the run reached -sph_tfinal (no "stopped", "restarts" >= 1),
  - its snapshots are those of the uninterrupted run (same times) and every one, the last included, matches it
    particle by particle (by GlobalID) to --rtol relative to each field's largest magnitude, and its
    diagnostics.csv has the same rows to --rtol.

The daemons are stopped at the end, on failure too, and by a watchdog if this script is killed. Exit status 77
(ctest SKIP_RETURN_CODE) when Slurm or munge is not installed or the test does not run as root.

--scheduler pbs-standin runs scripts/pbs/sphwave.pbs the same way under a stand-in qsub (no PBS server: the job
script's own clock, which asks for the checkpoint at the walltime less the margin, the resubmission and its
dependency; the stand-in sends SIGTERM at the walltime and SIGKILL 2 s later, as PBS does).

  check_slurm.py --sphwave build/sphwave --mpiexec mpirun --workdir DIR [--time 1] [--margin 30] [--timeout 480]
                 [--rtol 1e-10] --tfinal T [--min-wall 40] -- SPHWAVE OPTIONS (an -options_file and overrides; no
                 -output_dir, no -sph_tfinal: --tfinal gives it; on a fast machine -sph_cfl is cut, up to twice,
                 until the uninterrupted run takes --min-wall s, so that it outlasts the first job: more steps to the
                 same end time, which keeps the case within the time its options file is made for)
"""
import argparse
import glob
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

import numpy as np

SKIP = 77
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'scripts'))
import sphout  # noqa: E402


def log(msg):
    print(f'check_slurm: {msg}', flush=True)


def free_ports(n):
    socks, ports = [], []
    for _ in range(n):
        s = socket.socket()
        s.bind(('', 0))
        socks.append(s)
        ports.append(s.getsockname()[1])
    for s in socks:
        s.close()
    return ports


class Cluster:
    """munged + slurmctld + slurmd in the foreground, their files in a temporary directory."""

    def __init__(self):
        self.tmp = tempfile.mkdtemp(prefix='sphslurm.')  # short: a unix socket path has at most 107 characters
        os.chmod(self.tmp, 0o700)
        self.procs = []
        self.conf = os.path.join(self.tmp, 'slurm.conf')
        self.env = dict(os.environ, SLURM_CONF=self.conf)

    def start(self):
        t = self.tmp
        for d in ('munge', 'state', 'spool'):
            os.makedirs(os.path.join(t, d), mode=0o700)
        key = os.path.join(t, 'munge', 'munge.key')
        with open(key, 'wb') as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o600)
        sock = os.path.join(t, 'munge', 'munge.socket')
        self.spawn(['munged', '-F', '--force', f'--socket={sock}', f'--key-file={key}',
                    f'--log-file={t}/munge/munged.log', f'--pid-file={t}/munge/munged.pid',
                    f'--seed-file={t}/munge/munged.seed'], 'munged')
        self.wait_for(lambda: os.path.exists(sock), 'munged\'s socket', 15)
        host = socket.gethostname().split('.')[0]
        node = subprocess.run(['slurmd', '-C'], capture_output=True, text=True, check=True).stdout.splitlines()[0]
        node = re.sub(r'^NodeName=\S+', f'NodeName={host} NodeAddr=127.0.0.1', node)
        ctld_port, d_port = free_ports(2)
        with open(self.conf, 'w') as f:
            f.write(f"""# one-node Slurm for tests/check_slurm.py
ClusterName=sphwavetest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={d_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={sock}
CredType=cred/munge
StateSaveLocation={t}/state
SlurmdSpoolDir={t}/spool
SlurmctldPidFile={t}/slurmctld.pid
SlurmdPidFile={t}/slurmd.pid
SlurmctldLogFile={t}/slurmctld.log
SlurmdLogFile={t}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
KillWait=30
MinJobAge=900
InactiveLimit=0
SlurmctldTimeout=30
SlurmdTimeout=60
{node} State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
""")
        self.spawn(['slurmctld', '-D', '-i', '-f', self.conf], 'slurmctld')
        self.spawn(['slurmd', '-D', '-f', self.conf], 'slurmd')
        self.wait_for(lambda: self.run(['sinfo', '-h', '-o', '%T'], check=False).strip() == 'idle',
                      'the node to be idle in sinfo', 60)
        self.watchdog()

    def spawn(self, cmd, name):
        out = open(os.path.join(self.tmp, f'{name}.stdout'), 'w')
        self.procs.append((name, subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, env=self.env)))

    def watchdog(self):
        """A detached shell that stops the daemons and removes the directory once this script is gone (killed by
        a ctest timeout, say); double-forked so that a kill of this script's process tree does not reach it."""
        pids = ' '.join(str(p.pid) for _, p in self.procs)
        script = (f'while kill -0 {os.getpid()} 2>/dev/null; do sleep 2; done; '
                  f'for p in {pids}; do kill $p 2>/dev/null; done; sleep 3; '
                  f'for p in {pids}; do kill -9 $p 2>/dev/null; done; rm -rf {self.tmp}')
        subprocess.Popen(['bash', '-c', 'setsid bash -c "$0" > /dev/null 2>&1 < /dev/null &', script])

    def wait_for(self, ok, what, timeout):
        t0 = time.time()
        while not ok():
            for name, p in self.procs:
                if p.poll() is not None:
                    self.dump_logs()
                    raise SystemExit(f'check_slurm: {name} exited with status {p.returncode} while waiting for {what}')
            if time.time() - t0 > timeout:
                self.dump_logs()
                raise SystemExit(f'check_slurm: timed out after {timeout} s waiting for {what}')
            time.sleep(0.5)

    def run(self, cmd, check=True):
        r = subprocess.run(cmd, capture_output=True, text=True, env=self.env)
        if check and r.returncode != 0:
            raise SystemExit(f'check_slurm: {" ".join(cmd)} failed: {r.stderr.strip()}')
        return r.stdout

    def dump_logs(self):
        for f in sorted(glob.glob(os.path.join(self.tmp, '*.log')) + glob.glob(os.path.join(self.tmp, '*.stdout'))
                        + [os.path.join(self.tmp, 'munge', 'munged.log')]):
            if os.path.exists(f):
                lines = open(f, errors='replace').read().splitlines()[-15:]
                print(f'--- {os.path.basename(f)} (last lines)\n' + '\n'.join(lines))

    def stop(self):
        if shutil.which('scancel'):
            subprocess.run(['scancel', '--user=root'], capture_output=True, env=self.env)
        for _, p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
        for _, p in reversed(self.procs):
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        shutil.rmtree(self.tmp, ignore_errors=True)


    sched = 'slurm'

    def describe(self):
        return f'one-node Slurm up in {self.tmp} ({self.run(["sinfo", "-h", "-o", "%N %c CPUs %T"]).strip()})'

    def active(self):
        return self.run(['squeue', '-h', '-t', 'PD,R,CF,CG', '-o', '%i'], check=False).split()

    def jobs(self):
        """Every job Slurm still knows (MinJobAge keeps finished ones): dicts of scontrol's fields."""
        out = self.run(['scontrol', 'show', 'job', '-o'], check=False)
        res = []
        for line in out.splitlines():
            if 'JobId=' in line:
                res.append(dict(re.findall(r'(\w+)=(\S*)', line)))
        return sorted(res, key=lambda j: int(j['JobId']))


STANDIN_QSUB = r"""#!/usr/bin/env bash
# Stand-in qsub of tests/check_slurm.py --scheduler pbs-standin: runs the job script as a detached "job" in a
# session of its own with the -v variables, PBS_JOBID and the walltime of -l walltime=: at the walltime it sends
# SIGTERM to the job's session and SIGKILL 2 s later (PBS's kill_delay); honours -W depend=afterany:ID.
set -euo pipefail
dir=@DIR@
vars="" out="" wall="" dep=""
while [ $# -gt 1 ]; do
  case $1 in
    -v) vars=$2; shift 2 ;;
    -o) out=$2; shift 2 ;;
    -l) case $2 in walltime=*) wall=${2#walltime=} ;; esac; shift 2 ;;
    -W) dep=${2#depend=afterany:}; shift 2 ;;
    -V) shift ;;
    *) shift 2 ;;
  esac
done
script=$1
id=$(( $(cat "$dir/counter" 2> /dev/null || echo 0) + 1 )); echo "$id" > "$dir/counter"
IFS=: read -r h m sec <<< "$wall"; wall_s=$(( 10#$h * 3600 + 10#$m * 60 + 10#$sec ))
touch "$dir/$id.queued"
(
  while [ -n "$dep" ] && [ -e "$dir/${dep%%.*}.queued" ]; do sleep 0.5; done
  IFS=, read -r -a kv <<< "$vars"
  start=$(date +%s)
  env "${kv[@]}" PBS_JOBID="$id.standin" setsid bash "$script" > "${out%/}/$id.standin.OU" 2>&1 &
  jp=$!
  ( sleep "$wall_s"; kill -0 "$jp" 2> /dev/null && { echo killed > "$dir/$id.walltime"; kill -TERM -- "-$jp";
    sleep 2; kill -KILL -- "-$jp"; } ) 2> /dev/null &
  rc=0; wait "$jp" || rc=$?
  echo "$rc $(( $(date +%s) - start ))" > "$dir/$id.rc"
  rm -f "$dir/$id.queued"
) > /dev/null 2>&1 < /dev/null &
echo "$id.standin"
"""


class StandinPBS:
    """scripts/pbs/sphwave.pbs under a stand-in qsub (STANDIN_QSUB): no PBS server, the job script's own logic."""
    sched = 'pbs'

    def __init__(self):
        self.tmp = tempfile.mkdtemp(prefix='sphpbs.')
        os.makedirs(os.path.join(self.tmp, 'bin'))
        q = os.path.join(self.tmp, 'bin', 'qsub')
        with open(q, 'w') as f:
            f.write(STANDIN_QSUB.replace('@DIR@', self.tmp))
        os.chmod(q, 0o755)
        self.env = dict(os.environ, PATH=os.path.join(self.tmp, 'bin') + os.pathsep + os.environ['PATH'])
        self.env.pop('SLURM_CONF', None)

    def start(self):
        pass

    def describe(self):
        return f'stand-in qsub in {self.tmp}/bin'

    def active(self):
        return [os.path.basename(f).split('.')[0] for f in glob.glob(os.path.join(self.tmp, '*.queued'))]

    def jobs(self):
        res = []
        for f in sorted(glob.glob(os.path.join(self.tmp, '*.rc')), key=lambda f: int(os.path.basename(f).split('.')[0])):
            i = os.path.basename(f).split('.')[0]
            rc, secs = open(f).read().split()
            killed = os.path.exists(os.path.join(self.tmp, f'{i}.walltime'))
            res.append({'JobId': i, 'JobState': 'KILLED_AT_WALLTIME' if killed else 'COMPLETED',
                        'ExitCode': f'{rc}:0', 'RunTime': f'{secs} s', 'TimeLimit': '-'})
        return res

    def dump_logs(self):
        pass

    def stop(self):
        shutil.rmtree(self.tmp, ignore_errors=True)


def compare_runs(ref, run, rtol):
    """Largest difference of the snapshots (by GlobalID) and diagnostics over the field's largest magnitude."""
    fails, worst = [], 0.0
    sr, sc = sphout.snapshots(ref), sphout.snapshots(run)
    tr = [sphout.load_snapshot(f)['Time'] for f in sr]
    tc = [sphout.load_snapshot(f)['Time'] for f in sc]
    if len(tr) != len(tc) or not np.allclose(tr, tc, rtol=1e-12, atol=1e-12):
        fails.append(f'snapshot times differ: uninterrupted {tr}, chain {tc}')
        return fails, float('inf')
    for fr, fc in zip(sr, sc):
        a, b = sphout.load_snapshot(fr), sphout.load_snapshot(fc)
        ia, ib = np.argsort(a['GlobalID']), np.argsort(b['GlobalID'])
        if not np.array_equal(a['GlobalID'][ia], b['GlobalID'][ib]):
            fails.append(f'{os.path.basename(fc)}: the particles (GlobalIDs) differ')
            continue
        for k in ('Coordinates', 'Velocity', 'Density', 'Pressure', 'Kind'):
            x, y = np.asarray(a[k])[ia], np.asarray(b[k])[ib]
            scale = max(float(np.max(np.abs(x))), 1e-300)
            d = float(np.max(np.abs(x - y))) / scale
            worst = max(worst, d)
            if d > rtol:
                fails.append(f'{os.path.basename(fc)} (t = {a["Time"]:g} s): {k} differs by {d:.3g} of its largest value')
    da, db = sphout.read_csv(os.path.join(ref, 'diagnostics.csv')), sphout.read_csv(os.path.join(run, 'diagnostics.csv'))
    if list(da) != list(db) or len(da[next(iter(da))]) != len(db[next(iter(db))]):
        fails.append(f'diagnostics.csv: {len(db[next(iter(db))])} rows of {list(db)}, uninterrupted '
                     f'{len(da[next(iter(da))])} of {list(da)}')
    else:
        for k in da:
            scale = max(float(np.max(np.abs(da[k]))), 1e-300)
            d = float(np.max(np.abs(da[k] - db[k]))) / scale
            if d > rtol:
                fails.append(f'diagnostics.csv: column {k} differs by {d:.3g} of its largest value')
    return fails, worst


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--scheduler', choices=('slurm', 'pbs-standin'), default='slurm',
                    help='a real one-node Slurm, or scripts/pbs/sphwave.pbs under a stand-in qsub')
    ap.add_argument('--sphwave', required=True)
    ap.add_argument('--mpiexec', default='mpirun')
    ap.add_argument('--workdir', required=True)
    ap.add_argument('--ranks', type=int, default=2)
    ap.add_argument('--time', default='1', help='wall time of each job (Slurm minutes)')
    ap.add_argument('--margin', type=int, default=30, help='seconds before the limit for the signal')
    ap.add_argument('--max-jobs', type=int, default=8)
    ap.add_argument('--timeout', type=float, default=480, help='seconds for the chain to end')
    ap.add_argument('--rtol', type=float, default=1e-10)
    ap.add_argument('--tfinal', type=float, required=True, help='-sph_tfinal of the case')
    ap.add_argument('--min-wall', type=float, default=40, help='seconds the uninterrupted run must take at least')
    ap.add_argument('solver', nargs=argparse.REMAINDER)
    a = ap.parse_args()
    solver = a.solver[1:] if a.solver[:1] == ['--'] else a.solver

    need = [c for c in ('munged', 'slurmctld', 'slurmd', 'sbatch', 'squeue', 'scontrol', 'sinfo') if not shutil.which(c)]
    if a.scheduler != 'slurm':
        pass
    elif need:
        log(f'SKIP: not installed: {" ".join(need)} (Debian: apt-get install slurm-wlm munge)')
        return SKIP
    elif os.geteuid() != 0:
        log('SKIP: the one-node cluster runs its daemons as root; run as root')
        return SKIP

    work = os.path.abspath(a.workdir)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    ref, chain = os.path.join(work, 'uninterrupted'), os.path.join(work, 'chain')
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    t_start = time.time()

    # The uninterrupted run first (the cluster is not up yet: the two would share the cores). It must take clearly
    # longer than a job's time before its signal, or the chain would finish in one job: on a fast machine -sph_cfl
    # is cut (at most twice, by at most 4) in proportion until it takes --min-wall seconds. (Doubling the end time instead took the dam break
    # to four and six times the 0.2 s of its options file, where a slow particle drifted into a wall at 0.79 s.)
    tfinal, cfl = a.tfinal, None  # the options file's -sph_cfl until a cut is needed
    for attempt in range(3):
        shutil.rmtree(ref, ignore_errors=True)
        t0 = time.time()
        r = subprocess.run([a.mpiexec, '-n', str(a.ranks), '--oversubscribe', a.sphwave] + solver
                           + ['-sph_tfinal', repr(tfinal)] + (['-sph_cfl', repr(cfl)] if cfl else [])
                           + ['-output_dir', ref, '-quiet'], env=env, capture_output=True, text=True)
        if r.returncode != 0:
            print(r.stdout[-3000:], r.stderr[-3000:])
            log(f'FAIL: the uninterrupted run exited with status {r.returncode}')
            return 1
        t_ref = time.time() - t0
        used = json.load(open(os.path.join(ref, 'summary.json')))['parameters']['cfl']
        log(f'uninterrupted run to t = {tfinal:g} s at -sph_cfl {used:g}: {t_ref:.1f} s at {a.ranks} ranks')
        if t_ref >= a.min_wall:
            break
        cfl = used * max(0.25, t_ref / (1.4 * a.min_wall))  # aimed at two fifths beyond --min-wall: mostly one more run
    solver = solver + ['-sph_tfinal', repr(tfinal)] + (['-sph_cfl', repr(cfl)] if cfl else [])

    cl = Cluster() if a.scheduler == 'slurm' else StandinPBS()
    try:
        cl.start()
        log(cl.describe())
        # -J: the job name; the chain's own options file and overrides are the solver's arguments
        opts = [s for s in solver]
        if '-options_file' not in opts:
            log('FAIL: give the case as -options_file FILE [overrides] after --')
            return 2
        i = opts.index('-options_file')
        ofile, rest = opts[i + 1], opts[:i] + opts[i + 2:]
        cenv = dict(cl.env, **{k: env[k] for k in ('OMPI_ALLOW_RUN_AS_ROOT', 'OMPI_ALLOW_RUN_AS_ROOT_CONFIRM')},
                    SPHWAVE_BIN=os.path.abspath(a.sphwave), SPHWAVE_MPIRUN=a.mpiexec)
        t0 = time.time()
        r = subprocess.run([os.path.join(ROOT, 'scripts', 'cluster_submit.sh'), '-s', cl.sched, '-o', ofile,
                            '-n', str(a.ranks), '-N', '1', '-t', a.time, '-m', str(a.margin), '-r', str(a.max_jobs),
                            '-d', chain, '-J', 'sphwave-test', '--'] + rest + ['-quiet'],
                           env=cenv, capture_output=True, text=True)
        print(r.stdout.strip(), r.stderr.strip())
        if r.returncode != 0:
            log('FAIL: cluster_submit.sh failed')
            return 1
        legs = os.path.join(chain, 'cluster', 'legs.log')
        ended = ('finished', 'FAILED', 'not resubmitting')
        last_len = 0
        while True:
            text = open(legs).read() if os.path.exists(legs) else ''
            if len(text) > last_len:
                for line in text[last_len:].splitlines():
                    log(f'  +{time.time() - t0:5.0f} s  {line}')
                last_len = len(text)
            active = cl.active()
            lines = text.strip().splitlines()
            if lines and any(e in lines[-1] for e in ended) and not active:
                break
            if time.time() - t0 > a.timeout:
                log(f'FAIL: the chain did not end within {a.timeout:.0f} s (jobs still queued: {active})')
                cl.dump_logs()
                return 1
            time.sleep(2)
        t_chain = time.time() - t0

        fails = []
        js = cl.jobs()
        for j in js:
            log(f'  job {j["JobId"]}: {j.get("JobState")} exit {j.get("ExitCode")} run time {j.get("RunTime")} '
                f'limit {j.get("TimeLimit")}')
            if j.get('JobState') != 'COMPLETED' or j.get('ExitCode') != '0:0':
                fails.append(f'job {j["JobId"]} ended {j.get("JobState")} with exit code {j.get("ExitCode")}')
        lines = open(legs).read().strip().splitlines()
        starts = sum(' start ' in l for l in lines)
        resubmits = sum('submitted job' in l for l in lines)
        signals = sum('signal ' in l for l in lines)
        if 'finished' not in lines[-1]:
            fails.append(f'the chain did not finish: {lines[-1]}')
        if resubmits < 1 or starts < 2:
            fails.append(f'no resubmission ({starts} job(s)): make the case longer than a job or the margin larger')
        if len(js) != starts:
            fails.append(f'{len(js)} Slurm jobs but {starts} starts in legs.log')
        s = sphout.summary(chain)
        tf = s['parameters'].get('tfinal')
        if 'stopped' in s or 'failure' in s:
            fails.append(f'summary.json: {s.get("stopped") or s.get("failure")}')
        if tf is None or abs(s['t_final_s'] - tf) > 1e-9 * max(1.0, tf):
            fails.append(f'summary.json: t = {s["t_final_s"]} s, not -sph_tfinal {tf}')
        if s.get('restarts', 1) < 1:
            fails.append('summary.json: "restarts" is 0')
        f2, worst = compare_runs(ref, chain, a.rtol)
        fails += f2
        n_snap = len(sphout.snapshots(chain))
        for f in sorted(glob.glob(os.path.join(chain, 'cluster', '*.out')) + glob.glob(os.path.join(chain, 'cluster', '*.OU')))[:1]:
            print(f'--- {f} (first job\'s output, last lines)\n' + '\n'.join(open(f).read().splitlines()[-8:]))
        log(f'chain: {starts} jobs, {resubmits} resubmission(s), {signals} warning signal(s), {t_chain:.0f} s '
            f'(uninterrupted {t_ref:.0f} s); {n_snap} snapshots; largest difference from the uninterrupted run '
            f'{worst:.3g} of a field\'s largest value (limit {a.rtol:g}); whole test {time.time() - t_start:.0f} s')
        if fails:
            for f in fails:
                log(f'FAIL: {f}')
            return 1
        log('PASS')
        return 0
    finally:
        cl.stop()


if __name__ == '__main__':
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # so that "finally" stops the daemons
    sys.exit(main())
