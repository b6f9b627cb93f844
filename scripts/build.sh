#!/usr/bin/env bash
# Builds the release wasm package into the folder named in wasm-pack.toml ([build]),
# using only the tools on PATH (wasm-pack --mode no-install never downloads).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"
read -r TARGET OUT_DIR PROFILE < <(python3 - <<'PY'
import tomllib
b = tomllib.load(open("wasm-pack.toml", "rb"))["build"]
print(b["target"], b["out-dir"], b["profile"])
PY
)
echo "[build] wasm-pack build --$PROFILE --target $TARGET --out-dir $OUT_DIR"
wasm-pack --quiet build "--$PROFILE" --target "$TARGET" --out-dir "$OUT_DIR" --mode no-install --no-pack
WASM="$OUT_DIR/wheel_polygon_bg.wasm"
echo "[build] $WASM: $(stat -c %s "$WASM") bytes, $(gzip -9c "$WASM" | wc -c) bytes gzipped"
