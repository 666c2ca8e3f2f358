#!/bin/bash
# Prepares .gpuprobe/ for the headless-Chromium attempt on the GPU machine:
#   p1/chromium.xz.part.aa                  first half of chrome-headless-shell (xz; the machine
#                                           unpacks it with Python's lzma), carried by a first call
#   p2/chromium.xz.part.ab, rest.tar.xz     second half, NSS/expat, ANGLE/SwiftShader, fonts
#   p2/dist                                 the built lab, p2/probe.py, p2/run.sh, p2/libfh.so,
#                                           p2/triplanar.glsl (the shipped text the probe edits)
# Needs: brotli, xz, gcc, npm (registry). Payload per call stays under the 64 MiB limit.
# Then, with the machine kept warm between the two calls:
#   1) carry .gpuprobe/p1 (and .gpu, .gl to run the native harness and the bandwidth sweep in the
#      same call):  mkdir -p $HOME/gp && cp .gpuprobe/p1/* $HOME/gp/ && bash .gpu/run.sh
#   2) at once (the machine stays warm ~30 s), carry .gpuprobe/p2, .gl:  bash .gpuprobe/p2/run.sh
#      (writes chromium-tries.json, chromium-<flags>-<size>.json, -bench.json, chromium-facts.txt,
#      chrome-logs.tgz to $OUT)
#   3) here: copy both calls' files into docs/gpu-run/ and run: npm run report:gpu -- ingest docs/gpu-run
set -euo pipefail
cd "$(dirname "$0")/../.."
T=$(mktemp -d); P=.gpuprobe; rm -rf $P; mkdir -p $P/p1 $P/p2
(cd $T && npm pack @sparticuz/chromium@158 >/dev/null && tar xzf sparticuz-chromium-*.tgz)
brotli -d -c $T/package/bin/chromium.br | xz -T2 -9 -c > $T/chromium.xz
split -b 36M $T/chromium.xz $T/chromium.xz.part.
mv $T/chromium.xz.part.aa $P/p1/ && mv $T/chromium.xz.part.ab $P/p2/
mkdir -p $T/rest && for f in al2023 swiftshader fonts; do brotli -d -c $T/package/bin/$f.tar.br | tar x -C $T/rest; done
(cd $T/rest && tar cJf - .) > $P/p2/rest.tar.xz
# a Vulkan layer that offers VK_EXT_headless_surface to ANGLE and hides it from NVIDIA's driver
# (see ../shared/gpu/README.md: l.c and fh.json there), if that file is at hand
if [ -f ../shared/gpu/l.c ]; then gcc -shared -fPIC -O2 -o $P/p2/libfh.so ../shared/gpu/l.c -ldl && cp ../shared/gpu/fh.json $P/p2/; fi
npx vite build --outDir $P/p2/dist --emptyOutDir >/dev/null
# the same without minifying: readable function names in the probe's CPU profiles
npx vite build --minify false --outDir $P/p2/dist-names --emptyOutDir >/dev/null
cp scripts/gpu/chromium-probe.py $P/p2/probe.py
cp scripts/gpu/chromium-run.sh $P/p2/run.sh
# the shipped text of the file the probe edits in the page (the edit -> frame figure)
cp shaders/techniques/triplanar.glsl $P/p2/
du -sh $P/p1 $P/p2
