#!/usr/bin/env bash
# Makes sure glslang (glslangValidator) and SPIRV-Tools (spirv-opt, spirv-dis) are installed for
# `bench --only cost` and its test; installed with apt (Debian's glslang-tools, spirv-tools) when absent.
set -euo pipefail
missing=()
command -v glslangValidator >/dev/null || missing+=(glslang-tools)
{ command -v spirv-opt >/dev/null && command -v spirv-dis >/dev/null; } || missing+=(spirv-tools)
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
bash "$(dirname "$0")/apt-install.sh" "the shader-cost bench and its test" "${missing[@]}"
