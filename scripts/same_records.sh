#!/usr/bin/env bash
# Checks that two builds of i2a give the same benchmark records, timings aside: runs
# `BINARY bench ARGS --out DIR` with each and compares results.jsonl line sets after dropping
# every time measurement (the "timings_ms" objects and each try's "ms"). For a change meant to
# make an episode faster without changing what it does.
# Usage: scripts/same_records.sh BINARY_A BINARY_B BENCH_ARGS...
#   e.g. scripts/same_records.sh /tmp/i2a_before build/i2a --tasks six --levels L1 --episodes 20
# Prints `same records: N episodes` and exits 0, or names the first differing episode and exits 1.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 BINARY_A BINARY_B BENCH_ARGS..." >&2; exit 2; }
a=$1 b=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$a" bench "$@" --out "$work/a" >/dev/null
"$b" bench "$@" --out "$work/b" >/dev/null
/usr/bin/python3 - "$work/a/results.jsonl" "$work/b/results.jsonl" <<'PY'
import json, sys

def untimed(v):
    if isinstance(v, dict):
        return {k: untimed(x) for k, x in v.items() if k not in ("timings_ms", "ms")}
    if isinstance(v, list):
        return [untimed(x) for x in v]
    return v

def records(path):
    out = {}
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            out[(r["task"], r["level"], r["seed"])] = json.dumps(untimed(r), sort_keys=True)
    return out

a, b = records(sys.argv[1]), records(sys.argv[2])
if a.keys() != b.keys():
    print(f"different episodes: {sorted(a.keys() ^ b.keys())[:5]}")
    sys.exit(1)
for key in sorted(a):
    if a[key] != b[key]:
        print(f"episode {key} differs:\n  {a[key][:400]}\n  {b[key][:400]}")
        sys.exit(1)
print(f"same records: {len(a)} episodes")
PY
