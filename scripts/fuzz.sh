#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (docs/fuzzing.md) with clang in
# build-fuzz/ and runs each for SECONDS (default 60) on a seed corpus copied
# from data/ into a temporary directory. Prints, per target, the executions
# per second, the total executions and the coverage; fails (exit 1) when a
# target crashes, times out or runs out of memory, naming the input that did
# it (kept in build-fuzz/fuzz-artifacts/).
#
#   scripts/fuzz.sh [--keep-going] [SECONDS]
#
# --keep-going: fuzz the whole time past crashes (libFuzzer's fork mode) and
# list every distinct finding at the end, with one input for each, instead of
# stopping at the first.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { echo "usage: scripts/fuzz.sh [--keep-going] [SECONDS]"; }
keep_going=0
seconds=60
for arg in "$@"; do
  case $arg in
    --keep-going) keep_going=1 ;;
    -h | --help) usage; exit 0 ;;
    '' | *[!0-9]*) usage >&2; exit 2 ;;
    *) seconds=$arg ;;
  esac
done

# clang, its fuzzer and sanitizer runtimes, the OpenMP runtime that the
# project's configure step asks clang for, and llvm-symbolizer for the stacks.
# The project's own libraries come from scripts/setup.sh.
packages=(clang libclang-rt-14-dev libomp-dev llvm-14)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "sccmix fuzz: installing ${missing[*]}"
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi

build=build-fuzz
t0=$(date +%s)
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER="$(command -v clang++)" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCCMIX_BUILD_FUZZERS=ON \
  -DSCCMIX_BUILD_TESTS=OFF -DSCCMIX_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target fuzz_recipe fuzz_table
t1=$(date +%s)
echo "sccmix fuzz: configure and build took $((t1 - t0)) s"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts="$build/fuzz-artifacts"
rm -rf "$artifacts"
mkdir -p "$artifacts"
[[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]] && export PATH="/usr/lib/llvm-14/bin:$PATH"

failures=()

declare -A pids=()

# launch TARGET SEED... : starts fuzzing TARGET for $seconds on a copy of the seeds, in the
# background (the targets run side by side, one per core).
launch() {
  local target=$1
  shift
  local corpus="$work/$target" out="$artifacts/$target" log="$artifacts/$target.log"
  mkdir -p "$corpus" "$out"
  cp "$@" "$corpus/"
  local args=(-max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048
              -dict=tests/fuzz/json.dict -artifact_prefix="$out/" -print_final_stats=1)
  ((keep_going)) && args+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  echo "sccmix fuzz: $target for ${seconds} s on $# seeds (log: $log)"
  "$build/tests/fuzz/$target" "${args[@]}" "$corpus" >"$log" 2>&1 &
  pids[$target]=$!
}

# report TARGET : waits for TARGET and reports its figures and findings.
report() {
  local target=$1
  local out="$artifacts/$target" log="$artifacts/$target.log"
  local rc=0
  wait "${pids[$target]}" || rc=$?

  # The last status line has the coverage. The executions come from the
  # final statistics; in fork mode, whose statistics are per job, from the
  # last status line (executions so far and time so far).
  local status execs="" rate=""
  status=$(grep -E '^#[0-9]+:?[[:space:]].*cov: ' "$log" | tail -n 1 || true)
  if ((keep_going)); then
    execs=$(sed -nE 's/^#([0-9]+).*/\1/p' <<<"$status")
    local elapsed
    elapsed=$(sed -nE 's/.* time: ([0-9]+)s.*/\1/p' <<<"$status")
    [[ -n $execs && ${elapsed:-0} -gt 0 ]] && rate=$((execs / elapsed))
  else
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  fi
  local cov ft
  cov=$(sed -nE 's/.*cov: ([0-9]+).*/\1/p' <<<"$status")
  ft=$(sed -nE 's/.*ft: ([0-9]+).*/\1/p' <<<"$status")
  echo "sccmix fuzz: $target: ${execs:-?} executions, ${rate:-?} exec/s, cov: ${cov:-?} ft: ${ft:-?}"

  local found
  mapfile -t found < <(find "$out" -type f \( -name 'crash-*' -o -name 'timeout-*' \
                         -o -name 'oom-*' -o -name 'leak-*' \) | sort)
  if ((rc != 0 && ${#found[@]} == 0)); then
    tail -n 20 "$log"
    failures+=("$target: exit code $rc and no input written, see $log")
  elif ((${#found[@]})); then
    # One line per distinct finding (what and where), with one input that
    # shows it; fork mode writes an input for every crashing job.
    local f key
    local -A count=() example=()
    for f in "${found[@]}"; do
      key=$(why "$target" "$f")
      count[$key]=$((${count[$key]:-0} + 1))
      [[ -n ${example[$key]:-} ]] || example[$key]=$f
    done
    echo "sccmix fuzz: $target: FAILED: ${#found[@]} input(s) in $out, ${#count[@]} distinct:"
    for key in "${!count[@]}"; do
      echo "  ${count[$key]} x $key"
      echo "      input: ${example[$key]}"
      failures+=("$target: ${example[$key]}  ($key)")
    done
  fi
}

# why TARGET INPUT : reruns one input and says what went wrong (the message
# without the input's own text) and where in sccmix (the first frame in app/,
# core/ or tests/fuzz/).
why() {
  local out reason where
  out=$("$build/tests/fuzz/$1" -timeout=10 -rss_limit_mb=2048 "$2" 2>&1 || true)
  reason=$(grep -m 1 -E 'what\(\):|runtime error:|ERROR: (AddressSanitizer|LeakSanitizer)|fuzz_[a-z]+ finding:|ERROR: libFuzzer: (timeout|out-of-memory)' <<<"$out" || true)
  where=$(grep -E '^ +#[0-9]+ .* /[^ ]*/(app|core|tests/fuzz)/[^ ]+:[0-9]+' <<<"$out" | head -n 1 |
            sed -E 's/.* ([^ ]+:[0-9]+(:[0-9]+)?)$/\1/' || true)
  reason=$(sed -E -e 's/^ *(what\(\): *)?//' -e "s/ *'[^']*'//g" -e 's/^==[0-9]+== ?//' <<<"$reason")
  where=${where#"$PWD/"}
  echo "${reason:-(no reason printed)} at ${where:-(no sccmix frame)}"
}

shopt -s nullglob
launch fuzz_recipe data/mixes/*.json
launch fuzz_table data/tables/*.json
report fuzz_recipe
report fuzz_table
t2=$(date +%s)
echo "sccmix fuzz: fuzzing took $((t2 - t1)) s, $((t2 - t0)) s in all"

if ((${#failures[@]})); then
  echo "sccmix fuzz: FAILED; reproduce with $build/tests/fuzz/TARGET INPUT:"
  printf '  %s\n' "${failures[@]}"
  exit 1
fi
echo "sccmix fuzz: no crash in ${seconds} s per target"
