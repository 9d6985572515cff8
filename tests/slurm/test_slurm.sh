#!/usr/bin/env bash
# A table build on a real Slurm: a one-node cluster on localhost (munged, slurmctld and slurmd
# started here, on ports of their own, from a temporary directory), a three-task plan of coarse
# runs submitted with scripts/slurm/build-tables.sbatch and --wait, and the merged table
# compared with a serial build's, to the bit. The daemons this test started are stopped when
# it ends. Skipped (exit 77) where Slurm or munge is not installed or the user is not root.
# usage: test_slurm.sh SCCMIX SOURCE_DIR
set -euo pipefail
sccmix=$(realpath "$1")
src=$(realpath "$2")
for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null || { echo "skipped: $tool is not installed"; exit 77; }
done
[[ $(id -u) -eq 0 ]] || { echo "skipped: the daemons need root"; exit 77; }

tmp=$(mktemp -d /tmp/sccmix-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  sleep 0.5
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT

# munge: a key and a socket of this test's own
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge.key"
mkdir -p "$tmp/munge"
chmod 700 "$tmp/munge"
munged --force --foreground --socket="$tmp/munge/munge.socket" --key-file="$tmp/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" >"$tmp/munged.out" 2>&1 &
pids+=($!)

host=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/work"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=sccmixtest
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
sleep 0.5
slurmctld -D -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %T | grep -q idle || { echo "the node did not come up"; cat "$tmp"/*.log; exit 1; }

grid=(--tests slump --viscosities 6,8,10 --particles 2000 -q)
export SCCMIX_DATA_DIR="$src/data"
"$sccmix" tables plan slurm "${grid[@]}" --out "$tmp/plan.json" --db "$tmp/project.db"
# the serial build runs while the cluster works on the tasks
OMP_NUM_THREADS=1 "$sccmix" tables build slurm "${grid[@]}" --db "$tmp/serial.db" >/dev/null &
serial=$!
SCCMIX="$sccmix" OMP_NUM_THREADS=1 "$src/scripts/slurm/build-tables.sbatch" "$tmp/plan.json" \
  "$tmp/work" "$tmp/project.db" --wait --cpus-per-task=1
wait "$serial"
"$sccmix" tables show slurm --db "$tmp/project.db" >"$tmp/merged.json"
"$sccmix" tables show slurm --db "$tmp/serial.db" >"$tmp/serial.json"
python3 - "$tmp/merged.json" "$tmp/serial.json" <<'PY'
import json, sys
merged, serial = (json.load(open(p)) for p in sys.argv[1:3])
for column in ("plastic_viscosity_pa_s", "t500_s", "density_kg_m3", "yield_stress_pa"):
    if merged[column] != serial[column]:
        sys.exit(f"column {column} differs: merged {merged[column]}, serial {serial[column]}")
if len(merged["provenance"]["runs"]) != 3:
    sys.exit("the merged table does not have the plan's 3 runs")
print("the merged table of 3 Slurm tasks equals the serial build's:", merged["t500_s"])
PY
