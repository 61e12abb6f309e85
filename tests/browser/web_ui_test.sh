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
source "$here/serve.sh"

rm -rf "$work"
mkdir -p "$work"
clicks="$("$clicks_binary" visual_manipulation L1 3)"

serve_ui "$work/serve.log" --trace-dir "$work/traces"
node "$here/check_web_ui.mjs" "$url" "$clicks" "$work/web_pointing_success.png" \
  "$work/web_pointing_failure.png"
