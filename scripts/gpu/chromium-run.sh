#!/bin/bash
# Second device call of the Chromium attempt (see chromium-prepare.sh): join the two halves (the first
# was copied to ~/gp by the first call), unpack, and probe each flag set.
set -u
G=$HOME/gp; mkdir -p $G $OUT
cd $G || exit 9
[ -f chromium.xz.part.aa ] || { echo "MACHINE NOT WARM: part aa missing"; exit 9; }
R=$OLDPWD
cat chromium.xz.part.aa $R/.gpuprobe/p2/chromium.xz.part.ab | python3 -c "import lzma,shutil,sys;shutil.copyfileobj(lzma.open(sys.stdin.buffer),open('chromium','wb'))" && chmod +x chromium
python3 -c "import tarfile;tarfile.open('$R/.gpuprobe/p2/rest.tar.xz').extractall('$G')"
mkdir -p lay && cp $R/.gpuprobe/p2/libfh.so $R/.gpuprobe/p2/fh.json lay/
for f in $R/.gl/*.deb; do dpkg -x $f /; done; ldconfig
N=/usr/local/nvidia/share
VKJ=$(ls $N/vulkan/icd.d/*.json | head -1)
export __EGL_VENDOR_LIBRARY_FILENAMES=$(ls $N/glvnd/egl_vendor.d/*nvidia*.json | head -1) LD_LIBRARY_PATH=$G/lib:$G FONTCONFIG_PATH=$G HOME=/tmp
./chromium --version
timeout 500 python3 $R/.gpuprobe/p2/probe.py $R/.gpuprobe/p2/dist $OUT $G/chromium "$VKJ" $G/lay
for f in $OUT/chrome-*.err; do echo "== $f"; grep -vE "GPU stall|CONSOLE" $f | tail -5; done
