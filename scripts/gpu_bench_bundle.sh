#!/usr/bin/env bash
# Packs the GPU benchmark for a machine that has a GPU (and maybe PyTorch) but no Rust
# toolchain and no package registry, into DIR (default target/gpu-bench): the release
# `gpu_bench` example and `capture` bench binaries (stripped), this machine's Vulkan loader
# (libvulkan.so.1), the VGG16 weights re-encoded as f16 (half the size, read back as f32), the
# shared photos (read at run time from DIR/photos; DIR is a build folder, never committed) and
# scripts/bench_torch.py, with a run.sh. On the GPU machine: `bash DIR/run.sh` (at most about
# 8 minutes, each step under its own time limit):
#   1. the wgpu engine's seconds per iteration at 256² and 512², device memory, maps at 2048²
#      and 4096² (gpu_bench);
#   2. the same method in PyTorch on the same GPU, seconds per iteration at 256² and 512²;
#   3. the default capture at 256² on the photos, photo after photo until PREVIEW_DEADLINE
#      seconds (default 40): wall time and time to the first preview;
#   4. the paper's schedule against the default at 512² (issue 12), photo after photo until
#      CAPTURE_DEADLINE seconds (default 100): wall time, TD, L1₃₂, spectrum.
# RES, ITERS, MAPS, PRECISION, PREVIEW_RES, CAPTURE_RES, CAPTURE_ITERS, CAPTURE_DEADLINE and
# PREVIEW_DEADLINE override the defaults; a dry run on lavapipe here:
#   SWATCH_ALLOW_SOFTWARE=1 RES=32 ITERS=2 MAPS=256 PREVIEW_RES=64 CAPTURE_RES=64 \
#     CAPTURE_ITERS=8 PREVIEW_DEADLINE=1 CAPTURE_DEADLINE=1 bash target/gpu-bench/run.sh
# With the device tool: `run` with carry ["target/gpu-bench"] and the command
# `bash target/gpu-bench/run.sh 2>&1 | tee $OUT/gpu-bench.log`.
set -euo pipefail
cd "$(dirname "$0")/.."
target="${CARGO_TARGET_DIR:-$PWD/target}"
out="${1:-$target/gpu-bench}"
weights="${SWATCH_VGG_WEIGHTS:-${SWATCH_DATA_DIR:-$PWD/data}/weights/vgg16-hed.safetensors}"
photos="${SWATCH_PHOTOS:-$PWD/../shared/photos}"
[ -f "$weights" ] || { echo "no VGG weights at $weights: run 'swatch weights import' first" >&2; exit 1; }
[ -d "$photos" ] || { echo "no photos at $photos (SWATCH_PHOTOS)" >&2; exit 1; }

cargo build --release -p swatch-gpu --example gpu_bench
capture_bench="$(cargo bench -p swatch-gpu --bench capture --no-run --message-format=json 2>/dev/null |
  jq -r 'select(.reason == "compiler-artifact" and .target.name == "capture" and .executable != null) | .executable')"
[ -x "$capture_bench" ] || { echo "the capture bench did not build" >&2; exit 1; }
lib="$(ldconfig -p | awk '/libvulkan\.so\.1 /{print $NF; exit}')"
if [ -z "$lib" ]; then
  apt-get install -y libvulkan1 >/dev/null
  lib="$(ldconfig -p | awk '/libvulkan\.so\.1 /{print $NF; exit}')"
fi
rm -rf "$out"
mkdir -p "$out/lib"
# Without their line tables the binaries are a fraction of the size that travels.
strip -o "$out/gpu_bench" "$target/release/examples/gpu_bench"
strip -o "$out/capture_bench" "$capture_bench"
cp -L "$lib" "$out/lib/libvulkan.so.1"
cp scripts/bench_torch.py "$out/"
python3 scripts/import_hed_weights.py "$weights" --dtype F16 -o "$out/vgg16-hed-f16.safetensors" >/dev/null
cp -r "$photos" "$out/photos"
chmod -R u+w "$out/photos"
cat >"$out/run.sh" <<'EOF'
#!/usr/bin/env bash
# Swatch GPU benchmark: the wgpu engine, the same method in PyTorch on the same GPU, then
# captures on the shared photos.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export WGPU_BACKEND="${WGPU_BACKEND:-vulkan}"
# NVIDIA's Vulkan driver manifest where drivers and container toolkits put it.
for icd in /usr/share/vulkan/icd.d/nvidia_icd.json /etc/vulkan/icd.d/nvidia_icd.json \
  /usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json; do
  if [ -z "${VK_DRIVER_FILES:-}" ] && [ -f "$icd" ]; then export VK_DRIVER_FILES="$icd"; fi
done
export SWATCH_VGG_WEIGHTS="$here/vgg16-hed-f16.safetensors" SWATCH_PHOTOS="$here/photos"
iters="${ITERS:-50}"
res="${RES:-256,512}"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader 2>/dev/null
echo "== Swatch, wgpu on Vulkan: seconds per iteration, memory, maps"
timeout 90 "$here/gpu_bench" --res "$res" --iters "$iters" --maps "${MAPS:-2048,4096}" \
  --precision "${PRECISION:-f32}"
echo "== PyTorch on the same GPU: the same method's seconds per iteration"
if python3 -c 'import torch; assert torch.cuda.is_available()' 2>/dev/null; then
  for r in ${res//,/ }; do
    timeout 45 python3 "$here/bench_torch.py" --res "$r" --iters "$iters" --device cuda
  done
else
  echo "skipped: no PyTorch with CUDA here"
fi
capture() {
  SWATCH_BENCH_ENGINE=gpu SWATCH_BENCH_SKIP=timing SWATCH_BENCH_ITERS="${CAPTURE_ITERS:-2000}" \
    "$@" "$here/capture_bench" --bench
}
echo "== Swatch captures on the GPU engine: the default at 256², time to the first preview"
SWATCH_BENCH_RES="${PREVIEW_RES:-256}" SWATCH_BENCH_SCHEDULES=pyramid SWATCH_BENCH_DEADLINE="${PREVIEW_DEADLINE:-40}" \
  capture timeout 90
echo "== Swatch captures on the GPU engine: the paper's schedule against the default at 512²"
SWATCH_BENCH_RES="${CAPTURE_RES:-512}" SWATCH_BENCH_SCHEDULES=paper,pyramid SWATCH_BENCH_DEADLINE="${CAPTURE_DEADLINE:-100}" \
  capture timeout 200
EOF
chmod +x "$out/run.sh"
echo "bundle: $out ($(du -sh "$out" | cut -f1)); run: bash $out/run.sh"
