#!/bin/sh
# The ablations of docs/benchmark.md: each runs the six tasks (or the three with a pure-language
# form) over L1-L3 with one setting changed, into OUT/NAME, then prints every table as markdown.
# Runs already in OUT are resumed, not repeated (i2a bench skips the episodes it holds).
#
#   scripts/ablations.sh [--episodes N] [--jobs N] [--i2a PATH] OUT
set -eu

episodes=100
jobs=2
i2a=build/i2a
while [ $# -gt 1 ]; do
  case "$1" in
    --episodes) episodes=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --i2a) i2a=$2; shift 2 ;;
    *) echo "ablations.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[ $# -eq 1 ] || { echo "usage: scripts/ablations.sh [--episodes N] [--jobs N] [--i2a PATH] OUT" >&2; exit 2; }
out=$1
[ -x "$i2a" ] || { echo "ablations.sh: no i2a binary at '$i2a' (make build first)" >&2; exit 2; }

six="--tasks six --levels L1,L2,L3"
spoken_tasks="--tasks visual_manipulation,rotate,pick_in_order_then_restore --levels L1,L2,L3"

# NAME then the bench options of that run
run() {
  name=$1
  shift
  echo "== $name: i2a bench $* --episodes $episodes --jobs $jobs" >&2
  "$i2a" bench "$@" --episodes "$episodes" --jobs "$jobs" --out "$out/$name" > /dev/null
}

run both $six
run pre-only $six --no-postprocess
run post-only $six --no-preprocess
run none $six --no-preprocess --no-postprocess
run oracle-segmenter $six --segmenter oracle
run oracle-retriever $six --retriever oracle
run oracle-perception $six --segmenter oracle --retriever oracle
run attempts-1 $six --attempts 1
run text $spoken_tasks --modality text
run pointing $spoken_tasks --modality pointing
run multi-three $spoken_tasks

python3 - "$out" <<'EOF'
import json, sys
out = sys.argv[1]

def summary(name):
    with open(f"{out}/{name}/summary.json") as f:
        return json.load(f)

def rate(s):
    return f"{s['average']:.1f}"

def table(title, rows):
    print(f"\n{title}\n")
    print("| setting | L1 | L2 | L3 | average |")
    print("|---|---|---|---|---|")
    for label, name in rows:
        s = summary(name)
        levels = {}
        for task in s["by_task"].values():
            for level, v in task.items():
                n, ok = levels.get(level, (0, 0))
                levels[level] = (n + v["n"], ok + v["n"] * v["success_rate"] / 100)
        cells = [f"{100 * ok / n:.1f}" for level, (n, ok) in sorted(levels.items())]
        print(f"| {label} | " + " | ".join(cells) + f" | {rate(s)} |")

table("Processing stages (six tasks; the paper: none 51.0, pre only 50.0, post only 83.0, both 84.1)", [
    ("none", "none"), ("pre-processing only", "pre-only"),
    ("post-processing only", "post-only"), ("both (default)", "both")])
table("Perception backends (six tasks)", [
    ("classic segmenter + features retriever (default)", "both"),
    ("oracle segmenter + features retriever", "oracle-segmenter"),
    ("classic segmenter + oracle retriever", "oracle-retriever"),
    ("oracle segmenter + oracle retriever", "oracle-perception")])
table("Modalities (visual_manipulation, rotate, pick_in_order_then_restore)", [
    ("multimodal", "multi-three"), ("pure language", "text"), ("pointing", "pointing")])
table("Attempts (six tasks)", [("1 (no retry)", "attempts-1"), ("3 (default)", "both")])
EOF
