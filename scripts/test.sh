#!/usr/bin/env bash
# The project's test command: installs what the tests need when it is
# missing (Icarus Verilog, Verilator, Yosys, tclsh and Python's venv from
# Debian's packages), then runs the whole test suite, optimised: rust-hdl's native
# simulation is slow in debug builds. Before the tests: `cargo fmt
# --check`, clippy with every warning an error, and the documentation.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v cargo >/dev/null 2>&1; then
    echo "scripts/test.sh: cargo is not installed; install Rust (rustup) first" >&2
    exit 1
fi

missing=()
command -v iverilog >/dev/null 2>&1 || missing+=(iverilog)
command -v verilator >/dev/null 2>&1 || missing+=(verilator)
command -v yosys >/dev/null 2>&1 || missing+=(yosys)
command -v tclsh >/dev/null 2>&1 || missing+=(tcl)
# `harris-hdl timing` installs yosys and nextpnr for ECP5 from PyPI into a venv.
python3 -c 'import ensurepip, venv' >/dev/null 2>&1 || missing+=(python3-venv)
if [ ${#missing[@]} -gt 0 ]; then
    echo "scripts/test.sh: installing ${missing[*]}" >&2
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

for component in clippy rustfmt; do
    if ! cargo "${component/rustfmt/fmt}" --version >/dev/null 2>&1; then
        echo "scripts/test.sh: installing $component" >&2
        rustup component add "$component"
    fi
done

# Style, lints and documentation first: they fail fast.
cargo fmt --check
cargo clippy --release --all-targets -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --quiet
cargo test --release "$@"
