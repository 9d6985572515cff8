#!/usr/bin/env bash
#SBATCH --job-name=sccmix-tables
#SBATCH --cpus-per-task=2
#SBATCH --output=sccmix-tables-%A_%a.out
# A correlation-table build on a Slurm cluster: one array task per run of a plan, then a merge.
#
#   sccmix tables plan NAME [grid options] --out plan.json
#   scripts/slurm/build-tables.sbatch plan.json WORKDIR PROJECT_DB [sbatch options...]
#
# Run on a login node, it submits itself twice: as a job array of one task per run of the
# plan (`sccmix tables run plan.json --task $SLURM_ARRAY_TASK_ID`), and as the merge job
# (`sccmix tables merge NAME WORKDIR/run-*.db --db PROJECT_DB`), which starts when every task
# has ended well (--dependency=afterok). Extra arguments go to both sbatch calls (e.g. --wait,
# --partition=P; --wait waits for the merge job). WORKDIR must be on a file system every node sees.
#
# SQLite in WAL mode is not safe over a network file system: each task writes its database on
# the node's local disk ($SLURM_TMPDIR, else $TMPDIR, else /tmp) and copies it into WORKDIR
# once the run is stored and the database closed; only the merge job writes PROJECT_DB.
# SCCMIX names the executable (default: sccmix on the PATH); OMP_NUM_THREADS follows
# --cpus-per-task.
set -euo pipefail

sccmix=${SCCMIX:-sccmix}

if [[ "${SCCMIX_TABLES_ROLE:-}" == task ]]; then
  task=${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}
  export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
  local_dir=$(mktemp -d "${SLURM_TMPDIR:-${TMPDIR:-/tmp}}/sccmix-tables.XXXXXX")
  trap 'rm -rf "$local_dir"' EXIT
  "$sccmix" tables run "$SCCMIX_TABLES_PLAN" --task "$task" --db "$local_dir/run.db" -q
  cp "$local_dir/run.db" "$SCCMIX_TABLES_WORKDIR/run-$task.db.part"
  mv "$SCCMIX_TABLES_WORKDIR/run-$task.db.part" "$SCCMIX_TABLES_WORKDIR/run-$task.db"
  exit 0
fi
if [[ "${SCCMIX_TABLES_ROLE:-}" == merge ]]; then
  exec "$sccmix" tables merge "$SCCMIX_TABLES_NAME" "$SCCMIX_TABLES_WORKDIR"/run-*.db \
    --db "$SCCMIX_TABLES_DB"
fi

if (($# < 3)); then
  echo "usage: $0 PLAN WORKDIR PROJECT_DB [sbatch options...]" >&2
  exit 2
fi
plan=$(realpath "$1")
workdir=$(realpath -m "$2")
db=$(realpath -m "$3")
shift 3
mkdir -p "$workdir"
# the plan is sccmix's own JSON (tables plan): one "task" entry per run, and the table's name
tasks=$(grep -c '"task":' "$plan")
name=$(sed -n 's/^    "name": "\(.*\)",\{0,1\}$/\1/p' "$plan" | head -n 1)
if ((tasks == 0)) || [[ -z "$name" ]]; then
  echo "$plan: not a plan of sccmix tables plan" >&2
  exit 2
fi
self=$(realpath "$0")
# --wait waits for the merge, which waits for the tasks
array_args=()
for a in "$@"; do [[ "$a" == --wait || "$a" == -W ]] || array_args+=("$a"); done
common=(--chdir="$workdir" --export=ALL,SCCMIX="$sccmix",SCCMIX_TABLES_PLAN="$plan",SCCMIX_TABLES_WORKDIR="$workdir",SCCMIX_TABLES_NAME="$name",SCCMIX_TABLES_DB="$db")
array=$(SCCMIX_TABLES_ROLE=task sbatch --parsable --array="0-$((tasks - 1))" "${common[@]}" \
  ${array_args[@]+"${array_args[@]}"} "$self" | tail -n 1)
array=${array%%;*}
echo "submitted $tasks tasks of table $name as job $array"
SCCMIX_TABLES_ROLE=merge sbatch --parsable --dependency="afterok:$array" \
  --job-name=sccmix-tables-merge "${common[@]}" "$@" "$self" | tail -n 1
