#!/usr/bin/env bash
# Sets up (packages + build) and runs the whole test suite with ctest. Extra arguments go to ctest,
# e.g. scripts/test.sh -L quick   or   scripts/test.sh -L validation
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd build
exec ctest --output-on-failure -j2 "$@"
