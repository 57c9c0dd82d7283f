#!/usr/bin/env bash
# Instructions the Verilator model of each top spends evaluating one frame
# and its drain: deterministic where clocks per second are not (a shared
# machine moves those by 10 to 30 % between runs). Each top is exported
# with a one-frame testbench stimulus, built as `harris-hdl` builds its
# Verilator models (the same flags and synth/harness.cpp), and run under
# callgrind, counting only inside `eval_step` (the harness's stimulus
# parsing and output are left out). Needs verilator and valgrind.
# usage: scripts/verilator_callgrind.sh [WxH [ARCH...]]   (default 640x480, every top)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
SIZE=${1:-640x480}
shift || true
ARCHS=${*:-conventional proposed proposed-exact proposed-gated}
cargo build --release -q
BIN=$ROOT/target/release/harris-hdl
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
for A in $ARCHS; do
    TOP=harris_${A//-/_}
    "$BIN" export --arch "$A" --max-size "$SIZE" --tb-sizes "$SIZE" --frames 1 --out "$WORK/$A" --force >/dev/null
    (
        cd "$WORK/$A"
        verilator --cc --exe --build -O3 -j 2 --top-module "$TOP" -Wno-fatal -Wno-lint -Wno-style \
            --Mdir obj -o sim -MAKEFLAGS "OPT_FAST=-O2 OPT_SLOW=-O0 OPT_GLOBAL=-O2" \
            -CFLAGS "-DTOP_HEADER='\"V$TOP.h\"' -DTOP_CLASS=V$TOP" "$TOP.v" "$ROOT/synth/harness.cpp" >build.log 2>&1
    )
    valgrind --tool=callgrind --callgrind-out-file="$WORK/$A.cg" --collect-atstart=no \
        '--toggle-collect=*eval_step*' "$WORK/$A/obj/sim" "$WORK/$A/stimulus_$TOP.hex" 1000000 200 0 1 \
        >/dev/null 2>"$WORK/$A.err"
    echo "$A $(awk '/^totals:/ {print $2}' "$WORK/$A.cg") instructions"
done
