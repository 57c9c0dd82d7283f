"""Sums callgrind_annotate's self costs in Verilator's scheduled C++ by the
module that each statement assigns to (an `if` by the first module its
condition reads; anything else is "other"), for
scripts/verilator_callgrind.sh --by-module. Reads the annotation on
stdin; argv[1] is the clocks run."""
import collections
import re
import sys

clocks = int(sys.argv[1])
signal = re.compile(r"harris_\w*?__DOT__(\w+?)__(?:DOT|024)")
cost = collections.Counter()
for section in sys.stdin.read().split("-- Auto-annotated source: ")[1:]:
    if "DepSet" not in section.split("\n", 1)[0]:
        continue
    text, n = "", 0
    for line in section.split("\n")[1:]:
        m = re.match(r"^\s*([\d,]+|\.)\s(.*)$", line)
        if not m or "=>" in m.group(2):
            continue
        text += " " + m.group(2).strip()
        n += 0 if m.group(1) == "." else int(m.group(1).replace(",", ""))
        if not text.rstrip().endswith((";", "{", "}")):
            continue
        stmt = text.strip()
        first = signal.search(stmt)
        assigns = re.match(r"(vlSelf->)?(__Vdly\w*?__)?harris_\w*\s*=", stmt)
        module = first.group(1) if first and (assigns or stmt.startswith("if")) else "other"
        cost[module] += n
        text, n = "", 0
total = sum(cost.values())
print(f"  {'module':24} {'instructions':>14} {'a clock':>9}")
for module, k in cost.most_common():
    print(f"  {module:24} {k:14,d} {k / clocks:9.1f}")
print(f"  {'(all statements)':24} {total:14,d} {total / clocks:9.1f}")
