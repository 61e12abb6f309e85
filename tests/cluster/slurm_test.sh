#!/usr/bin/env bash
# docs/cluster.md's Slurm job array, run under Slurm: a one-node cluster on this machine
# (munged, slurmctld and slurmd on loopback, every file in a folder of its own), the two batch
# scripts taken from the doc as they are written there (the grid made small), submitted with the
# doc's commands for 3 shards, waited for, and the merged records compared with a local run's.
# Exits 77 (skipped) only when Slurm or MUNGE is missing and cannot be installed.
# Usage: tests/cluster/slurm_test.sh I2A_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail

i2a=$(realpath "$1")
source_dir=$(realpath "$2")
work=$3
doc=$source_dir/docs/cluster.md
# the doc's grid, and the small one this test runs instead
doc_grid='--tasks six --levels L1,L2,L3 --episodes 100'
test_grid='--tasks visual_manipulation,rotate --levels L1,L2 --episodes 4'
shards=3

skip() {
  echo "SKIPPED: $*"
  exit 77
}

# Slurm and MUNGE, installed if they are missing (as scripts/install-deps.sh would)
need=(slurmctld slurmd sbatch squeue scontrol munged)
missing() { for c in "${need[@]}"; do command -v "$c" >/dev/null || return 0; done; return 1; }
if missing; then
  if [ "$(id -u)" -ne 0 ]; then skip "slurm-wlm and munge are not installed and this is not root"; fi
  if ! { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y \
         --no-install-recommends slurm-wlm munge; } >"$work.apt.log" 2>&1; then
    skip "slurm-wlm and munge cannot be installed (see $work.apt.log)"
  fi
  missing && skip "slurm-wlm and munge installed, but their commands are not on PATH"
fi
if [ "$(id -u)" -ne 0 ]; then
  skip "a one-node Slurm cluster here runs its daemons as root (slurmd starts jobs as any user)"
fi

rm -rf "$work"
mkdir -p "$work"/{munge,state,spool,logs,run}
chmod 711 "$work" "$work/munge"
work=$(realpath "$work")
pids=()
stop_daemons() {
  # jobs still running are cancelled first, so that no job step outlives its slurmd
  if [ -n "${SLURM_CONF:-}" ] && [ ${#pids[@]} -ge 2 ]; then
    scancel --quiet --user=root 2>/dev/null || true
  fi
  for ((k = ${#pids[@]} - 1; k >= 0; k--)); do kill "${pids[k]}" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop_daemons EXIT

# two free ports on loopback, for slurmctld and slurmd
read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')

# MUNGE with a key and socket of its own
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munge_socket=$work/munge/munge.socket.2
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$munge_socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/logs/munged.log" \
  --seed-file="$work/munge/munged.seed" 2>>"$work/logs/munged.log" &
pids+=($!)

node=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=i2a-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/logs/slurmctld.log
SlurmdLogFile=$work/logs/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

for _ in $(seq 50); do [ -S "$munge_socket" ] && break; sleep 0.1; done
[ -S "$munge_socket" ] || { cat "$work/logs/munged.log" >&2; echo "FAIL: munged did not start" >&2; exit 1; }
slurmctld -D -i -f "$SLURM_CONF" >"$work/logs/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" >"$work/logs/slurmd.out" 2>&1 &
pids+=($!)

show_logs() {
  for f in "$work"/logs/*; do echo "== $f" >&2; tail -n 30 "$f" >&2; done
}
fail() {
  echo "FAIL: $*" >&2
  show_logs
  exit 1
}

# the node is up when slurmctld reports it idle
for _ in $(seq 150); do
  state=$(sinfo -h -n "$node" -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "the node did not come up (state '$state')"

# the doc's two scripts, word for word but for the grid
extract() {  # the code block that follows the line starting with `NAME`
  awk -v name="\`$1\`" 'index($0, name) == 1 { found = 1; next }
       found && /^```/ { if (inside) exit; inside = 1; next }
       inside { print }' "$doc"
}
cd "$work"
extract bench.sbatch >bench.sbatch
extract merge.sbatch >merge.sbatch
grep -q -- "$doc_grid" bench.sbatch || fail "docs/cluster.md's bench.sbatch does not run '$doc_grid'"
sed -i "s/$doc_grid/$test_grid/" bench.sbatch
grep -q '^#SBATCH --array=' bench.sbatch || fail "docs/cluster.md's bench.sbatch has no --array"
mkdir -p build
ln -s "$i2a" build/i2a

# the doc's submission, with the array's size given on the command line as the doc says
started=$(date +%s.%N)
mkdir -p results/run-1/logs
jobid=$(sbatch --parsable --array=0-$((shards - 1)) bench.sbatch)
merge_id=$(sbatch --parsable --dependency=afterok:$jobid merge.sbatch)

job_state() { scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -1 | cut -d= -f2; }
for _ in $(seq 450); do
  state=$(job_state "$merge_id")
  case "$state" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) break ;; esac
  sleep 0.2
done
finished=$(date +%s.%N)
[ "$state" = COMPLETED ] || {
  for f in results/run-1/logs/*; do echo "== $f" >&2; cat "$f" >&2; done
  fail "the merge job ended as '$state'"
}
for i in $(seq 0 $((shards - 1))); do
  [ "$(job_state "${jobid}_$i")" = COMPLETED ] || fail "array task $i did not complete"
done

# the same grid run here, in one go
read -r -a grid <<<"$test_grid"
"$i2a" bench "${grid[@]}" --jobs 2 --out local >local.log 2>&1 || fail "the local run failed"

/usr/bin/python3 - results/run-1/merged/results.jsonl local/results.jsonl <<'EOF' || fail "the records differ"
import json, sys

def records(path):
    out = {}
    for line in open(path):
        r = json.loads(line)
        r.pop("timings_ms", None)
        for t in r.get("tries", []):
            t.pop("ms", None)
        key = (r["task"], r["level"], r["seed"])
        assert key not in out, f"{path}: {key} twice"
        out[key] = r
    return out

merged, local = records(sys.argv[1]), records(sys.argv[2])
if merged != local:
    for k in sorted(set(merged) | set(local)):
        if merged.get(k) != local.get(k):
            print("differs:", k, file=sys.stderr)
    sys.exit(1)
print(f"{len(merged)} records, the same as the local run's")
EOF
grep -q "merged .* episodes from $shards folders" results/run-1/logs/merge.log ||
  fail "the merge log does not say it merged $shards folders"
awk -v a="$started" -v b="$finished" -v n="$shards" \
  'BEGIN { printf "slurm: %d array tasks and the merge ran in %.1f s\n", n, b - a }'
