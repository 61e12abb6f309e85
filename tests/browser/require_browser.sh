# Sourced by the browser tests: exits 77 (skipped, with the reason) when there is no chromium
# to run, and 1 when playwright-core is not installed beside the tests.
if [ -z "${CHROMIUM:-}" ] && ! command -v chromium >/dev/null 2>&1; then
  echo "skipped: chromium is not installed (scripts/install-deps.sh installs Debian's chromium)"
  exit 77
fi
if [ ! -d "$here/node_modules/playwright-core" ]; then
  echo "error: $here/node_modules has no playwright-core; run scripts/install-deps.sh (npm ci)" >&2
  exit 1
fi
