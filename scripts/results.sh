#!/usr/bin/env bash
# Runs every measurement behind the tables of README.md and docs/benchmark.md and writes the
# tables, with the commit and date they were measured at, to OUT/tables.md. Each run's folder
# stays in OUT, so a run that is stopped resumes where it was (i2a bench skips what a folder
# holds; the wall time written is then that of the run that finished it); the speed runs always
# start afresh.
#
#   scripts/results.sh [--i2a PATH] [--jobs N] [--speed-episodes N] [--only SECTIONS] OUT
#
# SECTIONS (comma-separated, default all):
#   results     the six tasks over L1-L3 x 100, multimodal; three tasks in pure language and
#               pointing (README "Results")
#   grid        all seventeen tasks at every level x 100 (README, docs/benchmark.md "The whole
#               grid"), with its wall time and the median episode per task
#   protocol    the paper's 8,100 episodes (README "The paper's protocol"), with its wall time
#   oracle      the oracle over every task and level x 100 (docs/benchmark.md "The oracle")
#   speed       --jobs 1 and --jobs 2 alternately on the six-task bench (over L1-L3 x
#               --speed-episodes, 100 unless given), three runs each; the
#               t01 episode's stages (300 episodes, --jobs 1); peak memory of the six-task bench
#               with --jobs 2 (scripts/peak_memory.sh) (README "Performance")
#   ablations   scripts/ablations.sh (docs/benchmark.md "Ablations")
# Wall times depend on what else the machine runs: the tables say the load average.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
i2a=build/i2a
jobs=2
speed_episodes=100
only=results,grid,protocol,oracle,speed,ablations
while [ $# -gt 1 ]; do
  case "$1" in
    --i2a) i2a=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --speed-episodes) speed_episodes=$2; shift 2 ;;
    *) echo "error: results.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[ $# -eq 1 ] || { echo "error: usage: scripts/results.sh [--i2a PATH] [--jobs N] [--only SECTIONS] OUT" >&2; exit 2; }
out=$1
[ -x "$i2a" ] || { echo "error: results.sh: no i2a binary at '$i2a' (make build first)" >&2; exit 2; }
mkdir -p "$out"
tables=$out/tables.md
py=/usr/bin/python3

