#!/usr/bin/env bash
# The project's test command: installs what the tests need when it is
# missing, then runs the whole test suite (optimised: rust-hdl's native
# simulation is slow in debug builds).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v cargo >/dev/null 2>&1; then
    echo "scripts/test.sh: cargo is not installed; install Rust (rustup) first" >&2
    exit 1
fi

cargo test --release "$@"
