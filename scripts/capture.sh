#!/usr/bin/env bash
# Captures a material from a flash photo: builds `swatch` (release) and runs `swatch capture`.
# The VGG weights are imported on first use. Example:
#   scripts/capture.sh ../shared/photos/wood/wood_desk.jpg --class wood --out out/wood_desk
set -euo pipefail
cd "$(dirname "$0")/.."
export SWATCH_DATA_DIR="${SWATCH_DATA_DIR:-$PWD/data}"
cargo build -q --release -p swatch-cli
exec target/release/swatch capture "$@"
