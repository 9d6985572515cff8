#!/usr/bin/env bash
# Fails (exit 1, naming the files) when a tracked C++ file differs from what
# clang-format makes of it with the repository's .clang-format.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.h' '*.cpp')
clang-format --dry-run --Werror "${files[@]}"
echo "sccmix format check: ${#files[@]} files follow .clang-format"
