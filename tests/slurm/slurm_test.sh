#!/usr/bin/env bash
# slurm_test: tools/slurm-shards on a real Slurm. Starts a single-node
# cluster (munged, slurmctld, slurmd: Debian's slurm-wlm and munge, run as
# root, configured in a temporary directory, stopped on exit, failure
# included) and checks, byte for byte against one machine:
#   1. compare as a 3-task job array plus the dependent merge job;
#   2. calibrate the same way;
#   3. a compare shard requeued mid-run (scontrol requeue) resumes from its
#      .partial journal, and the merged result is still identical.
# Skips (exit 77, one line saying why) when not root or the daemons cannot
# start here; fails (exit 1) when Slurm runs and a result differs, and also
# on any skip under COURIER_REQUIRE_ALL=1 (tools/test, CI: no skip passes).
#
#   tests/slurm/slurm_test.sh COURIER_BINARY
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
courier=$(realpath "$1")
skip() {
  if [[ ${COURIER_REQUIRE_ALL:-} == 1 ]]; then
    echo "slurm_test: FAILED: $* (COURIER_REQUIRE_ALL=1: a skip does not pass)" >&2
    exit 1
  fi
  echo "slurm_test: SKIPPED: $*"
  exit 77
}
fail() { echo "slurm_test: FAILED: $*" >&2; exit 1; }

[[ $(id -u) -eq 0 ]] || skip "needs root to run slurmctld and slurmd"
for d in munged slurmctld slurmd sbatch scontrol squeue sinfo; do
  command -v "$d" > /dev/null || skip "$d not found (apt-get install slurm-wlm munge)"
done

