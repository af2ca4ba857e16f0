#!/usr/bin/env bash
# Sets up (packages + build) and runs the test suite with ctest.
#   scripts/test.sh            the default suite: every unit test and every physics check that fits in 10 minutes
#                              on 2 cores (the tests labelled "full" are left out)
#   scripts/test.sh --full     the whole suite: also the long validations and the cluster job chains (label "full")
# Other arguments go to ctest, e.g. scripts/test.sh -L quick   or   scripts/test.sh --full -L validation
set -euo pipefail
cd "$(dirname "$0")/.."
full=0
args=()
for a in "$@"; do
  if [ "$a" = "--full" ]; then full=1; else args+=("$a"); fi
done
scripts/setup.sh
cd build
if [ "$full" = 1 ]; then
  exec ctest --output-on-failure -j2 ${args[@]+"${args[@]}"}
fi
exec ctest --output-on-failure -j2 -LE full ${args[@]+"${args[@]}"}
