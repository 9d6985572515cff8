#!/usr/bin/env bash
# The browser test of `sccmix serve` (serve.test.mjs), as CTest runs it:
#   run.sh SCCMIX DATA_DIR OUTPUT_DIR
# Installs playwright-core from the npm registry into tests/browser/node_modules (npm ci,
# the versions of package-lock.json) when it is missing or older than the lock file, then
# drives Debian's Chromium. Without node or npm the test is skipped (exit 77), saying why.
set -euo pipefail
cd "$(dirname "$0")"
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  echo "SKIPPED: the browser test needs node and npm (scripts/setup.sh installs Debian's nodejs and npm)"
  exit 77
fi
if [[ ! -f node_modules/playwright-core/package.json || package-lock.json -nt node_modules/.package-lock.json ]]; then
  npm ci --no-audit --no-fund --loglevel=error
fi
exec node serve.test.mjs "$@"
