#!/usr/bin/env bash
# Throughput benchmark: fluid particle-steps per second of a dam break with output off, at several rank counts.
#   scripts/bench_throughput.sh [a/dx (default 224: 100 352 fluid particles)] [steps (200)] [ranks... (1 2)]
# Prints a table and writes bench/throughput.csv. Run scripts/setup.sh first.
set -euo pipefail
cd "$(dirname "$0")/.."
res=${1:-224}; steps=${2:-200}; shift $(( $# > 2 ? 2 : $# )) || true
ranks=("$@"); [ ${#ranks[@]} -gt 0 ] || ranks=(1 2)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p bench
dx=$(/usr/bin/python3 -c "print(0.05715/$res)")
echo "ranks,fluid_particles,boundary_particles,steps,wall_s,fluid_particle_steps_per_s,per_rank" > bench/throughput.csv
for np in "${ranks[@]}"; do
  out=bench/run_np$np
  mpirun --oversubscribe -n "$np" build/sphwave -options_file input/dambreak.opts -sph_dx "$dx" -sph_max_steps "$steps" \
    -sph_tfinal 10 -output_interval 0 -output_dir "$out" -quiet > "$out.log"
  /usr/bin/python3 - "$out/summary.json" "$np" >> bench/throughput.csv <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); np_ = int(sys.argv[2])
r = s['fluid_particle_steps_per_second']
print(f"{np_},{s['fluid_particles']},{s['boundary_particles']},{s['steps']},{s['wall_seconds']:.3f},{r:.4g},{r / np_:.4g}")
PY
done
column -s, -t bench/throughput.csv
