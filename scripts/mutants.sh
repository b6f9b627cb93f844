#!/usr/bin/env bash
# Mutation testing of the physics core with cargo-mutants (docs/testing.md).
#
#   bash scripts/mutants.sh --list                 # the core's mutants (about 2,700)
#   bash scripts/mutants.sh --shard 0/12           # a round-robin 1/12 sample (about 230 mutants, 2-3 h on 2 cores)
#   bash scripts/mutants.sh --shard 1/12 ...       # the next sample, and so on to 11/12
#   git diff main > /tmp/d && bash scripts/mutants.sh --in-diff /tmp/d   # what a change touched
#   bash scripts/mutants.sh --iterate              # again, skipping what the last run caught
#
# The core's files, the profile and the timeout are in .cargo/mutants.toml. Results
# go to mutants.out/ (git-ignored): caught.txt, missed.txt, timeout.txt, unviable.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v cargo-mutants >/dev/null; then
    cargo install cargo-mutants --locked --version 27.1.0
fi
# mold links the 25 test binaries of each mutant faster when it is there (apt install mold).
if command -v mold >/dev/null; then
    export RUSTFLAGS="${RUSTFLAGS:-} -C link-arg=-fuse-ld=mold"
fi
exec cargo mutants --workspace --sharding round-robin "$@"
