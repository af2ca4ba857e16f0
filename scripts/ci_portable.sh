#!/usr/bin/env bash
# A build for any x86-64 CPU (-DSPHWAVE_CPU=x86-64: no AVX2, so the scalar loop runs), installed with
# cmake --install into a prefix, and the quick tests run against it; then the installed binary runs a shipped
# scene from the installed share/sphwave/input. Used by CI; needs the packages of scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
b=build-x86-64
prefix=$(mktemp -d /tmp/sphwave-prefix.XXXXXX)
cmake -S . -B "$b" -DCMAKE_BUILD_TYPE=Release -DSPHWAVE_CPU=x86-64 > /tmp/sphwave-cmake-portable.log 2>&1 \
  || { cat /tmp/sphwave-cmake-portable.log; exit 1; }
cmake --build "$b" -j"$(nproc)" 2>&1 | grep -E 'warning|error|Error' || true
test -x "$b/sphwave" || { echo "ci_portable: build failed"; exit 1; }
(cd "$b" && ctest --output-on-failure -j2 -L quick -LE full)
cmake --install "$b" --prefix "$prefix" > /dev/null
out=$(mktemp -d /tmp/sphwave-installed.XXXXXX)
PATH="$prefix/bin:$PATH" mpirun -n 2 --oversubscribe sphwave -options_file "$prefix/share/sphwave/input/dambreak.opts" \
  -sph_dx 0.01 -sph_tfinal 0.05 -output_interval 0.025 -output_dir "$out" -quiet
grep -q '"pair_sums": "listed"' "$out/summary.json" || { echo "ci_portable: the x86-64 build did not run the scalar loop"; exit 1; }
test -f "$out/sphwave.xmf" && test -x "$prefix/share/sphwave/scripts/run.sh"
echo "ci_portable: x86-64 build passed the quick tests; installed tree in $prefix runs (scalar loop)"
