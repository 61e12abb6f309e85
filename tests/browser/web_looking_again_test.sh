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
source "$here/serve.sh"

rm -rf "$work"
mkdir -p "$work"
"$i2a" episode --task visual_manipulation --level L1 --seed 2 --json "$work/offline.json" >/dev/null
/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["program"], end="")' \
  "$work/offline.json" >"$work/offline.py"

/usr/bin/python3 "$here/scripted_chat.py" "$work/chat.port" "$here/stays_put.py" \
  "$work/offline.py" &
pids+=($!)
for _ in $(seq 1 100); do [ -s "$work/chat.port" ] && break; sleep 0.1; done
if [ ! -s "$work/chat.port" ]; then
  echo "error: the stand-in chat server did not start" >&2
  exit 1
fi

serve_ui "$work/serve.log" --trace-dir "$work/traces" --planner openai --model scripted \
  --llm-url "http://127.0.0.1:$(cat "$work/chat.port")/v1"
node "$here/check_looking_again.mjs" "$url" "$work/web_looking_again.png"
