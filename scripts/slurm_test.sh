#!/usr/bin/env bash
# Integration test of the Slurm path on one machine (needs root): installs Debian's slurm-wlm
# and munge if missing, starts a single-node cluster on localhost (munged, slurmctld, slurmd;
# no cgroups), submits a small suite as a 3-task job array with `seekbench slurm`, waits,
# merges, and compares every stored row (wall-clock aside) with the same suite run locally.
# Then it stops the daemons. Usage: bash scripts/slurm_test.sh [build/eval/seekbench]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seekbench=$(realpath "${1:-build/eval/seekbench}")
models=$(realpath build/eval/test_recognizer.yml.gz)
[ -x "$seekbench" ] || { echo "slurm_test: no $seekbench; build first (scripts/setup.sh)"; exit 2; }
[ -f "$models" ] || { echo "slurm_test: no $models; run the tests once (scripts/test.sh)"; exit 2; }
[ "$(id -u)" = 0 ] || { echo "slurm_test: needs root (it starts slurmctld, slurmd and munged)"; exit 2; }

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -q slurm-wlm munge >/dev/null || { apt-get update -q && apt-get install -y -q slurm-wlm munge >/dev/null; }
fi

work=$(mktemp -d /tmp/seekbench_slurm.XXXXXX)
chmod 755 "$work"  # munged (user munge) must reach its key and socket
pids=()
passed=0
cleanup() {
  scancel --user=root >/dev/null 2>&1 || true
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  [ "$passed" = 1 ] && rm -rf "$work"
  return 0
}
trap cleanup EXIT

# munge: a key owned by munge, mode 400; munged as user munge.
mkdir -p "$work/munge" /run/munge /var/log/munge /var/lib/munge
chown munge:munge "$work/munge" /run/munge /var/log/munge /var/lib/munge
dd if=/dev/urandom bs=1 count=1024 of="$work/munge/munge.key" 2>/dev/null
chown munge:munge "$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
runuser -u munge -- munged --foreground --key-file="$work/munge/munge.key" \
  --socket="$socket" --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/seed" \
  --log-file="$work/munge/munged.log" >"$work/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done

host=$(hostname -s)
cpus=$(nproc)
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 1024 ))
mkdir -p "$work/state" "$work/spool"
cat >"$work/slurm.conf" <<CONF
ClusterName=seekbench
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SlurmUser=root
SlurmdUser=root
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do sinfo -h -o %T 2>/dev/null | grep -q idle && break; sleep 0.2; done
sinfo -h -o %T | grep -q idle || { echo "slurm_test: the node did not come up"; tail "$work"/*.log; exit 1; }

# The suite: 2 sweep points x 2 policies x 2 seeds, one query an episode.
cat >"$work/small.yaml" <<YAML
name: small
robot: {camera: {width: 320, height: 240}}
queries: {count: 1}
YAML
cat >"$work/suite.yaml" <<YAML
suite: slurm_small
scenarios: [small.yaml]
seeds: 0..1
policies: [tsp, random]
sweep:
  scene.objects_per_table: [1, 2]
YAML
cd "$work"
submit=$("$seekbench" slurm suite.yaml --array 3 --cpus-per-task 1 --partition local \
  --models "$models" --out "$work/cluster" --no-pictures)
echo "slurm_test: $submit"
jid=$(sbatch --parsable "$work/cluster/slurm/array.sbatch")
merge=$(sbatch --parsable --dependency=afterok:"$jid" "$work/cluster/slurm/merge.sbatch")
for _ in $(seq 600); do
  squeue -h -j "$jid,$merge" 2>/dev/null | grep -q . || break
  sleep 1
done
[ -f "$work/cluster/merged/results.sqlite" ] || { echo "slurm_test: no merged store"; cat "$work"/cluster/slurm/*.log; exit 1; }
"$seekbench" suite run suite.yaml --models "$models" --out "$work/local" --no-pictures >/dev/null 2>&1
rows() { "$seekbench" export "$1" --format jsonl | sed -E 's/"wall_time_s":[^,]+,//' | sort; }
if diff <(rows "$work/local") <(rows "$work/cluster/merged") >"$work/diff.txt"; then
  echo "slurm_test: PASS: $(rows "$work/local" | wc -l) rows from a 3-task array equal the local run"
  passed=1
else
  echo "slurm_test: FAIL: the merged array's rows differ from the local run (see $work/diff.txt)"
  exit 1
fi
