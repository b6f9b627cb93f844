#!/usr/bin/env bash
# Builds the wasm package (wasm-pack build --release) into the folder named in wasm-pack.toml
# ([build]), using only the tools on PATH (nothing is downloaded); then what wasm-pack does not
# do: the docs the page links to and the service worker's precache list.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"
read -r TARGET OUT_DIR < <(python3 - <<'PY'
import tomllib
b = tomllib.load(open("wasm-pack.toml", "rb"))["build"]
print(b["target"], b["out-dir"])
PY
)
# The module is wasm-pack's own release build: the root package is a cdylib alone, so the
# profile's LTO runs; Cargo.toml's [profile.release] is size-optimised (the native command line
# has --profile native); wasm-pack runs the pinned wasm-bindgen and wasm-opt on PATH (--mode
# no-install: nothing is downloaded) with the arguments in Cargo.toml's
# [package.metadata.wasm-pack.profile.release]. --no-pack: the page needs no package.json.
echo "[build] wasm-pack build --release --target $TARGET --out-dir $OUT_DIR"
wasm-pack --quiet build --release --target "$TARGET" --mode no-install --no-pack --out-dir "$OUT_DIR" . -- --locked
# The second module: the same crate with the `full` feature (the solving handles and Worker
# jobs, the whole API for embedding pages), in the folder's full/ (wasm-pack 0.15.1's
# --out-name runs wasm-opt on the default name, the first module, so the name stays).
echo "[build] wasm-pack build --release --target $TARGET --out-dir $OUT_DIR/full -- --features full"
wasm-pack --quiet build --release --target "$TARGET" --mode no-install --no-pack --out-dir "$OUT_DIR/full" . -- --locked --features full
printf "*" > "$OUT_DIR/.gitignore"
# gzip -9 of stdin: no file name in the header. (The page test's budget check uses Node's
# zlib at level 9, which gives about 1.5 % more for these modules.)
for WASM in "$OUT_DIR/wheel_polygon_bg.wasm" "$OUT_DIR/full/wheel_polygon_bg.wasm"; do
  echo "[build] $WASM: $(stat -c %s "$WASM") bytes, $(gzip -9c < "$WASM" | wc -c) bytes gzipped"
done
# The docs the page links to, served beside it (www/docs is generated, not in git).
rm -rf www/docs && mkdir -p www/docs && cp docs/*.md www/docs/
# The service worker's list: every file the page, its Workers and the docs viewer load,
# and a build id from their contents, so a changed file makes a new cache (www/sw.js).
python3 - <<'PY'
import hashlib, json, pathlib
www = pathlib.Path("www")
skip = {"sw.js", "pkg/precache.js", "pkg/.gitignore", "pkg/full/.gitignore"}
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
