#!/usr/bin/env bash
# Installs whatever is missing on a fresh machine, from the pins in wasm-pack.toml.
# Idempotent: a second run only checks versions.
set -euo pipefail
cd "$(dirname "$0")/.."

pin() { python3 - "$1" <<'PY'
import sys, tomllib
with open("wasm-pack.toml", "rb") as f:
    d = tomllib.load(f)
sect, key = sys.argv[1].split(".", 1)
v = d[sect][key]
print(" ".join(v) if isinstance(v, list) else v)
PY
}

WASM_PACK=$(pin tools.wasm-pack)
BINDGEN=$(pin tools.wasm-bindgen-cli)
APT=$(pin tools.apt)
export PATH="$HOME/.cargo/bin:$PATH"

say() { echo "[setup] $*"; }

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding rust target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi

if ! command -v wasm-pack >/dev/null || [ "$(wasm-pack --version | awk '{print $2}')" != "$WASM_PACK" ]; then
  say "installing wasm-pack $WASM_PACK (about 3 minutes)"
  cargo install wasm-pack --version "$WASM_PACK" --locked
fi

if ! command -v wasm-bindgen >/dev/null || [ "$(wasm-bindgen --version | awk '{print $2}')" != "$BINDGEN" ]; then
  say "installing wasm-bindgen-cli $BINDGEN (about 4 minutes)"
  # without --locked: with it, resolution fails on a dependency the registry lacks
  cargo install wasm-bindgen-cli --version "$BINDGEN" --force
fi

missing=""
for p in $APT; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  say "installing Debian packages:$missing"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing
fi

# npm tools (binaryen's wasm-opt, playwright-core) from the committed lock file
if [ ! -x node_modules/.bin/wasm-opt ] || [ ! -d node_modules/playwright-core ] \
   || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "installing npm packages (binaryen, playwright-core)"
  npm ci --no-audit --no-fund --loglevel=error
fi
say "tools ready: $(wasm-pack --version), $(wasm-bindgen --version), wasm-opt $(node_modules/.bin/wasm-opt --version | awk '{print $3}'), $(chromium --version 2>/dev/null | head -1)"
