#!/usr/bin/env bash
# Slurm job of a sphwave job chain: runs the solver until Slurm's warning signal shortly before the time limit,
# then the solver writes a checkpoint and this job submits the next one, which continues from it. Submit it with
#   scripts/cluster_submit.sh -s slurm -o input/X.opts -n RANKS -N NODES -t WALL [-m MARGIN] [-- sphwave options]
# which writes OUTDIR/cluster/job.conf and passes it as SPHWAVE_JOB_CONF (with SPHWAVE_LEG, the job's number in
# the chain); the lines below are defaults that cluster_submit.sh's options override. What the job does:
# scripts/cluster_job.sh.
#SBATCH --job-name=sphwave
#SBATCH --signal=B:USR1@300
#SBATCH --open-mode=append
set -euo pipefail
if [ -z "${SPHWAVE_JOB_CONF:-}" ]; then
  echo "sphwave.sbatch: error: submit this job with scripts/cluster_submit.sh (SPHWAVE_JOB_CONF is not set)" >&2
  exit 2
fi
# Slurm runs a copy of this file: the library is found through the chain's job.conf.
root=$(sed -n 's/^SPHWAVE_ROOT=//p' "$SPHWAVE_JOB_CONF")
eval "root=$root"
# shellcheck source=../cluster_job.sh
source "$root/scripts/cluster_job.sh"
sphwave_job slurm
