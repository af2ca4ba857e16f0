#!/usr/bin/env bash
# Submits a sphwave run to a batch system as a chain of jobs: each job runs until shortly before its time limit,
# has the solver write a checkpoint and stop, and submits the next job, which continues from the checkpoint
# (-restart), until the run reaches -sph_tfinal (or fails, or the chain reaches its maximum number of jobs).
#
#   scripts/cluster_submit.sh -o input/breaking.opts -n 64 -N 2 -t 12:00:00 [options] [-- extra sphwave options]
#   scripts/cluster_submit.sh --continue OUTDIR [-r MAXJOBS]     # submit the next job of a stopped chain
#
#   -s slurm|pbs   batch system (default: slurm if sbatch is on PATH, else pbs if qsub is)
#   -o FILE        sphwave options file (required)
#   -d DIR         output directory (default: the file's -output_dir, else output/<file name without .opts>)
#   -n RANKS       MPI ranks (default 2)
#   -N NODES       nodes (default 1)
#   -t WALL        wall time of each job: MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS (default 1:00:00)
#   -m SECONDS     margin: the checkpoint is asked for this long before the limit (default 300); it must cover
#                  the step under way, the checkpoint write and Slurm's up to ~30 s early or late signal
#   -w MINUTES     -checkpoint_wall of the solver, a checkpoint every so many wall minutes as a safety net
#                  (default a third of the time before the margin, at most 60; 0: none)
#   -r MAXJOBS     most jobs in the chain, the first included (default 10)
#   -q QUEUE       partition (Slurm) or queue (PBS)
#   -A ACCOUNT     account to charge
#   -J NAME        job name (default sphwave-<options file name>)
#   -x 'OPTIONS'   further options for sbatch/qsub, split at spaces (e.g. '--mem=8G --qos=long')
#   -l SPEC        PBS only: the node request instead of select=NODES:ncpus=P:mpiprocs=P (e.g. nodes=2:ppn=32
#                  on Torque)
#   --dry-run      write DIR/cluster/job.conf and print the submit command; submit nothing
#
# Environment: SPHWAVE_BIN (solver, default build/sphwave of this checkout), SPHWAVE_MPIRUN (launcher command,
# default mpirun; e.g. "mpirun --bind-to core" or "srun --mpi=pmix"), SPHWAVE_RANKS_FLAG (default -n).
# What it writes: DIR/cluster/job.conf (everything the jobs need, sourced by scripts/slurm/sphwave.sbatch and
# scripts/pbs/sphwave.pbs; edit it to change a chain between jobs), DIR/cluster/legs.log (a line per job: start,
# restart, end and what the job decided) and the jobs' output DIR/cluster/<job id>.out.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
prog=cluster_submit.sh
die() { echo "$prog: error: $*" >&2; exit 2; }

