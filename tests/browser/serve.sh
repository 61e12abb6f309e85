# Sourced by the browser tests of the web UI, after `i2a` is set to the binary: every process
# they start goes into `pids` and is stopped when the test ends; serve_ui LOG ARGS... starts
# `i2a serve --port 0 ARGS...` (its output in LOG) and sets `url` to where it listens, or exits 1
# with the log when it ends or never says.
pids=()
stop_started() {
  for p in "${pids[@]}"; do
    kill "$p" 2>/dev/null
    wait "$p" 2>/dev/null || true
  done
}
trap stop_started EXIT

serve_ui() {
  local log="$1"
  shift
  "$i2a" serve --port 0 "$@" >"$log" 2>&1 &
  local server=$!
  pids+=("$server")
  url=""
  for _ in $(seq 1 600); do
    url="$(grep -o 'http://127\.0\.0\.1:[0-9]*/' "$log" || true)"
    [ -n "$url" ] && return 0
    if ! kill -0 "$server" 2>/dev/null; then
      echo "error: i2a serve ended: $(cat "$log")" >&2
      exit 1
    fi
    sleep 0.1
  done
  echo "error: i2a serve did not say where it listens: $(cat "$log")" >&2
  exit 1
}
