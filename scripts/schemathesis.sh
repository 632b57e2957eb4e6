#!/usr/bin/env bash
# Runs Schemathesis (PyPI) against a live swatch-server built from this tree: SQLite in a temp
# dir, no worker, the printed development key. Installs schemathesis into a venv under the
# target dir on first use. Bounded: 10 examples per operation, TIMEOUT seconds overall (300).
# Exits non-zero when Schemathesis reports a failure (a 5xx, by the not_a_server_error check).
set -euo pipefail
cd "$(dirname "$0")/.."
target="${CARGO_TARGET_DIR:-$PWD/target}"
venv="$target/schemathesis-venv"
limit="${TIMEOUT:-300}"

if [ ! -x "$venv/bin/schemathesis" ]; then
  echo "installing schemathesis into $venv"
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q 'schemathesis>=4,<5'
fi
"$venv/bin/schemathesis" --version

# Reuse the binary of the test build where scripts/test.sh made one (SWATCH_E2E_NO_BUILD).
if [ -z "${SWATCH_E2E_NO_BUILD:-}" ] || [ ! -x "$target/debug/swatch-server" ]; then
  cargo build -q -p swatch-server -p swatch-worker
fi
tmp="$(mktemp -d)"
out="$tmp/stdout"
server_pid=""
cleanup() {
  [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null && wait "$server_pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT

SWATCH_DATA_DIR="$tmp" "$target/debug/swatch-server" --listen 127.0.0.1:0 --no-worker \
  --database-url "$tmp/swatch.db" --storage "$tmp/objects" >"$out" 2>"$tmp/server.log" &
server_pid=$!
for _ in $(seq 1 300); do
  grep -q '^development API key' "$out" 2>/dev/null && break
  sleep 0.1
done
addr="$(sed -n 's/^listening on //p' "$out")"
key="$(sed -n 's/^development API key (shown once): //p' "$out")"
if [ -z "$addr" ] || [ -z "$key" ]; then
  echo "the server did not start:" >&2
  cat "$tmp/server.log" >&2
  exit 1
fi
echo "server on $addr"

status=0
timeout "$limit" "$venv/bin/schemathesis" run openapi.yaml \
  --url "http://$addr" \
  --header "Authorization: Bearer $key" \
  --max-examples 10 \
  --checks not_a_server_error \
  --request-timeout 30 \
  "$@" || status=$?
if [ "$status" -ne 0 ]; then
  echo "schemathesis failed (exit $status); server log tail:" >&2
  tail -n 30 "$tmp/server.log" >&2
fi
exit "$status"
