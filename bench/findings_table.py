#!/usr/bin/env python3
"""Tabulates bench/findings.sh's JSON lines: one row per configuration, one
column per property, each cell the verdict and, for a violation, the length
of the shortest counterexample (V7 = violated in 7 steps; h = holds;
? = incomplete at the time limit, with no violation found)."""
import json
import sys

ORDER = ["no-double-docking", "no-overlap", "lock-on-sender", "shape-correct", "beacon-discipline", "no-deadlock"]
SHORT = {"no-double-docking": "dd", "no-overlap": "ov", "lock-on-sender": "ls", "shape-correct": "sc",
         "beacon-discipline": "bd", "no-deadlock": "dl"}


def cell(v):
    if v["verdict"] == "holds":
        return "h"
    if v["verdict"] == "violated":
        return f"V{v['trace_length']}" if v["trace_length"] is not None else "V"
    return "?"


def main(path):
    print("| shape | world | strategy | K | variant | faults | " + " | ".join(SHORT[p] for p in ORDER) + " | states |")
    print("|---" * (7 + len(ORDER)) + "|")
    for line in open(path):
        line = line.strip()
        if not line:
            continue
        d = json.loads(line)
        c = d["configuration"]
        v = {x["property"]: x for x in d["verdicts"]}
        cells = [cell(v[p]) if p in v else "-" for p in ORDER]
        states = f"{d['stats']['states']:,}" + ("" if d["exhausted"] else "+")
        print(f"| {c['shape']} | {c['world']} | {c['strategy']} | {c['free_robots']} | {c['variant']} | {c['faults']} | "
              + " | ".join(cells) + f" | {states} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "findings.jsonl")
