#!/usr/bin/env python3
"""docs/findings.md, "Any K", both all-K engines (issue 11): for organism 1
and 2 and every shape of 2..MAX_ROBOTS robots, both strategies, the paper
and hardened variants, exclusive world, no faults, runs

  check SHAPE --engine z3 --time-limit LIMIT            (proof for every K)
  check SHAPE --free-robots any --time-limit LIMIT      (capped counter abstraction)

and, per safety property, which holds for every K and by which engine,
which is violated (and at which K), and where the two engines disagree
(one decides, the other does not) or contradict each other (one holds for
every K, the other violated: a bug, never expected). Writes one JSON line
per configuration to OUT (appending; configurations already in OUT are
skipped, so a stopped sweep resumes) and prints the tables.

  nice -n 19 bench/any_k_both.py [--z3-only] MORPHCHECK OUT [LIMIT] [MAX_ROBOTS] [SHAPES]
  bench/any_k_both.py --table OUT        (the tables only)

--z3-only: the Z3 engine only (for the findings' "which properties hold
for every K" on shapes the capped model does not decide in the limit; no
agreement is then checked, and the "any" column is "skipped").

LIMIT: seconds per run, for both engines (Z3: per property; default 10);
each run is also killed after a wall limit (12 x LIMIT + 60 s) and is then
`incomplete`. SHAPES: a comma-separated list instead of organism 1, 2 and
every shape of 2..MAX_ROBOTS robots (default 5), smallest first."""
import collections
import json
import os
import subprocess
import sys
import time

PROPS = ["no-double-docking", "no-overlap", "lock-on-sender", "shape-correct", "beacon-discipline", "no-deadlock"]
SHORT = {"no-double-docking": "ndd", "no-overlap": "nov", "lock-on-sender": "los", "shape-correct": "sc",
         "beacon-discipline": "bd", "no-deadlock": "ndl"}


def run(cmd, timeout):
    start = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "killed", time.time() - start
    try:
        return json.loads(p.stdout), p.returncode, time.time() - start
    except json.JSONDecodeError:
        return None, f"exit {p.returncode}: {p.stderr.strip()[:200]}", time.time() - start


def verdicts(doc, engine):
    """property -> (verdict, K of the violation or None)"""
    out = {}
    if doc is None:
        return out
    for v in doc["verdicts"]:
        if engine == "z3":
            k = doc["engine"]["trace_k"] if v["verdict"] == "violated" else None
        else:
            k = v.get("k")
        out[v["property"]] = (v["verdict"], k)
    return out


def sweep(binary, out, limit, max_robots, shapes, z3_only=False):
    done = set()
    if os.path.exists(out):
        for line in open(out):
            try:
                d = json.loads(line)
                done.add((d["shape"], d["variant"], d["strategy"]))
            except (json.JSONDecodeError, KeyError):
                pass
    with open(out, "a") as f:
        for shape in shapes:
            for variant in ["paper", "hardened"]:
                for strategy in ["single", "multiple"]:
                    if (shape, variant, strategy) in done:
                        continue
                    common = [binary, "check", shape, "--strategy", strategy, "--variant", variant, "--world", "exclusive",
                              "--json", "-q"]
                    z3, z3_rc, z3_s = run(common + ["--engine", "z3", "--time-limit", str(limit)], 12 * limit + 60)
                    if z3_only:
                        anyk, any_rc, any_s = None, "skipped", 0.0
                    else:
                        anyk, any_rc, any_s = run(common + ["--free-robots", "any", "--time-limit", str(limit),
                                                            "--max-memory", "2G"], 2 * limit + 60)
                    zv, av = verdicts(z3, "z3"), verdicts(anyk, "any")
                    robots = (z3 or anyk or {}).get("configuration", {}).get("robots")
                    line = {"shape": shape, "robots": robots, "variant": variant, "strategy": strategy, "limit": limit,
                            "z3": zv, "z3_rc": z3_rc, "z3_wall": round(z3_s, 2),
                            "any": av, "any_rc": any_rc, "any_wall": round(any_s, 2)}
                    f.write(json.dumps(line) + "\n")
                    f.flush()
                    bad = contradictions(line)
                    print(f"{shape} {variant} {strategy}: z3 {z3_s:.1f} s, any {any_s:.1f} s"
                          + (f"; CONTRADICTION {bad}" if bad else ""), flush=True)


def cell(line, p):
    z, zk = line["z3"].get(p, ("incomplete", None))
    a, ak = line["any"].get(p, ("incomplete", None))
    return z, zk, a, ak


