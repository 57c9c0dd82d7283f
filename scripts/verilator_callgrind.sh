#!/usr/bin/env bash
# Instructions the Verilator model of each top spends evaluating one frame
# and its drain: deterministic where clocks per second are not (a shared
# machine moves those by 10 to 30 % between runs). Each top is exported
# with a one-frame testbench stimulus, built as `harris-hdl` builds its
# Verilator models (the same flags and synth/harness.cpp), and run under
# callgrind, counting only inside `eval_step` (the harness's stimulus
# parsing and output are left out). Needs verilator and valgrind.
# With --by-module the C++ is built with -g and each top's instructions a
# clock are also summed by the module that each statement of the
# scheduled C++ assigns to (callgrind_annotate's self costs, calls left
# out; a statement that assigns no module's signal is counted as "other").
# usage: scripts/verilator_callgrind.sh [--by-module] [WxH [ARCH...]]   (default 640x480, every top)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BY_MODULE=
if [ "${1:-}" = --by-module ]; then
    BY_MODULE=-g
    shift
fi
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
            -CFLAGS "-DTOP_HEADER='\"V$TOP.h\"' -DTOP_CLASS=V$TOP $BY_MODULE" "$TOP.v" "$ROOT/synth/harness.cpp" >build.log 2>&1
    )
    valgrind --tool=callgrind --callgrind-out-file="$WORK/$A.cg" --collect-atstart=no \
        '--toggle-collect=*eval_step*' "$WORK/$A/obj/sim" "$WORK/$A/stimulus_$TOP.hex" 1000000 200 0 1 \
        >"$WORK/$A.out" 2>"$WORK/$A.err"
    echo "$A $(awk '/^totals:/ {print $2}' "$WORK/$A.cg") instructions"
    if [ -n "$BY_MODULE" ]; then
        callgrind_annotate --auto=yes --show-percs=no "$WORK/$A.cg" 2>/dev/null |
            python3 "$ROOT/scripts/callgrind_by_module.py" "$(awk '/^clocks/ {print $2}' "$WORK/$A.out")"
    fi
done
