#!/usr/bin/env bash
# Builds the web client into web/dist/ (committed: the server embeds it, so building the server
# never needs Node): installs the npm packages when missing or older than the lock file,
# regenerates the TypeScript client from openapi.yaml, type-checks and bundles. The output has
# fixed names and no timestamps, so the same input gives byte-identical files.
#
#   scripts/build_web.sh           build
#   scripts/build_web.sh --check   build, then fail if web/dist or web/src/api differ from git
set -euo pipefail
cd "$(dirname "$0")/.."

check=false
case "${1:-}" in
  '') ;;
  --check) check=true ;;
  *) echo "usage: $0 [--check]" >&2; exit 2 ;;
esac

command -v npm >/dev/null || { echo "build_web: npm is missing (Node 20.19+ is needed)" >&2; exit 1; }

cd web
if [ ! -d node_modules ] || [ package-lock.json -nt node_modules ]; then
  echo "build_web: npm ci"
  npm ci --no-audit --no-fund
  touch node_modules
fi

echo "build_web: src/api/schema.d.ts from openapi.yaml"
npx --no-install openapi-typescript ../openapi.yaml -o src/api/schema.d.ts
echo "build_web: tsc"
npx --no-install tsc --noEmit
echo "build_web: vite build"
npx --no-install vite build --logLevel warn
cd ..

if $check; then
  changed=$(git status --porcelain -- web/dist web/src/api)
  if [ -n "$changed" ]; then
    echo "build_web: web/dist or web/src/api is not what the sources build:" >&2
    echo "$changed" >&2
    echo "build_web: run scripts/build_web.sh and commit web/dist and web/src/api." >&2
    exit 1
  fi
  echo "build_web: web/dist and web/src/api are current"
fi