# Wall time in Slurm's forms -> seconds.
wall_seconds() {
  local s=$1 d=0 h=0 m=0 sec=0
  if [[ $s =~ ^([0-9]+)-([0-9]+)(:([0-9]+)(:([0-9]+))?)?$ ]]; then
    d=${BASH_REMATCH[1]}; h=${BASH_REMATCH[2]}; m=${BASH_REMATCH[4]:-0}; sec=${BASH_REMATCH[6]:-0}
  elif [[ $s =~ ^([0-9]+):([0-9]+):([0-9]+)$ ]]; then
    h=${BASH_REMATCH[1]}; m=${BASH_REMATCH[2]}; sec=${BASH_REMATCH[3]}
  elif [[ $s =~ ^([0-9]+):([0-9]+)$ ]]; then
    m=${BASH_REMATCH[1]}; sec=${BASH_REMATCH[2]}
  elif [[ $s =~ ^([0-9]+)$ ]]; then
    m=${BASH_REMATCH[1]}
  else
    return 1
  fi
  echo $(( 10#$d * 86400 + 10#$h * 3600 + 10#$m * 60 + 10#$sec ))
}
hms() { printf '%d:%02d:%02d' $(($1 / 3600)) $(($1 % 3600 / 60)) $(($1 % 60)); }
is_uint() { [[ $1 =~ ^[0-9]+$ ]]; }

# Submits job number $2 of the chain described by the sourced job.conf $1 (the jobs call this for the next one
# through "cluster_submit.sh --next"); prints the job id. Run inside a job, the next job depends on this one.
submit_leg() {
  local conf=$1 leg=$2 cmd dep=()
  # shellcheck source=/dev/null
  source "$conf"
  if [ "$SPHWAVE_SCHED" = slurm ]; then
    [ -n "${SLURM_JOB_ID:-}" ] && dep=(--dependency="afterany:$SLURM_JOB_ID")
    cmd=(sbatch --parsable "${SPHWAVE_SUBMIT_OPTS[@]}" "${dep[@]}"
         --export="ALL,SPHWAVE_JOB_CONF=$conf,SPHWAVE_LEG=$leg" "$SPHWAVE_ROOT/scripts/slurm/sphwave.sbatch")
  else
    [ -n "${PBS_JOBID:-}" ] && dep=(-W "depend=afterany:$PBS_JOBID")
    cmd=(qsub "${SPHWAVE_SUBMIT_OPTS[@]}" "${dep[@]}" -V
         -v "SPHWAVE_JOB_CONF=$conf,SPHWAVE_LEG=$leg" "$SPHWAVE_ROOT/scripts/pbs/sphwave.pbs")
  fi
  if [ -n "${DRY_RUN:-}" ]; then printf '%q ' "${cmd[@]}"; echo; return 0; fi
  # A job's own SLURM_*/PBS_* variables must not leak into the next job's submission (sbatch reads some).
  ( for v in $(compgen -e); do
      case $v in SLURM_CONF) ;; SLURM_*|PBS_*) unset "$v" ;; esac
    done
    "${cmd[@]}" ) | tail -n 1 | cut -d';' -f1
}

sched="" opts="" outdir="" ranks=2 nodes=1 wall=1:00:00 margin=300 ckwall="" maxjobs=10 queue="" account=""
name="" xopts="" pbsl="" cont="" next="" nextleg="" DRY_RUN=""
while [ $# -gt 0 ]; do
  case $1 in
    -s) sched=${2:-}; shift 2 ;;
    -o) opts=${2:-}; shift 2 ;;
    -d) outdir=${2:-}; shift 2 ;;
    -n) ranks=${2:-}; shift 2 ;;
    -N) nodes=${2:-}; shift 2 ;;
    -t) wall=${2:-}; shift 2 ;;
    -m) margin=${2:-}; shift 2 ;;
    -w) ckwall=${2:-}; shift 2 ;;
    -r) maxjobs=${2:-}; shift 2 ;;
    -q) queue=${2:-}; shift 2 ;;
    -A) account=${2:-}; shift 2 ;;
    -J) name=${2:-}; shift 2 ;;
    -x) xopts=${2:-}; shift 2 ;;
    -l) pbsl=${2:-}; shift 2 ;;
    --continue) cont=${2:-}; [ -n "$cont" ] || die "--continue needs the output directory"; shift 2 ;;
    --next) next=${2:-}; nextleg=${3:-}; shift $(( $# < 3 ? $# : 3 )) ;;  # used by the jobs: --next CONF LEG
    --dry-run) DRY_RUN=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    --) shift; break ;;
    *) die "unknown argument '$1' (see $prog -h)" ;;
  esac
done

if [ -n "$next" ]; then  # from a job: submit the next one of its chain
  is_uint "$nextleg" || die "--next CONF LEG: LEG must be a number"
  [ -f "$next" ] || die "--next $next: no such job.conf"
  submit_leg "$next" "$nextleg"
  exit 0
fi

