#!/usr/bin/env bash
# Installs the validators the export tests run (core/tests/integration/exports.rs): the Khronos
# glTF validator from npm into tools/validators/node_modules (from the committed lock file),
# and the MaterialX Python package from PyPI. Idempotent: does nothing when both are in place.
# Offline or without node/python3 it only warns; the tests then skip (or fail where CI=true or
# SWATCH_REQUIRE demands gltf-validator / materialx).
set -uo pipefail
cd "$(dirname "$0")/.."

dir=tools/validators
if ! command -v npm >/dev/null && command -v apt-get >/dev/null; then
  echo "installing nodejs and npm (glTF validator)"
  (apt-get install -y -qq nodejs npm || { apt-get update -qq && apt-get install -y -qq nodejs npm; }) >/dev/null 2>&1 \
    || echo "warning: nodejs/npm did not install; the glTF validator tests will skip"
fi
if command -v npm >/dev/null; then
  # Stale when the lock file is newer than what npm last installed from it.
  if [ ! -f "$dir/node_modules/gltf-validator/package.json" ] \
    || [ "$dir/package-lock.json" -nt "$dir/node_modules/.package-lock.json" ]; then
    echo "installing the glTF validator (npm ci in $dir)"
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error) \
      || echo "warning: npm ci failed in $dir; the glTF validator tests will skip"
  fi
else
  echo "warning: npm is not installed; the glTF validator tests will skip"
fi

if command -v python3 >/dev/null; then
  if ! python3 -c 'import MaterialX' >/dev/null 2>&1; then
    echo "installing MaterialX (pip install materialx)"
    python3 -m pip install -q materialx \
      || python3 -m pip install -q --break-system-packages materialx \
      || echo "warning: pip install materialx failed; the MaterialX tests will skip"
  fi
else
  echo "warning: python3 is not installed; the MaterialX tests will skip"
fi
exit 0
