#!/usr/bin/env python3
"""Inclusive instructions and call counts of named functions in a callgrind output file, summed
over their call sites (the `calls=` lines): what callgrind_annotate does not print.
Usage: callgrind_calls.py CALLGRIND_OUT SUBSTRING...  -> one line per substring: calls, Ir, Ir/call."""
import re
import sys


def main() -> int:
    path, wanted = sys.argv[1], sys.argv[2:]
    names: dict[str, str] = {}
    totals = {w: [0, 0] for w in wanted}  # calls, inclusive Ir
    cfn = None
    pending_calls = None
    events_ir = 0
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("events:"):
                events_ir = line.split()[1:].index("Ir")
            m = re.match(r"c?fn=\((\d+)\)(?: (.*))?", line)
            if m:
                key = m.group(1)
                if m.group(2):
                    names[key] = m.group(2).strip()
                if line.startswith("cfn="):
                    cfn = names.get(key, "")
                continue
            if line.startswith("calls="):
                pending_calls = int(line.split("=")[1].split()[0])
                continue
            if pending_calls is not None:
                parts = line.split()
                ir = int(parts[1 + events_ir]) if len(parts) > 1 + events_ir else 0
                for w in wanted:
                    if cfn is not None and w in cfn:
                        totals[w][0] += pending_calls
                        totals[w][1] += ir
                pending_calls = None
    for w in wanted:
        calls, ir = totals[w]
        print(f"{w}\tcalls={calls}\tIr={ir}\tIr/call={ir / calls if calls else 0:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
