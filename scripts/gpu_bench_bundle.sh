#!/usr/bin/env bash
# Packs the GPU benchmark for a machine that has a GPU (and maybe PyTorch) but no Rust
# toolchain and no package registry: the release `gpu_bench` binary, this machine's Vulkan
# loader (libvulkan.so.1), scripts/bench_torch.py and a run.sh, into DIR (default
# target/gpu-bench) and DIR.tar.gz. On the GPU machine: `bash DIR/run.sh` (about 3 minutes:
# wgpu engine at 256² and 512² in f32 and f16-forward, device memory, maps at 2048², 4096²,
# 8192², the edit benchmark, then PyTorch). RES, ITERS, MAPS and PRECISION override the lists.
set -euo pipefail
cd "$(dirname "$0")/.."
target="${CARGO_TARGET_DIR:-$PWD/target}"
out="${1:-$target/gpu-bench}"

cargo build --release -p swatch-gpu --example gpu_bench
# The edit benchmark (issue 10): a 50-iteration fine-tune on the CPU and GPU engines, previews.
edit_bench="$(cargo bench --workspace --bench edit --no-run --message-format=json 2>/dev/null |
  jq -r 'select(.reason == "compiler-artifact" and .target.name == "edit" and .executable != null) | .executable')"
lib="$(ldconfig -p | awk '/libvulkan\.so\.1 /{print $NF; exit}')"
if [ -z "$lib" ]; then
  apt-get install -y libvulkan1 >/dev/null
  lib="$(ldconfig -p | awk '/libvulkan\.so\.1 /{print $NF; exit}')"
fi
rm -rf "$out"
mkdir -p "$out/lib"
cp "$target/release/examples/gpu_bench" "$out/"
cp "$edit_bench" "$out/edit_bench"
cp -L "$lib" "$out/lib/libvulkan.so.1"
cp scripts/bench_torch.py "$out/"
cat >"$out/run.sh" <<'EOF'
#!/usr/bin/env bash
# Swatch GPU benchmark: the wgpu engine, then the same method in PyTorch on the same GPU.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export WGPU_BACKEND="${WGPU_BACKEND:-vulkan}"
# NVIDIA's Vulkan driver manifest where drivers and container toolkits put it.
for icd in /usr/share/vulkan/icd.d/nvidia_icd.json /etc/vulkan/icd.d/nvidia_icd.json \
  /usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json; do
  if [ -z "${VK_DRIVER_FILES:-}" ] && [ -f "$icd" ]; then export VK_DRIVER_FILES="$icd"; fi
done
iters="${ITERS:-50}"
res="${RES:-256,512}"
echo "== Swatch, wgpu on Vulkan"
timeout 200 "$here/gpu_bench" --res "$res" --iters "$iters" --maps "${MAPS:-2048,4096,8192}" \
  --precision "${PRECISION:-f32,f16-forward}"
echo "== Swatch edits: 50-iteration fine-tune (CPU and GPU engines), instant previews"
timeout 240 "$here/edit_bench"
echo "== PyTorch on the same GPU"
if python3 -c 'import torch; assert torch.cuda.is_available()' 2>/dev/null; then
  for r in ${res//,/ }; do
    timeout 60 python3 "$here/bench_torch.py" --res "$r" --iters "$iters" --device cuda
  done
else
  echo "skipped: no PyTorch with CUDA here"
fi
EOF
chmod +x "$out/run.sh"
tar -czf "$out.tar.gz" -C "$(dirname "$out")" "$(basename "$out")"
echo "bundle: $out ($(du -sh "$out.tar.gz" | cut -f1) packed); run: bash $out/run.sh"
