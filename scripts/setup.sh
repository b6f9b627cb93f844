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

# Both tools are built without TLS (--no-default-features): with --mode no-install they
# never download, and the test runner talks to chromedriver over plain http on localhost.
# That drops rustls and aws-lc-sys (a C build); opt-level 1 without LTO compiles in half
# the time and is fast enough for tools that run seconds per build. Measured on 2 cores:
# wasm-pack 2m16s, wasm-bindgen-cli 3m37s -> 2m25s.
quick_install() {
  CARGO_PROFILE_RELEASE_OPT_LEVEL=1 CARGO_PROFILE_RELEASE_LTO=false \
  CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 CARGO_PROFILE_RELEASE_DEBUG=0 CARGO_INCREMENTAL=0 \
    cargo install --quiet --no-default-features "$@"
}
# The two installs one after the other (side by side they took longer here: 7.5 min against
# 4.7), in the background while the Debian and npm packages install.
need_pack=""; need_bindgen=""
if ! command -v wasm-pack >/dev/null || [ "$(wasm-pack --version | awk '{print $2}')" != "$WASM_PACK" ]; then
  need_pack=1; say "installing wasm-pack $WASM_PACK (about 2.5 minutes)"
fi
if ! command -v wasm-bindgen >/dev/null || [ "$(wasm-bindgen --version | awk '{print $2}')" != "$BINDGEN" ]; then
  need_bindgen=1; say "installing wasm-bindgen-cli $BINDGEN (about 2.5 minutes)"
fi
(
  set -e
  [ -z "$need_pack" ] || quick_install wasm-pack --version "$WASM_PACK" --locked
  # without --locked: with it, resolution fails on a dependency the registry lacks
  [ -z "$need_bindgen" ] || quick_install wasm-bindgen-cli --version "$BINDGEN" --force
) &
tools_pid=$!

missing=""
for p in $APT; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  say "installing Debian packages:$missing"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing
fi

# npm tools (binaryen's wasm-opt, playwright-core, axe-core) from the committed lock file
if [ ! -x node_modules/.bin/wasm-opt ] || [ ! -d node_modules/playwright-core ] || [ ! -d node_modules/axe-core ] \
   || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "installing npm packages (binaryen, playwright-core, axe-core)"
  npm ci --no-audit --no-fund --loglevel=error
fi
# the Debian and npm packages went in while the cargo installs ran
wait "$tools_pid"
say "tools ready: $(wasm-pack --version), $(wasm-bindgen --version), wasm-opt $(node_modules/.bin/wasm-opt --version | awk '{print $3}'), $(chromium --version 2>/dev/null | head -1)"
