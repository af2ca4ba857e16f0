# One job of a sphwave job chain, shared by scripts/slurm/sphwave.sbatch and scripts/pbs/sphwave.pbs, which source
# it and call sphwave_job; scripts/cluster_submit.sh writes the chain's job.conf (the job finds it through
# SPHWAVE_JOB_CONF) and submits the jobs. Not to be run by itself.
#
# The job runs mpirun ... sphwave -options_file F -output_dir D -checkpoint_wall W [-restart D/checkpoint.h5 when
# there is one] in the background and waits for it. SIGUSR1 or SIGTERM to this shell (Slurm's --signal=B:USR1@margin,
# PBS's SIGTERM at the limit) and, on PBS, its own timer at the wall time less the margin are passed on to mpirun
# as SIGUSR1, which Open MPI's mpirun forwards to every rank (a SIGTERM to mpirun would make it kill the ranks
# within seconds); the solver then writes a checkpoint at the end of its step and exits 0 with "stopped" in
# summary.json. Afterwards the job reads summary.json: finished (t reached -sph_tfinal) ends the chain; stopped
# submits the next job (cluster_submit.sh --next), unless the chain has had SPHWAVE_MAX_LEGS jobs; anything else
# is a failure, reported with the solver's exit status and no resubmission. Every decision goes to
# D/cluster/legs.log.

sphwave_log() { echo "$(date -Is) job $SPHWAVE_LEG ($SPHWAVE_JOBID) $*" | tee -a "$SPHWAVE_OUTDIR/cluster/legs.log"; }

# What summary.json (written by this job, newer than the marker) says: finished, stopped or failed.
sphwave_outcome() {
  local s=$SPHWAVE_OUTDIR/summary.json t tf steps maxsteps
  if [ ! -f "$s" ] || [ ! "$s" -nt "$1" ]; then echo none; return; fi
  if grep -q '^  "failure":' "$s"; then echo failed; return; fi
  if grep -q '^  "stopped":' "$s"; then echo stopped; return; fi
  t=$(sed -n 's/^  "t_final_s": \([^,]*\),$/\1/p' "$s")
  steps=$(sed -n 's/^  "steps": \([^,]*\),$/\1/p' "$s")
  tf=$(grep -o '"tfinal": [^,}]*' "$s" | head -n 1 | cut -d' ' -f2)
  maxsteps=$(grep -o '"max_steps": [^,}]*' "$s" | head -n 1 | cut -d' ' -f2)
  if awk -v t="$t" -v tf="$tf" -v n="$steps" -v mx="${maxsteps:--1}" \
       'BEGIN { exit !((t != "" && tf != "" && t >= tf - 1e-9 * (tf > 1 ? tf : 1)) || (mx >= 0 && n >= mx)) }'; then
    echo finished
  else
    echo unfinished
  fi
}

sphwave_job() {
  local sched=$1
  : "${SPHWAVE_JOB_CONF:?this job is submitted by scripts/cluster_submit.sh, which sets SPHWAVE_JOB_CONF}"
  # shellcheck source=/dev/null
  source "$SPHWAVE_JOB_CONF"
  SPHWAVE_LEG=${SPHWAVE_LEG:-1}
  if [ "$sched" = slurm ]; then SPHWAVE_JOBID=${SLURM_JOB_ID:-?}; else SPHWAVE_JOBID=${PBS_JOBID:-?}; fi
  cd "$SPHWAVE_OUTDIR"
  local ck=$SPHWAVE_OUTDIR/checkpoint.h5 marker=$SPHWAVE_OUTDIR/cluster/.leg$SPHWAVE_LEG restart=() deadline=0
  local pid rc outcome start
  start=$(date +%s)
  [ "$sched" = pbs ] && deadline=$(( start + ${PBS_WALLTIME:-$SPHWAVE_WALL_SECONDS} - SPHWAVE_MARGIN ))
  rm -f "$marker"; : > "$marker"  # written now: summary.json newer than it is this job's
  if [ -f "$ck" ]; then
    restart=(-restart "$ck")
    sphwave_log "start on $(hostname), continuing $ck"
  else
    sphwave_log "start on $(hostname)"
  fi

  SPHWAVE_SIGNAL=""
  trap 'SPHWAVE_SIGNAL=${SPHWAVE_SIGNAL:-USR1}' USR1
  trap 'SPHWAVE_SIGNAL=${SPHWAVE_SIGNAL:-TERM}' TERM
  "${SPHWAVE_MPIRUN[@]}" "$SPHWAVE_RANKS_FLAG" "$SPHWAVE_RANKS" "$SPHWAVE_BIN" -options_file "$SPHWAVE_OPTIONS_FILE" \
    "${SPHWAVE_EXTRA[@]}" -output_dir "$SPHWAVE_OUTDIR" -checkpoint_wall "$SPHWAVE_CHECKPOINT_WALL" "${restart[@]}" &
  pid=$!
  local forwarded="" t0=$SECONDS
  # Poll once a second (a trap runs between the polls): pass a signal on, once, as SIGUSR1; not in the first
  # 2 s, before the ranks have set their handler (the solver sets it right after PetscInitialize).
  while kill -0 "$pid" 2> /dev/null; do
    if [ "$deadline" -gt 0 ] && [ -z "$SPHWAVE_SIGNAL" ] && [ "$(date +%s)" -ge "$deadline" ]; then SPHWAVE_SIGNAL=timer; fi
    if [ -n "$SPHWAVE_SIGNAL" ] && [ -z "$forwarded" ] && [ $((SECONDS - t0)) -ge 2 ]; then
      forwarded=1
      sphwave_log "signal $SPHWAVE_SIGNAL: asking the solver for a checkpoint (SIGUSR1 to mpirun)"
      kill -USR1 "$pid" 2> /dev/null || true
    fi
    sleep 1 & wait $! 2> /dev/null || true
  done
  rc=0; wait "$pid" || rc=$?
  trap - USR1 TERM

  outcome=$(sphwave_outcome "$marker")
  case $outcome in
    finished)
      if [ "$rc" -eq 0 ]; then sphwave_log "finished: the run reached its end (summary.json)"; return 0; fi ;;
    stopped)
      if [ "$rc" -eq 0 ]; then
        if [ "$SPHWAVE_LEG" -ge "$SPHWAVE_MAX_LEGS" ]; then
          sphwave_log "stopped with a checkpoint; not resubmitting: the chain has had its $SPHWAVE_MAX_LEGS jobs (continue with scripts/cluster_submit.sh --continue $SPHWAVE_OUTDIR)"
          return 0
        fi
        local id
        if id=$("$SPHWAVE_ROOT/scripts/cluster_submit.sh" --next "$SPHWAVE_JOB_CONF" $((SPHWAVE_LEG + 1))) && [ -n "$id" ]; then
          sphwave_log "stopped with a checkpoint; submitted job $((SPHWAVE_LEG + 1)): $id"
          return 0
        fi
        sphwave_log "stopped with a checkpoint; the resubmission FAILED (continue with scripts/cluster_submit.sh --continue $SPHWAVE_OUTDIR)"
        return 1
      fi ;;
  esac
  sphwave_log "FAILED: solver exit status $rc, summary.json: $outcome${SPHWAVE_SIGNAL:+ (after signal $SPHWAVE_SIGNAL)}; not resubmitting"
  [ "$rc" -ne 0 ] && return "$rc"
  return 1
}
