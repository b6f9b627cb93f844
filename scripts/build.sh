#!/usr/bin/env bash
# Builds the wasm package with the profile and into the folder named in wasm-pack.toml ([build]),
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
case "$PROFILE" in
  dev|release|profiling) PROFILE_ARGS=("--$PROFILE") ;;
  *) PROFILE_ARGS=(--profile "$PROFILE") ;;
esac
echo "[build] wasm-pack build ${PROFILE_ARGS[*]} --target $TARGET --out-dir $OUT_DIR"
wasm-pack --quiet build "${PROFILE_ARGS[@]}" --target "$TARGET" --out-dir "$OUT_DIR" --mode no-install --no-pack
WASM="$OUT_DIR/wheel_polygon_bg.wasm"
# gzip -9 of stdin: no file name in the header. (The page test's budget check uses Node's
# zlib at level 9, which gives about 1.5 % more for this module.)
echo "[build] $WASM: $(stat -c %s "$WASM") bytes, $(gzip -9c < "$WASM" | wc -c) bytes gzipped"
