#!/usr/bin/env bash
# Makes sure Debian's Chromium is installed for the browser tests and `render`/`bench`.
# The browser is found at $CHROMIUM_PATH, else /usr/bin/chromium; installed with apt when absent.
set -euo pipefail
path="${CHROMIUM_PATH:-/usr/bin/chromium}"
if [ -x "$path" ]; then exit 0; fi
if [ -n "${CHROMIUM_PATH:-}" ]; then echo "Chromium not found at CHROMIUM_PATH=$path" >&2; exit 1; fi
bash "$(dirname "$0")/apt-install.sh" "the browser tests; or set CHROMIUM_PATH" chromium fonts-liberation
