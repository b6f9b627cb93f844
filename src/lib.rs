//! wheel-polygon's WebAssembly module: the thin wasm-bindgen edge the page, its
//! Workers and embedding pages call. It converts JavaScript values to the
//! application layer's types and back (`wheel-polygon-app`), which calls the
//! physics core (`wheel-polygon-core`); it holds no defaults, ranges or physics
//! of its own. Natively the crate is empty: the command line is `wheel-polygon-cli`.

#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(all(test, target_arch = "wasm32"))]
mod browser_tests;
