#!/usr/bin/env bash
# Runs a command and reports the peak memory of every process it starts, two ways:
# - cgroup: the peak of a memory cgroup made for the command (v2 memory.peak, or v1
#   memory.max_usage_in_bytes), so pages that processes share (libraries, what a forked worker
#   shares with its parent) count once;
# - pss: the peak over time of the processes' proportional set sizes added up (each shared page
#   split among the processes that map it), sampled every 20 ms;
# - sum: the sum over the command's processes of each one's peak resident set (VmHWM), which
#   counts shared pages once per process.
# Prints `peak_mb cgroup=N pss=N sum=N processes=N` on stderr after the command's own output.
# Needs root for the cgroup (without it, cgroup=n/a).
# Usage: scripts/peak_memory.sh COMMAND [ARGS...]
set -uo pipefail

# the cgroup is made inside the one this script runs in, so that whatever accounts for that one
# still counts the command
group=""
v2=$(awk -F: '$1 == "0" { print $3 }' /proc/self/cgroup)
v1=$(awk -F: '$2 ~ /(^|,)memory(,|$)/ { print $3 }' /proc/self/cgroup)
for parent in "/sys/fs/cgroup/memory$v1" "/sys/fs/cgroup$v2"; do
  if [ -w "$parent" ] && { [ -e "$parent/memory.max_usage_in_bytes" ] || [ -e "$parent/memory.peak" ] ||
                            [ -e "$parent/memory.current" ]; }; then
    group=$parent/i2a-peak-$$
    mkdir "$group" 2>/dev/null || group=""
    break
  fi
done

# the command starts inside the cgroup (a subshell joins it, then execs the command)
(
  [ -n "$group" ] && echo $BASHPID >"$group/cgroup.procs"
  exec "$@"
) &
top=$!

# each process's peak, by pid (the command and everything under it)
declare -A hwm
descendants() {
  local pids=("$1") all=() p
  while [ ${#pids[@]} -gt 0 ]; do
    all+=("${pids[@]}")
    local next=()
    for p in "${pids[@]}"; do
      next+=($(cat /proc/"$p"/task/*/children 2>/dev/null))
    done
    pids=("${next[@]}")
  done
  echo "${all[@]}"
}
pss_peak=0
while kill -0 "$top" 2>/dev/null; do
  pss=0
  for p in $(descendants "$top"); do
    kb=$(awk '/^VmHWM:/ { print $2 }' /proc/"$p"/status 2>/dev/null)
    [ -n "$kb" ] && [ "$kb" -gt "${hwm[$p]:-0}" ] && hwm[$p]=$kb
    kb=$(awk '/^Pss:/ { print $2 }' /proc/"$p"/smaps_rollup 2>/dev/null)
    pss=$((pss + ${kb:-0}))
  done
  [ "$pss" -gt "$pss_peak" ] && pss_peak=$pss
  sleep 0.02
done
wait "$top"
status=$?

sum=0
for p in "${!hwm[@]}"; do sum=$((sum + hwm[$p])); done
peak=n/a
if [ -n "$group" ]; then
  if [ -e "$group/memory.peak" ]; then bytes=$(cat "$group/memory.peak")
  else bytes=$(cat "$group/memory.max_usage_in_bytes"); fi
  peak=$((bytes / 1048576))
  rmdir "$group" 2>/dev/null
fi
echo "peak_mb cgroup=$peak pss=$((pss_peak / 1024)) sum=$((sum / 1024)) processes=${#hwm[@]}" >&2
exit $status
