#!/usr/bin/env bash
# Quick start, command 1: set up, build, and run the main job on the embedded data.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
./build/app/sccmix viscosity mix4
