#!/usr/bin/env bash
# Installs the Debian packages sccmix needs (only those missing), then
# configures and builds a Release tree in build/. chromium and libxml2-utils
# (xmllint) are for the test suite's report test, which renders `sccmix report`
# output in headless Chromium and checks that it is well-formed; libcpp-httplib-dev
# is the HTTP server of `sccmix serve`; nodejs and npm (only where node is missing)
# run its browser test (tests/browser); slurm-wlm and munge are for the test that builds
# a table on a one-node Slurm cluster (tests/slurm/test_slurm.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libeigen3-dev libnlopt-cxx-dev nlohmann-json3-dev
          libcli11-dev libsqlite3-dev libgtest-dev libbenchmark-dev clang-format python3
          chromium libxml2-utils libcpp-httplib-dev pkg-config slurm-wlm munge)
command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "sccmix setup: installing ${missing[*]}"
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
