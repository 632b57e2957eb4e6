#!/usr/bin/env bash
# Runs the service in its embedded default: SQLite, local-disk storage and an in-process
# worker, all under $SWATCH_DATA_DIR (default ./data). Imports the VGG weights on first use.
# Extra arguments go to swatch-server (e.g. --listen 0.0.0.0:8080).
set -euo pipefail
cd "$(dirname "$0")/.."
export SWATCH_DATA_DIR="${SWATCH_DATA_DIR:-$PWD/data}"
cargo build -q --release -p swatch-cli -p swatch-server
if [ ! -f "$SWATCH_DATA_DIR/weights/vgg16-hed.safetensors" ]; then
  target/release/swatch weights import
fi
exec target/release/swatch-server "$@"
