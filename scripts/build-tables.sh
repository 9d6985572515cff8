#!/usr/bin/env bash
# Builds the engine's correlation tables that sccmix ships in data/tables/ and writes them
# there (docs/tables.md, "The engine's default tables"):
#
#   engine_mix4    Mix 4's family (its density, the engine's yield stress): 5 plastic
#                  viscosities 6-14 Pa s, the slump flow to t500 and the L-box (3 bars) to
#                  the level-off, at the scenes' default resolution
#   engine_grid    the slump flow's t500 over plastic viscosity 3, 6, 10, 14, 20 Pa s x density
#                  2250, 2400, 2550 kg/m3 x yield stress 5, 20, 50 Pa, default resolution
#   engine_coarse  a small coarse table (3000 particles, slump and L-box) that CI rebuilds from scratch and
#                  compares with the stored one (--check-coarse)
#
# Usage:
#   scripts/build-tables.sh [--db PATH] [--jobs N] [--only NAME]   build and write data/tables/
#   scripts/build-tables.sh --check-coarse                         rebuild engine_coarse in a
#                                                                  fresh database; exit 1 if it
#                                                                  differs from the stored one
#
# The runs are stored in the database (default build/tables.db) under keys of their inputs: a
# build that is stopped goes on where it stopped, and one that is complete runs nothing.
# SCCMIX names the executable (default build/app/sccmix).
set -euo pipefail
cd "$(dirname "$0")/.."

sccmix=${SCCMIX:-build/app/sccmix}
db=build/tables.db
jobs=2
only=""
check=0
while (($#)); do
  case "$1" in
    --db) db=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --check-coarse) check=1; shift ;;
    *) echo "build-tables.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

# name, then the tables build options: the one list both the build and the check read
declare -A table_options=(
  [engine_mix4]="--family mix4 --tests slump,lbox --bars 3 --viscosities 6:14:2"
  [engine_grid]="--tests slump --viscosities 3,6,10,14,20 --densities 2250,2400,2550 --yield-stress-pa 5,20,50"
  [engine_coarse]="--family mix4 --tests slump,lbox --bars 3 --viscosities 6,10 --particles 3000"
)

build_one() {  # name db [options]
  local name=$1 d=$2
  shift 2
  # shellcheck disable=SC2086  # the options are words
  "$sccmix" --db "$d" tables build "$name" ${table_options[$name]} --jobs "$jobs" "$@"
}

if ((check)); then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  build_one engine_coarse "$tmp/check.db" -q >/dev/null
  "$sccmix" --db "$tmp/check.db" tables export engine_coarse --out "$tmp/engine_coarse.json"
  python3 - data/tables/engine_coarse.json "$tmp/engine_coarse.json" <<'EOF'
import json, sys
stored, rebuilt = (json.load(open(p)) for p in sys.argv[1:3])
columns = ["density_kg_m3", "yield_stress_pa", "plastic_viscosity_pa_s", "t500_s",
           "lbox_t200_s", "lbox_t400_s", "lbox_level_off_s"]
diff = [c for c in columns if stored.get(c) != rebuilt.get(c)]
keys = lambda t: [r["key"] for r in t["provenance"]["runs"]]
if keys(stored) != keys(rebuilt):
    diff.append("run keys (engine version or inputs)")
for c in diff:
    print(f"engine_coarse: {c}: stored {stored.get(c)}, rebuilt {rebuilt.get(c)}")
print("engine_coarse: the rebuilt table " + ("differs from" if diff else "equals") +
      " data/tables/engine_coarse.json")
sys.exit(1 if diff else 0)
EOF
  exit
fi

mkdir -p "$(dirname "$db")"
for name in engine_mix4 engine_grid engine_coarse; do
  [[ -n "$only" && "$only" != "$name" ]] && continue
  build_one "$name" "$db"
  "$sccmix" --db "$db" tables export "$name" --out "data/tables/$name.json"
  echo "wrote data/tables/$name.json"
done
