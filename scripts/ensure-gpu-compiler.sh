#!/usr/bin/env bash
# Makes sure Mesa's freedreno ir3 compiler (`ir3_compiler`, the shader compiler of Mesa's driver for
# Qualcomm Adreno GPUs) is built for `bench --only cost`'s Adreno 630 counts and their test. No GPU
# is needed: the tool compiles GLSL to the GPU's instructions on the CPU.
#
# Source: Debian bookworm's Mesa 22.3.6 (the orig tarball in Debian's pool, checked by its SHA-256),
# with scripts/mesa-ir3-cmdline.patch applied to the tool's command line: GLSL ES 3.00 input (the tool
# asks for a version "310" that its own GLSL front end does not accept), a binding per sampler
# (the standalone linker assigns no uniform storage), and no NIR dumps on stdout. Only the
# `ir3_compiler` target is built (about 2.5 min on 2 cores).
#
# Where: $STRUCTURAL_COLOR_IR3_COMPILER if set, else ${XDG_CACHE_HOME:-$HOME/.cache}/structural-color/
# mesa-22.3.6-ir3/ir3_compiler (bench-cost-adreno.ts looks in the same places).
set -euo pipefail
VERSION=22.3.6
SHA256=737cb8e5d380ce1a0ad01fb8b74db7f27303435c353e753d2302e8cf3927bad2
URL="http://deb.debian.org/debian/pool/main/m/mesa/mesa_${VERSION}.orig.tar.gz"
here="$(cd "$(dirname "$0")" && pwd)"
cache="${XDG_CACHE_HOME:-$HOME/.cache}/structural-color/mesa-${VERSION}-ir3"
target="${STRUCTURAL_COLOR_IR3_COMPILER:-$cache/ir3_compiler}"
patchsum="$(sha256sum "$here/mesa-ir3-cmdline.patch" | cut -c1-16)"
# rebuilt when the patch changes
if [ -x "$target" ] && [ "$(cat "$target.patch-sum" 2>/dev/null)" = "$patchsum" ]; then exit 0; fi

debs=(meson ninja-build python3-mako flex bison pkg-config zlib1g-dev libexpat1-dev libdrm-dev curl patch gcc g++)
missing=()
for d in "${debs[@]}"; do dpkg-query -W -f='${Status}' "$d" 2>/dev/null | grep -q "install ok installed" || missing+=("$d"); done
if [ ${#missing[@]} -gt 0 ]; then bash "$here/apt-install.sh" "building Mesa's ir3_compiler for the shader-cost bench" "${missing[@]}"; fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "Building Mesa ${VERSION}'s ir3_compiler into $target (about 3 min)..." >&2
curl -fsSL --retry 3 -o "$work/mesa.tar.gz" "$URL"
echo "$SHA256  $work/mesa.tar.gz" | sha256sum -c --quiet -
tar xzf "$work/mesa.tar.gz" -C "$work"
src="$work/mesa-${VERSION}"
patch -s -d "$src" -p1 < "$here/mesa-ir3-cmdline.patch"
# Debian's python3 has mako (python3-mako); a python3 earlier on PATH (pyenv, a venv) may not
export PATH="/usr/bin:$PATH"
meson setup "$work/build" "$src" -Dbuildtype=release -Dgallium-drivers=freedreno -Dvulkan-drivers= \
  -Dtools=freedreno -Dplatforms= -Dglx=disabled -Degl=disabled -Dgbm=disabled -Dllvm=disabled \
  -Dvalgrind=disabled -Dlibunwind=disabled -Dgles1=disabled -Dgles2=disabled -Dzstd=disabled \
  -Dgallium-va=disabled -Dgallium-vdpau=disabled -Dgallium-xa=disabled -Dgallium-nine=false \
  -Dgallium-opencl=disabled -Dlmsensors=disabled > "$work/meson.log" 2>&1 || { tail -30 "$work/meson.log" >&2; exit 1; }
ninja -C "$work/build" src/gallium/drivers/freedreno/ir3_compiler > "$work/ninja.log" 2>&1 || { tail -30 "$work/ninja.log" >&2; exit 1; }
mkdir -p "$(dirname "$target")"
cp "$work/build/src/gallium/drivers/freedreno/ir3_compiler" "$target"
echo "$patchsum" > "$target.patch-sum"
echo "Built $target" >&2
