#!/usr/bin/env bash
# render_dom.sh FILE.html PROFILE_DIR: the DOM headless Chromium renders from FILE (no
# network: the page must be self-contained), on stdout. PROFILE_DIR is a fresh profile
# folder inside the build tree.
set -euo pipefail
file=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
profile=$2
rm -rf "$profile"
mkdir -p "$profile"
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "render_dom.sh: no chromium (Debian package chromium; scripts/deps installs it)" >&2
  exit 2
fi
# No network at all: background services off, and every host resolves nowhere.
exec timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --host-resolver-rules="MAP * ~NOTFOUND" --user-data-dir="$profile" \
  --dump-dom "file://$file" 2>/dev/null
