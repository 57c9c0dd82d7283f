#!/usr/bin/env bash
# Where a top's gate-level power goes: the README's tables "Where NCDZP's
# power goes" and "Where the core's power goes". Runs `harris-hdl power
# --breakdown --json` on one image (640 x 480) and sums the signals by
# name, the clock pins counted as the signals named `(clock)`, `.clock`,
# `clock (logic)`:
# - by default NCDZP's signals, in six groups by what they do, with each
#   group's share of clock pins;
# - with --core every stage's, into the stream tags (the tag pipelines,
#   `TagFields` and the nets that carry tags between stages: signals whose
#   name has `tag`), the other registers' and memories' clock pins and the
#   rest, per stage and in all.
#   scripts/power_breakdown.sh [--core] [IMAGE] [ARCH]
#   (default ../shared/data/oxford-affine/bikes/img1.png; ARCH proposed,
#   with --core conventional)
set -euo pipefail
cd "$(dirname "$0")/.."
mode=ncdzp
if [ "${1:-}" = --core ]; then
    mode=core
    shift
fi
img=${1:-../shared/data/oxford-affine/bikes/img1.png}
default_arch=proposed
[ "$mode" = core ] && default_arch=conventional
arch=${2:-$default_arch}
cargo build --release -q
./target/release/harris-hdl power "$img" --size 640x480 --arch "$arch" --level gate --breakdown --json |
python3 -c '
import json, re, sys
gate = json.load(sys.stdin)["results"][0]["gate"]
clock_pin = re.compile(r"\(clock\)|\.clock\b|clock \(logic\)")
if sys.argv[1] == "ncdzp":
    stage = gate["stages"]["ncdzp"]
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
        if clock_pin.search(s["name"]):
            clock[k] += s["mw"]
    total = stage["mw"]
    print(f"NCDZP {total:.3f} mW (signals {sum(mw):.3f})")
    print("| part of NCDZP | mW | share | of it clock pins |")
    print("|---|---:|---:|---:|")
    # The catch-all group last in matching, fourth in the table.
    for k in (0, 1, 2, 5, 3, 4):
        (name, _), m, c = groups[k], mw[k], clock[k]
        print(f"| {name} | {m:.3f} | {100 * m / total:.0f} % | {100 * c / m if m else 0:.0f} % |")
else:
    cols = ("tags, clock pins", "tags, data", "other clock pins", "the rest")
    rows = {}
    for name, stage in gate["stages"].items():
        mw = [0.0] * 4
        for s in stage["signals"]:
            pin = clock_pin.search(s["name"]) is not None
            mw[(0 if "tag" in s["name"] else 2) + (0 if pin else 1)] += s["mw"]
        rows[name] = mw
    total, arch = gate["total_mw"], gate["arch"]
    print(f"{arch}: {total:.3f} mW")
    print("| stage | mW | " + " | ".join(cols) + " |")
    print("|---|---:|" + "---:|" * len(cols))
    for name, mw in sorted(rows.items(), key=lambda r: -sum(r[1])):
        print(f"| {name} | {sum(mw):.3f} | " + " | ".join(f"{m:.3f}" for m in mw) + " |")
    sums = [sum(mw[k] for mw in rows.values()) for k in range(4)]
    print(f"| **all** | **{total:.3f}** | " + " | ".join(f"**{m:.3f}** ({100 * m / total:.0f} %)" for m in sums) + " |")
' "$mode"
