#!/usr/bin/env bash
# The web UI's looking again in a browser: a stand-in chat server (scripted_chat.py) answers
# first a program whose verify() finds the dragged object outside the base (stays_put.py), then
# the offline writer's program; `i2a serve --planner openai` asks it, and check_looking_again.mjs
# runs visual_manipulation seed 2 in headless Chromium and checks that the page shows the
# checks, the verdict of not done with its reason, the replan's message, answer 2's verdict of
# done and the success; writes a screenshot.
# Usage: web_looking_again_test.sh I2A_BINARY WORK_DIR
# Exit 77 (skipped, with the reason) only when there is no chromium to run.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
i2a="$1"
work="$2"

source "$here/require_browser.sh"

rm -rf "$work"
mkdir -p "$work"
"$i2a" episode --task visual_manipulation --level L1 --seed 2 --json "$work/offline.json" >/dev/null
/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["program"], end="")' \
  "$work/offline.json" >"$work/offline.py"

pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null; wait "$p" 2>/dev/null || true; done' EXIT
/usr/bin/python3 "$here/scripted_chat.py" "$work/chat.port" "$here/stays_put.py" \
  "$work/offline.py" &
pids+=($!)
for _ in $(seq 1 100); do [ -s "$work/chat.port" ] && break; sleep 0.1; done
if [ ! -s "$work/chat.port" ]; then
  echo "error: the stand-in chat server did not start" >&2
  exit 1
fi

"$i2a" serve --port 0 --trace-dir "$work/traces" --planner openai --model scripted \
  --llm-url "http://127.0.0.1:$(cat "$work/chat.port")/v1" >"$work/serve.log" 2>&1 &
pids+=($!)
url=""
for _ in $(seq 1 600); do
  url="$(grep -o 'http://127\.0\.0\.1:[0-9]*/' "$work/serve.log" || true)"
  [ -n "$url" ] && break
  if ! kill -0 "${pids[1]}" 2>/dev/null; then
    echo "error: i2a serve ended: $(cat "$work/serve.log")" >&2
    exit 1
  fi
  sleep 0.1
done
if [ -z "$url" ]; then
  echo "error: i2a serve did not say where it listens: $(cat "$work/serve.log")" >&2
  exit 1
fi
node "$here/check_looking_again.mjs" "$url" "$work/web_looking_again.png"