def contradictions(line):
    out = []
    for p in PROPS:
        z, _, a, _ = cell(line, p)
        if {z, a} == {"holds", "violated"}:
            out.append(f"{p}: z3 {z}, any {a}")
    return out


def summary(z, zk, a, ak):
    """One cell: who decided what."""
    if z == "holds" and a == "holds":
        return "holds (both)"
    if z == "holds":
        return "holds (z3)"
    if a == "holds":
        return "holds (any)"
    if z == "violated" or a == "violated":
        k = zk if z == "violated" else ak
        who = "both" if z == a else ("z3" if z == "violated" else "any")
        return f"violated (K = {k}, {who})"
    return "unknown"


def tables(out):
    lines = []
    for line in open(out):
        try:
            lines.append(json.loads(line))
        except json.JSONDecodeError:
            pass
    orgs = [l for l in lines if l["shape"] in ("organism1", "organism2")]
    print("| shape | variant | strategy | " + " | ".join(PROPS) + " |")
    print("|---|---|---|" + "---|" * len(PROPS))
    for l in orgs:
        print(f"| {l['shape']} | {l['variant']} | {l['strategy']} | "
              + " | ".join(summary(*cell(l, p)) for p in PROPS) + " |")
    print()
    shapes = [l for l in lines if l["shape"] not in ("organism1", "organism2")]
    groups = collections.defaultdict(list)
    for l in shapes:
        groups[(l["robots"], l["variant"], l["strategy"])].append(l)
    print("Per cell: holds for every K by both engines / by Z3 only / by --free-robots any only; violated; unknown"
          " (neither decided). Shapes run in brackets.")
    print()
    print("| robots | variant | strategy | shapes | " + " | ".join(PROPS) + " |")
    print("|---|---|---|---|" + "---|" * len(PROPS))
    for key in sorted(groups, key=lambda k: (k[0] or 0, k[1], k[2])):
        ls = groups[key]
        cells = []
        for p in PROPS:
            c = collections.Counter()
            for l in ls:
                z, zk, a, ak = cell(l, p)
                if z == "holds" and a == "holds":
                    c["both"] += 1
                elif z == "holds":
                    c["z3"] += 1
                elif a == "holds":
                    c["any"] += 1
                elif "violated" in (z, a):
                    c["violated"] += 1
                else:
                    c["unknown"] += 1
            cells.append(f"{c['both']}/{c['z3']}/{c['any']}; {c['violated']}; {c['unknown']}")
        print(f"| {key[0]} | {key[1]} | {key[2]} | {len(ls)} | " + " | ".join(cells) + " |")
    print()
    dis = collections.Counter()
    contra = []
    for l in lines:
        for p in PROPS:
            z, _, a, _ = cell(l, p)
            if z != a:
                dis[(z, a)] += 1
            if {z, a} == {"holds", "violated"}:
                contra.append(f"{l['shape']} {l['variant']} {l['strategy']} {p}: z3 {z}, any {a}")
    print(f"configurations: {len(lines)}; (property, configuration) pairs where the engines differ (z3, any): "
          + ", ".join(f"{k[0]}/{k[1]}: {v}" for k, v in sorted(dis.items())))
    print(f"contradictions: {len(contra)}" + "".join("\n  " + c for c in contra))


def main():
    if sys.argv[1] == "--table":
        tables(sys.argv[2])
        return
    args = sys.argv[1:]
    z3_only = args[0] == "--z3-only"
    if z3_only:
        args = args[1:]
    binary, out = args[0], args[1]
    limit = float(args[2]) if len(args) > 2 else 10
    max_robots = int(args[3]) if len(args) > 3 else 5
    if len(args) > 4:
        shapes = args[4].split(",")
    else:
        listing = subprocess.run([binary, "shapes", "-n", str(max_robots), "--list", "-q"], capture_output=True,
                                 text=True, check=True).stdout
        rows = [l.split("\t") for l in listing.splitlines() if l.count("\t") == 4]
        # Every embeddable shape of 2..MAX_ROBOTS robots (the seed alone recruits nobody), smallest first.
        shapes = [r[0] for r in rows if set(r[0]) <= set("BLR0") and r[1] == "1"]
        shapes.sort(key=lambda s: (s.count("0"), s))
    sweep(binary, out, limit, max_robots, shapes, z3_only)
    tables(out)


if __name__ == "__main__":
    main()
