#!/usr/bin/env python3
"""Tables of docs/findings.md, "Any K", from bench/any_k_findings.sh's JSON lines.

Per organism: one row per variant and strategy, a cell per safety property.
Per shape size: per variant and property, how many shapes hold for every K,
are violated at some K, are inconclusive or incomplete."""
import collections
import json
import sys

PROPS = ["no-double-docking", "no-overlap", "lock-on-sender", "shape-correct", "beacon-discipline", "no-deadlock"]


def cell(v):
    if v["verdict"] == "violated":
        return f"violated (K = {v['k']})"
    return v["verdict"]


def main(path):
    docs = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line:
                try:
                    docs.append(json.loads(line))
                except json.JSONDecodeError:
                    pass  # a run that printed nothing (bad input or killed)
    organisms = [d for d in docs if d["configuration"]["shape"] in ("organism1", "organism2")]
    print("| shape | variant | strategy | " + " | ".join(PROPS) + " | capped states |")
    print("|---|---|---|" + "---|" * len(PROPS) + "---|")
    for d in organisms:
        c = d["configuration"]
        by = {v["property"]: v for v in d["verdicts"]}
        cells = [cell(by[p]) if p in by else "-" for p in PROPS]
        print(f"| {c['shape']} | {c['variant']} | {c['strategy']} | " + " | ".join(cells) + f" | {d['capped']['states']} |")
    print()
    counts = collections.defaultdict(collections.Counter)
    shapes = collections.Counter()
    for d in docs:
        c = d["configuration"]
        if c["shape"] in ("organism1", "organism2"):
            continue
        key = (c["robots"], c["variant"], c["strategy"])
        shapes[key] += 1
        for v in d["verdicts"]:
            counts[key + (v["property"],)][v["verdict"]] += 1
    print("| robots | variant | strategy | shapes | " + " | ".join(PROPS) + " |")
    print("|---|---|---|---|" + "---|" * len(PROPS))
    for key in sorted(shapes):
        cells = []
        for p in PROPS:
            n = counts[key + (p,)]
            cells.append(f"{n['holds']} / {n['violated']} / {n['inconclusive']} / {n['incomplete']}")
        print(f"| {key[0]} | {key[1]} | {key[2]} | {shapes[key]} | " + " | ".join(cells) + " |")
    print()
    print("Cells of the second table: shapes where the property holds for every K / is violated at some K / "
          "inconclusive / incomplete.")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "any_k.jsonl")
