#!/usr/bin/env bash
# Sets up whatever is missing, then runs every test: native unit, integration,
# CLI and doc tests; the wasm-bindgen tests in headless Chromium; the release
# build; and the page test (playwright-core driving Chromium on the served page).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"

echo "== native tests (cargo test)"
cargo test --workspace --locked

echo "== API docs (cargo doc, warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet

echo "== browser tests (wasm-bindgen-test in headless Chromium)"
# wasm-bindgen-test-runner finds chromedriver on PATH; timeout so a hung driver cannot stall CI.
CHROMEDRIVER="$(command -v chromedriver)" timeout 900 wasm-pack test --headless --chrome --mode no-install -- --locked --features full

echo "== release build"
bash scripts/build.sh

echo "== page test (playwright-core + Chromium)"
timeout 900 node --test --test-concurrency=1 tests/page/
