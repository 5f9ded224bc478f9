#!/usr/bin/env bash
# Installs Debian packages with apt for the ensure-* scripts:
#   bash scripts/apt-install.sh "<what they are for>" package...
# As root, or through sudo; otherwise fails naming the apt-get command to run.
set -euo pipefail
why="$1"; shift
if [ "$(id -u)" != "0" ] && ! command -v sudo >/dev/null; then
  echo "$why needs $*: not root, install with 'apt-get install $*'" >&2
  exit 1
fi
SUDO=""; [ "$(id -u)" != "0" ] && SUDO="sudo"
echo "Installing Debian's $* ($why)..." >&2
$SUDO apt-get update -qq >&2
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "$@" >&2
