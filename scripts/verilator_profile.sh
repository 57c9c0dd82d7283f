#!/usr/bin/env bash
# Where the Verilator model of a top level spends its time, by pipeline
# stage: the model is rebuilt with `--prof-cfuncs` (each always block a C++
# function of its own, named after its Verilog line), run by `harris-hdl
# bench --engine verilator` under `perf record`, and the samples of those
# functions are summed by the module their line lies in, then by the top's
# child (stage). Needs verilator, perf and python3.
#
# The shares are of the samples in the model's own functions; `-pg`'s
# `mcount`, Verilator's scheduling (`eval_nba`, `eval`) and the harness's
# stimulus parsing are listed apart. The absolute rate under profiling is
# about a quarter of the plain build's.
# usage: scripts/verilator_profile.sh [ARCH [FRAMES]]   (default proposed 30)
set -euo pipefail
cd "$(dirname "$0")/.."
ARCH=${1:-proposed}
FRAMES=${2:-30}
TOP=harris_${ARCH//-/_}
cargo build --release -q
BIN=$PWD/target/release/harris-hdl
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
export HARRIS_HDL_CACHE=$WORK/cache
# Build the plain model once (it finds the Verilog, the harness and the cache entry).
"$BIN" bench --engine verilator --arch "$ARCH" --frames 1 >/dev/null
ENTRY=$(ls -d "$HARRIS_HDL_CACHE/$TOP"-640x480-*)
(
    cd "$ENTRY"
    rm -rf prof && mkdir prof && cp "$TOP.v" harness.cpp prof/
    cd prof
    verilator --cc --exe --build -O3 -j 2 --top-module "$TOP" -Wno-fatal -Wno-lint -Wno-style \
        --prof-cfuncs --Mdir obj -o sim -MAKEFLAGS "OPT_FAST=-O2 OPT_SLOW=-O0 OPT_GLOBAL=-O2" \
        -CFLAGS "-DTOP_HEADER='\"V$TOP.h\"' -DTOP_CLASS=V$TOP" "$TOP.v" harness.cpp >build.log 2>&1
    cp obj/sim ../obj/sim
    # The cache's stamp: size and FNV-1a hash of obj/sim.
    python3 - <<'PY'
b = open("../obj/sim", "rb").read()
h = 0xcbf29ce484222325
for x in b:
    h = ((h ^ x) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
open("../complete", "w").write("obj/sim %d %016x\n" % (len(b), h))
PY
)
# The -pg build writes its call counts on exit: into the work folder, not here.
export GMON_OUT_PREFIX=$WORK/gmon
perf record -q -o "$WORK/perf.data" -F 4000 -- "$BIN" bench --engine verilator --arch "$ARCH" --frames "$FRAMES"
perf report -i "$WORK/perf.data" --comm sim --sort sym --stdio 2>/dev/null >"$WORK/report.txt"
python3 - "$ENTRY/$TOP.v" "$WORK/report.txt" "$TOP" <<'PY'
import collections, re, sys
verilog, report, top = sys.argv[1:]
starts = []
for i, line in enumerate(open(verilog).read().splitlines()):
    m = re.match(r"module\s+(\S+?)\s*\(", line)
    if m:
        starts.append((i + 1, m.group(1)))
def module(line):
    name = None
    for s, n in starts:
        if s <= line:
            name = n
    return name
stages, apart = collections.Counter(), collections.Counter()
for line in open(report):
    m = re.match(r"\s*([\d.]+)%\s+\[.\]\s+(\S+)", line)
    if not m:
        continue
    pct, sym = float(m.group(1)), m.group(2)
    at = re.search(r"__PROF__.*__l(\d+)$", sym)
    if at:
        parts = module(int(at.group(1))).split("$")
        stages[parts[1] if len(parts) > 1 else "(top level)"] += pct
    elif "mcount" in sym:
        apart["-pg's mcount"] += pct
    elif "___024root___eval" in sym:
        apart["Verilator's scheduling"] += pct
    elif "strtoull" in sym or "getline" in sym or "fgets" in sym:
        apart["the harness reading its stimulus"] += pct
total = sum(stages.values())
print(f"{top}: samples in the model's functions, by stage ({total:.1f} % of all samples)")
for name, pct in stages.most_common():
    print(f"  {name:<20} {100 * pct / total:5.1f} %")
print("apart, of all samples:")
for name, pct in apart.most_common():
    print(f"  {name:<34} {pct:5.1f} %")
PY
