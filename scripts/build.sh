#!/usr/bin/env bash
# Builds the wasm package with the profile and into the folder named in wasm-pack.toml ([build]),
# using only the tools on PATH (nothing is downloaded): cargo, wasm-bindgen, wasm-opt.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"
read -r TARGET OUT_DIR PROFILE < <(python3 - <<'PY'
import tomllib
b = tomllib.load(open("wasm-pack.toml", "rb"))["build"]
print(b["target"], b["out-dir"], b["profile"])
PY
)
# wasm-opt's arguments for the profile, from Cargo.toml's [package.metadata.wasm-pack.profile.*]
# (custom for a profile of our own, as wasm-pack reads them).
mapfile -t WASM_OPT_ARGS < <(python3 - "$PROFILE" <<'PY'
import sys, tomllib
name = sys.argv[1]
prof = tomllib.load(open("Cargo.toml", "rb"))["package"]["metadata"]["wasm-pack"]["profile"]
key = name if name in ("dev", "release", "profiling") else "custom"
print("\n".join(prof[key]["wasm-opt"]))
PY
)
case "$PROFILE" in
  dev) CARGO_PROFILE=(); PROFILE_DIR=debug ;;
  release) CARGO_PROFILE=(--release); PROFILE_DIR=release ;;
  *) CARGO_PROFILE=(--profile "$PROFILE"); PROFILE_DIR="$PROFILE" ;;
esac
# The three steps of `wasm-pack build`, with one difference: the library is linked as a
# cdylib alone (`cargo rustc --crate-type cdylib`). Cargo.toml's crate-type is
# ["cdylib", "rlib"] for the native tests and the CLI, and with an rlib among the crate
# types cargo does not run the profile's LTO (rust-lang/cargo#9672); wasm-pack build cannot
# pass --crate-type. Linked alone, the module is about 13 % smaller gzipped
# (docs/architecture.md "Size budget"). The glue (wheel_polygon.js, .d.ts) is wasm-bindgen's
# own, byte for byte what wasm-pack writes; wasm-pack stays the browser-test runner.
echo "[build] cargo rustc --lib --crate-type cdylib ${CARGO_PROFILE[*]} --target wasm32-unknown-unknown; wasm-bindgen --target $TARGET; wasm-opt ${WASM_OPT_ARGS[*]}"
cargo rustc --locked --quiet --lib --crate-type cdylib "${CARGO_PROFILE[@]}" --target wasm32-unknown-unknown
mkdir -p "$OUT_DIR"
wasm-bindgen --target "$TARGET" --out-dir "$OUT_DIR" "target/wasm32-unknown-unknown/$PROFILE_DIR/wheel_polygon.wasm"
wasm-opt "${WASM_OPT_ARGS[@]}" "$OUT_DIR/wheel_polygon_bg.wasm" -o "$OUT_DIR/wheel_polygon_bg.wasm"
printf '*' > "$OUT_DIR/.gitignore"
WASM="$OUT_DIR/wheel_polygon_bg.wasm"
# gzip -9 of stdin: no file name in the header. (The page test's budget check uses Node's
# zlib at level 9, which gives about 1.5 % more for this module.)
echo "[build] $WASM: $(stat -c %s "$WASM") bytes, $(gzip -9c < "$WASM" | wc -c) bytes gzipped"
# The docs the page links to, served beside it (www/docs is generated, not in git).
rm -rf www/docs && mkdir -p www/docs && cp docs/*.md www/docs/
# The service worker's list: every file the page, its Workers and the docs viewer load,
# and a build id from their contents, so a changed file makes a new cache (www/sw.js).
python3 - <<'PY'
import hashlib, json, pathlib
www = pathlib.Path("www")
skip = {"sw.js", "pkg/precache.js", "pkg/.gitignore"}
files = sorted(p.relative_to(www).as_posix() for p in www.rglob("*")
               if p.is_file() and not p.name.endswith(".d.ts"))
files = [f for f in files if f not in skip]
h = hashlib.sha256()
for f in files:
    h.update(f.encode() + b"\0" + (www / f).read_bytes() + b"\0")
h.update((www / "sw.js").read_bytes())
build = h.hexdigest()[:16]
(www / "pkg" / "precache.js").write_text(
    "// Written by scripts/build.sh: the build's id and the files the service worker keeps.\n"
    f"self.PRECACHE = {json.dumps({'build': build, 'files': files}, indent=1)};\n")
print(f"[build] www/pkg/precache.js: build {build}, {len(files)} files")
PY
