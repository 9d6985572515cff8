#!/usr/bin/env bash
# Quick start, command 2: set up, build, and run the whole test suite: the
# format check, CTest, the fuzz targets for 10 s each (docs/fuzzing.md),
# and the quick validation check (the coarse figures of docs/validation.md
# must be what the code computes).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/check-format.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
scripts/fuzz.sh 10
scripts/validate.sh --quick --check
