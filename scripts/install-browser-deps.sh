#!/usr/bin/env bash
# Installs what the browser tests (tests/browser/) need: Debian's chromium, Node.js with npm
# when there is no npm yet, and the npm packages pinned in tests/browser/package-lock.json
# (npm ci). chromium that cannot be installed is not an error: the browser tests then say they
# are skipped, and why.
# Usage: scripts/install-browser-deps.sh [--check]   (--check lists what is missing, exit 1 if any)
set -euo pipefail
browser_dir="$(cd "$(dirname "$0")/../tests/browser" && pwd)"

missing=()
command -v chromium >/dev/null 2>&1 || missing+=(chromium)
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)
# the installed packages are those the lock file pins
lock_current() {
  [ -f "$browser_dir/node_modules/.package-lock.json" ] &&
    cmp -s <(grep -A2 '"node_modules/playwright-core"' "$browser_dir/package-lock.json") \
           <(grep -A2 '"node_modules/playwright-core"' "$browser_dir/node_modules/.package-lock.json")
}

if [ "${1:-}" = "--check" ]; then
  lock_current || missing+=("npm packages of tests/browser")
  if [ ${#missing[@]} -gt 0 ]; then
    echo "missing for the browser tests: ${missing[*]}"
    exit 1
  fi
  exit 0
fi

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; elif command -v sudo >/dev/null 2>&1; then sudo "$@"; else
    echo "error: not root and no sudo; run as root: $*" >&2
    return 2
  fi
}

if [ ${#missing[@]} -gt 0 ]; then
  echo "installing for the browser tests: ${missing[*]}"
  as_root apt-get update
  for p in "${missing[@]}"; do
    if ! as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$p"; then
      if [ "$p" = chromium ]; then
        echo "note: chromium could not be installed; the browser tests will be skipped"
      else
        echo "error: cannot install $p, which the browser tests need" >&2
        exit 2
      fi
    fi
  done
fi

if ! lock_current; then
  echo "installing the npm packages of tests/browser (npm ci)"
  (cd "$browser_dir" && npm ci --ignore-scripts --no-audit --no-fund)
fi