wanted() { [[ ",$only," == *",$1,"* ]]; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
load() { cut -d' ' -f1-3 /proc/loadavg; }

# NAME then bench options: OUT/NAME, its wall time and the load average in OUT/NAME.seconds
bench() {
  local name=$1
  shift
  echo "== $name: i2a bench $*" >&2
  local start
  start=$(now)
  "$i2a" bench "$@" --out "$out/$name" >"$out/$name.log"
  echo "$(elapsed "$start" "$(now)") $(load)" >"$out/$name.seconds"
}

commit=$(git -C "$here/.." rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$(git -C "$here/.." status --porcelain --untracked-files=no 2>/dev/null | grep -q . && echo " (with uncommitted changes)" || true)
{
  echo "# Measured at commit $commit$dirty, $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo
  echo "$(nproc) cores; load average at the start $(load). Command: scripts/results.sh --only $only"
  echo
} >"$tables"

# a markdown table of success rates, by task and level, from summary.json files
rates() {
  "$py" - "$@" <<'EOF'
import json, sys
columns = sys.argv[1:]
summaries = [json.load(open(c.split("=", 1)[1])) for c in columns]
names = [c.split("=", 1)[0] for c in columns]
tasks = sorted({t for s in summaries for t in s["by_task"]})
levels = sorted({l for s in summaries for t in s["by_task"].values() for l in t})
def cell(s, t):
    v = s["by_task"].get(t)
    if not v: return "-"
    return " / ".join(f'{v[l]["success_rate"]:g}' if l in v else "-" for l in levels)
print("| task | " + " | ".join(f"{n} ({' / '.join(levels)})" for n in names) + " |")
print("|---|" + "---|" * len(names))
for t in tasks:
    print(f"| {t} | " + " | ".join(cell(s, t) for s in summaries) + " |")
print("| average | " + " | ".join(f'{s["average"]:.1f}' for s in summaries) + " |")
EOF
}

# the median and p90 episode (total ms) per task, from results.jsonl
episode_times() {
  "$py" - "$1" <<'EOF'
import json, statistics, sys
by = {}
for line in open(sys.argv[1]):
    r = json.loads(line)
    by.setdefault(r["task"], []).append(r["timings_ms"]["total"])
print("| task | median episode (ms) | p90 (ms) |")
print("|---|---|---|")
for t in sorted(by):
    v = sorted(by[t])
    print(f"| {t} | {statistics.median(v):.0f} | {v[int(0.9 * (len(v) - 1))]:.0f} |")
EOF
}

wall() { read -r s l1 l5 l15 <"$out/$1.seconds"; echo "$s s (load average $l1 $l5 $l15 at its end)"; }

if wanted results; then
  bench multi --tasks six --levels L1,L2,L3 --episodes 100 --jobs "$jobs"
  three="--tasks visual_manipulation,rotate,pick_in_order_then_restore --levels L1,L2,L3 --episodes 100"
  bench text $three --jobs "$jobs" --modality text
  bench pointing $three --jobs "$jobs" --modality pointing
  {
    echo "## Results (README): the defaults, success in percent"
    echo
    rates multimodal="$out/multi/summary.json" "pure language"="$out/text/summary.json" \
      pointing="$out/pointing/summary.json"
    echo
    echo "The 1800 multimodal episodes: $(wall multi) with --jobs $jobs."
    echo
  } >>"$tables"
fi

if wanted grid; then
  bench grid --tasks all --levels L1,L2,L3,L4 --episodes 100 --jobs "$jobs"
  {
    echo "## All seventeen tasks (README, docs/benchmark.md)"
    echo
    rates grid="$out/grid/summary.json"
    echo
    echo "4200 episodes: $(wall grid) with --jobs $jobs. The episode per task:"
    echo
    episode_times "$out/grid/results.jsonl"
    echo
  } >>"$tables"
fi

if wanted protocol; then
  bench protocol --tasks six --levels L1,L2,L3 --episodes 450 --jobs "$jobs"
  {
    echo "## The paper's protocol: 8,100 episodes (README)"
    echo
    rates protocol="$out/protocol/summary.json"
    echo
    echo "8,100 episodes: $(wall protocol) with --jobs $jobs."
    echo
  } >>"$tables"
fi

if wanted oracle; then
  bench oracle --tasks all --levels L1,L2,L3,L4 --episodes 100 --planner oracle --jobs "$jobs"
  {
    echo "## The oracle (docs/benchmark.md)"
    echo
    rates oracle="$out/oracle/summary.json"
    echo
  } >>"$tables"
fi

if wanted speed; then
  # --jobs 1 and --jobs 2 in turn, so that a change in the machine's load hits both alike
  six="--tasks six --levels L1,L2,L3 --episodes $speed_episodes"
  rm -f "$out/speed.txt"
  for run in 1 2 3; do
    for j in 1 2; do
      rm -rf "$out/speed-j$j" "$out/speed-j$j.seconds"
      bench "speed-j$j" $six --jobs "$j"
      echo "$j $(cat "$out/speed-j$j.seconds")" >>"$out/speed.txt"
    done
  done
  rm -rf "$out/t01" "$out/t01.seconds"
  bench t01 --tasks visual_manipulation --levels L1 --episodes 300 --jobs 1 \
    --program "$here/../tests/programs/t01_keywords.py"
  rm -rf "$out/memory"
  "$here/peak_memory.sh" "$i2a" bench --tasks six --levels L1,L2,L3 --episodes 100 --jobs 2 \
    --out "$out/memory" >/dev/null 2>"$out/memory.log"
  {
    echo "## Performance (README)"
    echo
    "$py" - "$out/speed.txt" "$out/t01/results.jsonl" "$out/memory.log" "$speed_episodes" <<'EOF'
import json, statistics, sys
episodes = 18 * int(sys.argv[4])
runs = {1: [], 2: []}
loads = []
for line in open(sys.argv[1]):
    j, seconds, *load = line.split()
    runs[int(j)].append(float(seconds))
    loads.append(load[0])
rate = {j: [episodes / s for s in v] for j, v in runs.items()}
print(f"The six tasks over L1-L3 x {episodes // 18} ({episodes} episodes), --jobs 1 and --jobs 2 in "
      "turn, three runs each:")
print()
print("| | --jobs 1 | --jobs 2 |")
print("|---|---|---|")
print("| wall time (s) | " + " | ".join(f"{min(runs[j]):.1f}-{max(runs[j]):.1f}" for j in (1, 2)) + " |")
print("| episodes per second | " + " | ".join(f"{min(rate[j]):.0f}-{max(rate[j]):.0f}" for j in (1, 2)) + " |")
pairs = [b / a for a, b in zip(rate[1], rate[2])]
print(f"| speed-up of --jobs 2, run by run | | {min(pairs):.2f}-{max(pairs):.2f}x |")
print()
print(f"(one-minute load average after each run: {', '.join(loads)})")
print()
rs = [json.loads(l) for l in open(sys.argv[2])]
stages = ["world", "render", "perception", "interpreter", "total"]
print("The t01 bench (visual_manipulation L1, 300 episodes, t01_keywords.py, --jobs 1), median ms: " +
      ", ".join(f"{s} {statistics.median(r['timings_ms'][s] for r in rs):.1f}" for s in stages))
print()
for line in open(sys.argv[3]):
    if line.startswith("peak_mb"):
        f = dict(kv.split("=") for kv in line.split()[1:])
        print(f"Peak memory of the six-task bench with --jobs 2 ({f['processes']} processes): "
              f"cgroup {f['cgroup']} MB, summed proportional sets {f['pss']} MB, "
              f"sum of the processes' peak RSS {f['sum']} MB (scripts/peak_memory.sh).")
EOF
    echo
  } >>"$tables"
fi

if wanted ablations; then
  {
    echo "## Ablations (docs/benchmark.md)"
    echo
    "$here/ablations.sh" --jobs "$jobs" --i2a "$i2a" "$out/ablations"
    echo
  } >>"$tables"
fi

echo "wrote $tables" >&2
