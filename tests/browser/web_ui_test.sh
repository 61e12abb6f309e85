#!/usr/bin/env bash
# The web UI in a browser: starts `i2a serve` on a free loopback port and checks the page in
# headless Chromium (check_web_ui.mjs): pointing at visual_manipulation seed 3's objects in
# the right order succeeds, in the wrong order fails with its reason; writes a screenshot of
# each. The true pixels of the objects come from i2a_pointing_clicks, not from the server.
# Usage: web_ui_test.sh I2A_BINARY POINTING_CLICKS_BINARY WORK_DIR
# Exit 77 (skipped, with the reason) only when there is no chromium to run.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
i2a="$1"
clicks_binary="$2"
work="$3"

source "$here/require_browser.sh"

rm -rf "$work"
mkdir -p "$work"
clicks="$("$clicks_binary" visual_manipulation L1 3)"

"$i2a" serve --port 0 --trace-dir "$work/traces" >"$work/serve.log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null; wait "$server" 2>/dev/null || true' EXIT
url=""
for _ in $(seq 1 600); do
  url="$(grep -o 'http://127\.0\.0\.1:[0-9]*/' "$work/serve.log" || true)"
  [ -n "$url" ] && break
  if ! kill -0 "$server" 2>/dev/null; then
    echo "error: i2a serve ended: $(cat "$work/serve.log")" >&2
    exit 1
  fi
  sleep 0.1
done
if [ -z "$url" ]; then
  echo "error: i2a serve did not say where it listens: $(cat "$work/serve.log")" >&2
  exit 1
fi
node "$here/check_web_ui.mjs" "$url" "$clicks" "$work/web_pointing_success.png" \
  "$work/web_pointing_failure.png"
