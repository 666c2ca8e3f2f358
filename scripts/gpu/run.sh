#!/bin/bash
# Runs on the GPU machine from the repository root, with .gpu (npm run report:gpu -- prepare) and
# .gl (Debian's glvnd EGL/GLES libraries, see README) carried along. Writes to $OUT.
set -u
OUT=${OUT:-/tmp/gpu-out}; mkdir -p "$OUT"
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig
N=/usr/local/nvidia/share
export __EGL_VENDOR_LIBRARY_FILENAMES=$(ls $N/glvnd/egl_vendor.d/*nvidia*.json 2>/dev/null | head -1)
{ echo "host: $(uname -srm)"; nvidia-smi --query-gpu=name,driver_version,memory.total,clocks.max.sm --format=csv,noheader; echo "egl vendor file: $__EGL_VENDOR_LIBRARY_FILENAMES"; } > "$OUT/gpu-info.txt" 2>&1
H=.gpu/harness
if ! $H 2>&1 | grep -q usage; then
  echo "prebuilt harness does not run here; compiling" >> "$OUT/gpu-info.txt"
  gcc -O2 -o /tmp/harness .gpu/harness.c -lEGL -lGLESv2 -lm >> "$OUT/gpu-info.txt" 2>&1 && H=/tmp/harness
fi
for size in "1920 1080" "3840 2160"; do
  set -- $size
  $H .gpu/payload "$1" "$2" ${ROUNDS:-60} ${WARMUP:-8} > "$OUT/gpu-$2.jsonl" 2>> "$OUT/gpu-info.txt"
  echo "$1x$2 rc=$?" >> "$OUT/gpu-info.txt"
done
cat "$OUT/gpu-info.txt"; head -c 600 "$OUT/gpu-1080.jsonl"