if [ -n "$cont" ]; then  # continue a chain by hand (after its maximum, a failed job, a crash)
  conf=$(cd "$cont" 2>/dev/null && pwd)/cluster/job.conf
  [ -f "$conf" ] || die "$cont/cluster/job.conf not found: not a directory written by $prog"
  [ -f "$(dirname "$conf")/../checkpoint.h5" ] || die "$cont has no checkpoint.h5 to continue from"
  is_uint "$maxjobs" || die "-r $maxjobs must be a whole number"
  legs=$(grep -c ' start ' "$(dirname "$conf")/legs.log" 2>/dev/null || true)
  leg=$(( ${legs:-0} + 1 ))
  # the maximum counts from this job on: a continued chain may run up to MAXJOBS more jobs
  sed -i "s/^SPHWAVE_MAX_LEGS=.*/SPHWAVE_MAX_LEGS=$(( leg - 1 + maxjobs ))/" "$conf"
  id=$(submit_leg "$conf" "$leg")
  echo "$prog: submitted job $id (job $leg of the chain, continuing $cont/checkpoint.h5)"
  exit 0
fi

# ---- a new chain: check the parameters, one line for the first one that is wrong ----
if [ -z "$sched" ]; then
  if command -v sbatch > /dev/null; then sched=slurm; elif command -v qsub > /dev/null; then sched=pbs
  else die "neither sbatch nor qsub is on PATH (give -s slurm|pbs to write the job for another machine with --dry-run)"; fi
fi
[ "$sched" = slurm ] || [ "$sched" = pbs ] || die "-s $sched: the batch system must be slurm or pbs"
[ -n "$opts" ] || die "no options file: give -o input/X.opts"
[ -f "$opts" ] || die "-o $opts: no such options file"
opts=$(cd "$(dirname "$opts")" && pwd)/$(basename "$opts")
is_uint "$ranks" && [ "$ranks" -ge 1 ] || die "-n $ranks: the rank count must be a whole number >= 1"
is_uint "$nodes" && [ "$nodes" -ge 1 ] || die "-N $nodes: the node count must be a whole number >= 1"
[ "$nodes" -le "$ranks" ] || die "-N $nodes: more nodes than the $ranks ranks"
wall_s=$(wall_seconds "$wall") || die "-t $wall: the wall time must be MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS"
[ "$wall_s" -ge 60 ] || die "-t $wall: the wall time must be at least a minute"
is_uint "$margin" || die "-m $margin: the margin must be whole seconds"
[ "$margin" -lt "$wall_s" ] || die "-m $margin: the margin must be shorter than the wall time ($wall_s s)"
if [ -z "$ckwall" ]; then
  ckwall=$(awk -v s=$((wall_s - margin)) 'BEGIN { w = s / 180.0; if (w > 60) w = 60; printf "%.4g", w }')
fi
[[ $ckwall =~ ^[0-9]+([.][0-9]*)?$ ]] || die "-w $ckwall: -checkpoint_wall must be minutes >= 0"
is_uint "$maxjobs" && [ "$maxjobs" -ge 1 ] || die "-r $maxjobs: the most jobs must be a whole number >= 1"
bin=${SPHWAVE_BIN:-$root/build/sphwave}
[ -x "$bin" ] || die "solver $bin not found or not executable (build it: scripts/setup.sh, or set SPHWAVE_BIN)"
read -r -a mpirun <<< "${SPHWAVE_MPIRUN:-mpirun}"
command -v "${mpirun[0]}" > /dev/null || die "launcher ${mpirun[0]} not found (set SPHWAVE_MPIRUN)"
if [ -z "$outdir" ]; then  # the options file's own -output_dir, as the solver would use it
  outdir=$(awk '$1 == "-output_dir" { d = $2 } END { print d }' "$opts")
  [ -n "$outdir" ] || outdir=output/$(basename "$opts" .opts)
