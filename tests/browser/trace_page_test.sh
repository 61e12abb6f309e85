#!/usr/bin/env bash
# The trace page in a browser: runs an episode that fails (a fixed wrong program), writes its
# trace, and checks it in headless Chromium (check_trace.mjs), writing a screenshot.
# Usage: trace_page_test.sh I2A_BINARY WORK_DIR
# Exit 77 (skipped, with the reason) only when there is no chromium to run.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
i2a="$1"
work="$2"

source "$here/require_browser.sh"

rm -rf "$work"
mkdir -p "$work"
"$i2a" episode --task visual_manipulation --level L1 --seed 3 \
  --program "$here/wrong_container.py" --trace "$work/trace" --json "$work/episode.json"
if ! grep -Eq '"success": ?false' "$work/episode.json"; then
  echo "error: the wrong program did not fail; the test needs a failed episode" >&2
  exit 1
fi
node "$here/check_trace.mjs" "$work/trace/index.html" "$work/trace_page.png"
