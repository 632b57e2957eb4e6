#!/usr/bin/env bash
# Runs the service in its embedded default: SQLite, local-disk storage and an in-process
# worker, all under $SWATCH_DATA_DIR (default ./data), with the web client at / and the API
# reference at /docs. Imports the VGG weights on first use.
# Extra arguments go to swatch-server (e.g. --listen 0.0.0.0:8080).
set -euo pipefail
cd "$(dirname "$0")/.."
export SWATCH_DATA_DIR="${SWATCH_DATA_DIR:-$PWD/data}"
# The web client served at / is committed prebuilt; with npm at hand it is rebuilt from its
# sources (npm ci from the lock file) first, so local edits show.
if command -v npm >/dev/null; then
  scripts/build_web.sh >/dev/null || echo "warning: the web client did not build; serving the committed bundle"
fi
cargo build -q --release -p swatch-cli -p swatch-server
if [ ! -f "$SWATCH_DATA_DIR/weights/vgg16-hed.safetensors" ]; then
  target/release/swatch weights import
fi
exec target/release/swatch-server "$@"