tmp=$(mktemp -d /tmp/courier-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
cleanup() {
  local status=$?
  if [[ -n ${SLURM_CONF:-} ]]; then
    # Our jobs first (their steps outlive a slurmd stopped under them), then the daemons.
    scancel --quiet --user root 2> /dev/null || true
    for _ in $(seq 20); do
      squeue -h -o %i 2> /dev/null | grep -q . || break
      sleep 0.5
    done
  fi
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for _ in $(seq 10); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2> /dev/null && alive=1; done
    ((alive)) || break
    sleep 0.5
  done
  for pid in "${pids[@]}"; do kill -9 "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2> /dev/null || true; done
  if ((status != 0)); then
    for log in "$tmp"/*.log "$tmp"/work*/*.log; do
      [[ -f $log ]] && { echo "--- $log" >&2; tail -n 20 "$log" >&2; }
    done
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT

# munge with its own key and socket.
mkdir -p "$tmp/munge"
chmod 711 "$tmp/munge"
head -c 1024 /dev/urandom > "$tmp/munge/munge.key"
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --force --foreground --socket="$socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/munged.log" > "$tmp/munged.out" 2>&1 &
pids+=($!)

port=$((20000 + RANDOM % 20000))
host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF=$tmp/slurm.conf
cat > "$SLURM_CONF" << CONF
ClusterName=courier-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
# cred_expire also delays a requeued job's restart (default 120 s): keep it short.
AuthInfo=socket=$socket,cred_expire=10
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SchedulerType=sched/builtin
MinJobAge=3600
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -D -i > "$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D > "$tmp/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 60); do
  state=$(sinfo -h -N -o %t 2> /dev/null | head -n 1 || true)
  [[ $state == idle* ]] && break
  sleep 0.5
done
[[ ${state:-} == idle* ]] || skip "the single-node Slurm did not come up here (node state '${state:-none}')"
echo "slurm_test: single-node Slurm up ($host, $cpus CPUs, port $port)"

# Waits until no job of ours is pending or running; fails on any that did not complete.
wait_jobs() {
  local deadline=$((SECONDS + $1))
  while squeue -h -o %i | grep -q .; do
    ((SECONDS < deadline)) || fail "jobs still queued after $1 s: $(squeue -h -o '%i %T %r')"
    sleep 0.5
  done
  local bad
  bad=$(scontrol show job 2> /dev/null | grep -o 'JobState=[A-Z_]*' | grep -v COMPLETED || true)
  [[ -z $bad ]] || fail "a job did not complete: $bad"
}

# 1. compare: 3 shards + merge against one machine.
compare=(compare --trials 12 --seed 3 --schedulers none,pr1,pr2 --threads 1)
"$courier" "${compare[@]}" --no-progress --csv "$tmp/compare-single.csv" > /dev/null
"$root/tools/slurm-shards" 3 "$tmp/work-compare" -- "$courier" "${compare[@]}" \
  --csv "$tmp/compare-merged.csv"
wait_jobs 300
cmp "$tmp/compare-single.csv" "$tmp/compare-merged.csv" || fail "compare: merged CSV differs"
echo "slurm_test: compare as 3 Slurm shards + merge: identical to one machine"

# 2. calibrate.
calibrate=(calibrate --legs 48 --tour-trials 4 --min-locations 4 --max-locations 8 --threads 1)
"$courier" "${calibrate[@]}" --no-progress --out "$tmp/profile-single.yaml" > /dev/null
"$root/tools/slurm-shards" 3 "$tmp/work-calibrate" -- "$courier" "${calibrate[@]}" \
  --out "$tmp/profile-merged.yaml"
wait_jobs 300
cmp "$tmp/profile-single.yaml" "$tmp/profile-merged.yaml" || fail "calibrate: merged profile differs"
echo "slurm_test: calibrate as 3 Slurm shards + merge: identical to one machine"

# 3. A shard requeued mid-run resumes from its journal.
long=(compare --trials 3000 --seed 11 --schedulers none,plan-first,pr1,pr2 --threads 1)
"$courier" "${long[@]}" --no-progress --csv "$tmp/long-single.csv" > /dev/null
work=$tmp/work-requeue
"$root/tools/slurm-shards" 2 "$work" -- "$courier" "${long[@]}" --csv "$tmp/long-merged.csv" \
  > "$tmp/submit.out"
array=$(grep -o 'shards as job [0-9]*' "$tmp/submit.out" | grep -o '[0-9]*$')
journal=$work/shard-1.partial
# Wait for the first shard to have journaled some trials, then requeue it.
for _ in $(seq 600); do
  kept=$( (grep -c $'^[0-9]*\t' "$journal" 2> /dev/null) || true)
  [[ ${kept:-0} -ge 20 ]] && break
  sleep 0.05
done
[[ ${kept:-0} -ge 20 ]] || fail "shard 1 journaled no trials to requeue in the middle of"
# Its complete lines (a last line being written is not kept on resume).
cp "$journal" "$tmp/journal-partial"
lines=$(wc -l < "$tmp/journal-partial")
head -n "$lines" "$tmp/journal-partial" > "$tmp/journal-before"
scontrol requeue "${array}_1"
echo "slurm_test: requeued shard 1 (job ${array}_1) with $kept trials journaled"
# It resumes: started again, its journal begins with what it had kept.
resumed=0
deadline=$((SECONDS + 300))
while ((SECONDS < deadline)); do
  if [[ -f $journal ]] && [[ $(squeue -h -j "${array}_1" -o %T 2> /dev/null) == RUNNING ]]; then
    if [[ $(head -n "$lines" "$journal" | sha256sum) == $(sha256sum < "$tmp/journal-before") ]]; then
      resumed=1
      break
    fi
  fi
  sleep 0.1
done
((resumed)) || fail "the requeued shard did not resume from its journal"
wait_jobs 600
[[ ! -e $journal ]] || fail "the journal was left behind after the shard finished"
cmp "$tmp/long-single.csv" "$tmp/long-merged.csv" || fail "requeued compare: merged CSV differs"
echo "slurm_test: a shard requeued mid-run resumed from its journal; merged CSV identical"
echo "slurm_test: 3 passed, 0 failed"
