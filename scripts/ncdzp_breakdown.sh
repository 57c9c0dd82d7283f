#!/usr/bin/env bash
# Where NCDZP's gate-level power goes, grouped by what the signals do: the
# README's table "Where NCDZP's power goes". Runs `harris-hdl power
# --breakdown --json` on one image and sums NCDZP's signals into six groups
# by name, with each group's share of clock pins (signals named `(clock)`,
# `.clock`, `clock (logic)`).
#   scripts/ncdzp_breakdown.sh [IMAGE] [ARCH]
#   (default ../shared/data/oxford-affine/bikes/img1.png, proposed; 640 x 480)
set -euo pipefail
cd "$(dirname "$0")/.."
img=${1:-../shared/data/oxford-affine/bikes/img1.png}
arch=${2:-proposed}
cargo build --release -q
./target/release/harris-hdl power "$img" --size 640x480 --arch "$arch" --level gate --breakdown --json |
python3 -c '
import json, re, sys
stage = json.load(sys.stdin)["results"][0]["gate"]["stages"]["ncdzp"]
groups = [
    ("NC path registers nc, pair (column sums, their running pair sums, q)", r"ncdzp: (nc|pair)[.$ ]"),
    ("the lookahead: six differences d0..d5 and the column sums", r"lookahead: "),
    ("q multiplier: its DSP input pins, its factors and product", r"ncdzp: mul_q"),
    ("q <= t, the frame maximum, the pruned count, the threshold", r"ncdzp: (nc_cur|first|lo_carry|count|thr|stat|mul_t)\b"),
    ("the held pixel column (HeldColumn)", r"held: "),
    ("slot flags, output column and tag, control", r"ncdzp: "),
]
mw = [0.0] * len(groups)
clock = [0.0] * len(groups)
for s in stage["signals"]:
    k = next(i for i, (_, rx) in enumerate(groups) if re.match(rx, s["name"]))
    mw[k] += s["mw"]
    if re.search(r"\(clock\)|\.clock\b|clock \(logic\)", s["name"]):
        clock[k] += s["mw"]
total = stage["mw"]
print(f"NCDZP {total:.3f} mW (signals {sum(mw):.3f})")
print("| part of NCDZP | mW | share | of it clock pins |")
print("|---|---:|---:|---:|")
# The catch-all group last in matching, fourth in the table.
for k in (0, 1, 2, 5, 3, 4):
    (name, _), m, c = groups[k], mw[k], clock[k]
    print(f"| {name} | {m:.3f} | {100 * m / total:.0f} % | {100 * c / m if m else 0:.0f} % |")
'
