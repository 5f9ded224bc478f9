#!/usr/bin/env bash
# Makes sure two of Mesa's GPU shader compilers are built for `bench --only cost` and its tests:
#  - ir3_compiler: freedreno's ir3, the compiler of Mesa's driver for Qualcomm Adreno GPUs;
#  - bifrost_compiler: panfrost's, the compiler of Mesa's driver for Arm Mali Bifrost/Valhall GPUs.
# No GPU is needed: each compiles GLSL to its GPU's instructions on the CPU.
#
# Source: Debian bookworm's Mesa 22.3.6 (the orig tarball in Debian's pool, checked by its SHA-256),
# with scripts/mesa-cmdline.patch applied. The patch changes the two command-line tools and the
# standalone GLSL front end they share, not the compilers:
#  - ir3_compiler reads GLSL ES 3.00 (it asked its front end for a version "310", which the front end
#    does not accept);
#  - both give every sampler its own binding (the standalone linker assigns no uniform storage);
#  - the front end runs the GLSL IR lowerings Mesa's state tracker runs before NIR (matrix
#    operations to vectors, indexed vector writes); without them constant matrices read as zero;
#  - ir3_compiler prints no NIR dumps.
# Only the two targets are built (about 3 min on 2 cores).
#
# Where: $STRUCTURAL_COLOR_GPU_COMPILERS if set, else ${XDG_CACHE_HOME:-$HOME/.cache}/structural-color/
# mesa-22.3.6 (bench-cost-gpu.ts looks in the same places).
set -euo pipefail
VERSION=22.3.6
SHA256=737cb8e5d380ce1a0ad01fb8b74db7f27303435c353e753d2302e8cf3927bad2
URL="http://deb.debian.org/debian/pool/main/m/mesa/mesa_${VERSION}.orig.tar.gz"
here="$(cd "$(dirname "$0")" && pwd)"
dir="${STRUCTURAL_COLOR_GPU_COMPILERS:-${XDG_CACHE_HOME:-$HOME/.cache}/structural-color/mesa-${VERSION}}"
patchsum="$(sha256sum "$here/mesa-cmdline.patch" | cut -c1-16)"
# rebuilt when the patch changes
if [ -x "$dir/ir3_compiler" ] && [ -x "$dir/bifrost_compiler" ] && [ "$(cat "$dir/patch-sum" 2>/dev/null)" = "$patchsum" ]; then exit 0; fi

debs=(meson ninja-build python3-mako flex bison pkg-config zlib1g-dev libexpat1-dev libdrm-dev curl patch gcc g++)
missing=()
for d in "${debs[@]}"; do dpkg-query -W -f='${Status}' "$d" 2>/dev/null | grep -q "install ok installed" || missing+=("$d"); done
if [ ${#missing[@]} -gt 0 ]; then bash "$here/apt-install.sh" "building Mesa's shader compilers for the shader-cost bench" "${missing[@]}"; fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "Building Mesa ${VERSION}'s ir3_compiler and bifrost_compiler into $dir (about 3 min)..." >&2
curl -fsSL --retry 3 -o "$work/mesa.tar.gz" "$URL"
echo "$SHA256  $work/mesa.tar.gz" | sha256sum -c --quiet -
tar xzf "$work/mesa.tar.gz" -C "$work"
src="$work/mesa-${VERSION}"
patch -s -d "$src" -p1 < "$here/mesa-cmdline.patch"
# Debian's python3 has mako (python3-mako); a python3 earlier on PATH (pyenv, a venv) may not
export PATH="/usr/bin:$PATH"
meson setup "$work/build" "$src" -Dbuildtype=release -Dgallium-drivers=freedreno,panfrost -Dvulkan-drivers= \
  -Dtools=freedreno,panfrost -Dplatforms= -Dglx=disabled -Degl=disabled -Dgbm=disabled -Dllvm=disabled \
  -Dvalgrind=disabled -Dlibunwind=disabled -Dgles1=disabled -Dgles2=disabled -Dzstd=disabled \
  -Dgallium-va=disabled -Dgallium-vdpau=disabled -Dgallium-xa=disabled -Dgallium-nine=false \
  -Dgallium-opencl=disabled -Dlmsensors=disabled > "$work/meson.log" 2>&1 || { tail -30 "$work/meson.log" >&2; exit 1; }
ninja -C "$work/build" src/gallium/drivers/freedreno/ir3_compiler src/panfrost/bifrost_compiler > "$work/ninja.log" 2>&1 || { tail -30 "$work/ninja.log" >&2; exit 1; }
mkdir -p "$dir"
cp "$work/build/src/gallium/drivers/freedreno/ir3_compiler" "$work/build/src/panfrost/bifrost_compiler" "$dir/"
echo "$patchsum" > "$dir/patch-sum"
echo "Built $dir/ir3_compiler and $dir/bifrost_compiler" >&2