fi
for a in "$@"; do [ "$a" = -output_dir ] && die "give the output directory as -d, not -output_dir after --"; done
for a in "$@"; do [ "$a" = -restart ] && die "-restart is the job's own: the chain restarts from DIR/checkpoint.h5"; done
mkdir -p "$outdir/cluster" || die "-d $outdir: cannot create the output directory"
outdir=$(cd "$outdir" && pwd)
[ -e "$outdir/checkpoint.h5" ] && [ -z "$DRY_RUN" ] &&
  die "$outdir has the checkpoint of an earlier run: continue it with $prog --continue $outdir, or remove $outdir/checkpoint.h5"
[ -n "$name" ] || name=sphwave-$(basename "$opts" .opts)
read -r -a extra_sched <<< "$xopts"

if [ "$sched" = slurm ]; then
  # B:USR1 signals the batch shell only; the job script forwards SIGUSR1 to mpirun, which forwards it to every
  # rank (a signal to every process of the job would also reach mpirun's helpers and srun-launched daemons).
  submit=(--job-name="$name" --nodes="$nodes" --ntasks="$ranks" --time="$(hms "$wall_s")"
          --signal="B:USR1@$margin" --output="$outdir/cluster/%j.out" --open-mode=append)
  [ -n "$queue" ] && submit+=(--partition="$queue")
  [ -n "$account" ] && submit+=(--account="$account")
else
  ppn=$(( (ranks + nodes - 1) / nodes ))
  submit=(-N "${name:0:15}" -l "walltime=$(hms "$wall_s")" -l "${pbsl:-select=$nodes:ncpus=$ppn:mpiprocs=$ppn}"
          -j oe -o "$outdir/cluster/")
  [ -n "$queue" ] && submit+=(-q "$queue")
  [ -n "$account" ] && submit+=(-A "$account")
fi
submit+=("${extra_sched[@]}")

conf=$outdir/cluster/job.conf
{
  echo "# sphwave job chain, written by scripts/cluster_submit.sh on $(date -Is); sourced by every job of the chain."
  printf 'SPHWAVE_SCHED=%q\n' "$sched"
  printf 'SPHWAVE_ROOT=%q\n' "$root"
  printf 'SPHWAVE_BIN=%q\n' "$bin"
  printf 'SPHWAVE_MPIRUN=(%s)\n' "$(printf '%q ' "${mpirun[@]}")"
  printf 'SPHWAVE_RANKS_FLAG=%q\n' "${SPHWAVE_RANKS_FLAG:--n}"
  printf 'SPHWAVE_RANKS=%q\n' "$ranks"
  printf 'SPHWAVE_OPTIONS_FILE=%q\n' "$opts"
  printf 'SPHWAVE_OUTDIR=%q\n' "$outdir"
  printf 'SPHWAVE_EXTRA=(%s)\n' "$( [ $# -gt 0 ] && printf '%q ' "$@")"
  printf 'SPHWAVE_WALL_SECONDS=%q\n' "$wall_s"
  printf 'SPHWAVE_MARGIN=%q\n' "$margin"
  printf 'SPHWAVE_CHECKPOINT_WALL=%q\n' "$ckwall"
  printf 'SPHWAVE_MAX_LEGS=%q\n' "$maxjobs"
  printf 'SPHWAVE_SUBMIT_OPTS=(%s)\n' "$(printf '%q ' "${submit[@]}")"
} > "$conf"

if [ -n "$DRY_RUN" ]; then
  cat "$conf"
  echo "# submit command of job 1:"
  submit_leg "$conf" 1
  exit 0
fi
: > "$outdir/cluster/legs.log"
id=$(submit_leg "$conf" 1)
[ -n "$id" ] || die "submission failed"
echo "$prog: submitted job $id ($sched, $ranks ranks on $nodes node(s), $(hms "$wall_s") per job, checkpoint $margin s before the limit, at most $maxjobs jobs); output in $outdir, chain log $outdir/cluster/legs.log"
