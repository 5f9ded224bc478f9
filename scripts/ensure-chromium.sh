#!/usr/bin/env bash
# Makes sure Debian's Chromium is installed for the browser tests and `render`/`bench`.
# The browser is found at $CHROMIUM_PATH, else /usr/bin/chromium; installed with apt when absent.
set -euo pipefail
path="${CHROMIUM_PATH:-/usr/bin/chromium}"
if [ -x "$path" ]; then exit 0; fi
if [ "$(id -u)" != "0" ] && ! command -v sudo >/dev/null; then
  echo "Chromium not found at $path and not root: install it with 'apt-get install chromium fonts-liberation' or set CHROMIUM_PATH" >&2
  exit 1
fi
SUDO=""; [ "$(id -u)" != "0" ] && SUDO="sudo"
echo "Installing Debian's chromium (for the browser tests)..." >&2
$SUDO apt-get update -qq >&2
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends chromium fonts-liberation >&2
