#!/usr/bin/env bash
# Quick start, command 1: set up, build, and run the main job on the embedded
# data: the typical-mix tables of the five strength grades (design search,
# flow times predicted by the surrogate of the engine's shipped correlation
# tables, with their sd; EN 206 classes). The project database is ./sccmix.db unless $SCCMIX_DB says otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
./build/app/sccmix mix-table --grades 35,45,60,80,100
