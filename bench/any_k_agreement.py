#!/usr/bin/env python3
"""The all-K engines against each other and against concrete K (issue 11,
agreement): for each configuration, `check --engine z3` (all K),
`check --free-robots any` and the explicit engine at K = 1, 2, 3, and per
safety property the contradictions that must never happen:

  - Z3 holds for every K, --free-robots any violated (or the other way round);
  - an all-K holds (either engine) and a concrete K = 1..3 that violates;
  - a Z3 all-K violation at K = k <= 3 and the explicit engine holds at k.

Incomplete, inconclusive and limited runs contradict nothing (they are counted).
Writes one JSON line per configuration to OUT (appending; configurations
already in OUT are skipped, so a stopped run resumes) and prints a summary
of this run's configurations.

  nice -n 19 bench/any_k_agreement.py MORPHCHECK OUT [LIMIT] [MAX_ROBOTS] [SHAPES]

LIMIT: Z3's --time-limit per property and --free-robots any's --time-limit
(default 20 s); each explicit run stops at 2,000,000 states. SHAPES: a
comma-separated list instead of every shape of 1..MAX_ROBOTS robots
(default 3). Configurations: both strategies, paper and hardened, both
worlds, without and with ir-loss (16 per shape)."""
import itertools
import json
import subprocess
import sys


def run(cmd, timeout):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "timeout"
    try:
        return json.loads(p.stdout), p.returncode
    except json.JSONDecodeError:
        return None, f"exit {p.returncode}: {p.stderr.strip()[:200]}"


def verdicts(doc):
    if doc is None:
        return {}
    return {v["property"]: v for v in doc["verdicts"]}


def main():
    binary, out = sys.argv[1], sys.argv[2]
    limit = float(sys.argv[3]) if len(sys.argv) > 3 else 20
    max_robots = int(sys.argv[4]) if len(sys.argv) > 4 else 3
    if len(sys.argv) > 5:
        shapes = sys.argv[5].split(",")
    else:
        listing = subprocess.run([binary, "shapes", "-n", str(max_robots), "--list", "-q"], capture_output=True,
                                 text=True, check=True).stdout
        shapes = [l.split("\t")[0] for l in listing.splitlines() if l.count("\t") == 4 and set(l.split("\t")[0]) <= set("BLR0")]
    counts = {"configurations": 0, "contradictions": 0}
    done = set()
    try:
        for l in open(out):
            try:
                d = json.loads(l)
                done.add((d["shape"], d["strategy"], d["variant"], d["world"], d["faults"]))
            except (json.JSONDecodeError, KeyError):
                pass
    except FileNotFoundError:
        pass
    with open(out, "a") as f:
        for shape, strategy, variant, world, faults in itertools.product(
                shapes, ["single", "multiple"], ["paper", "hardened"], ["exclusive", "permissive"], ["none", "ir-loss"]):
            if (shape, strategy, variant, world, faults) in done:
                continue
            common = [binary, "check", shape, "--strategy", strategy, "--variant", variant, "--world", world,
                      "--faults", faults, "--json", "-q"]
            z3, z3_rc = run(common + ["--engine", "z3", "--time-limit", str(limit)], 12 * limit + 60)
            anyk, any_rc = run(common + ["--free-robots", "any", "--time-limit", str(limit), "--max-memory", "2G"],
                               limit + 60)
            concrete = {}
            for k in (1, 2, 3):
                concrete[k] = run(common + ["--free-robots", str(k), "--max-states", "2000000", "--max-memory", "2G"],
                                  600)
            zv, av = verdicts(z3), verdicts(anyk)
            trace_k = z3["engine"]["trace_k"] if z3 else None
            problems = []
            props = sorted(set(zv) | set(av))
            for p in props:
                z = zv.get(p, {}).get("verdict")
                a = av.get(p, {}).get("verdict")
                if (z, a) in (("holds", "violated"), ("violated", "holds")):
                    problems.append(f"{p}: z3 {z}, any {a}")
                for k, (doc, _) in concrete.items():
                    e = verdicts(doc).get(p, {}).get("verdict")
                    if e == "violated" and z == "holds":
                        problems.append(f"{p}: z3 holds for every K, K = {k} violated")
                    if e == "violated" and a == "holds":
                        problems.append(f"{p}: any holds for every K, K = {k} violated")
                    if e == "holds" and z == "violated" and trace_k == k:
                        problems.append(f"{p}: z3 violated at K = {k}, explicit K = {k} holds")
            counts["configurations"] += 1
            counts["contradictions"] += 1 if problems else 0
            line = {"shape": shape, "strategy": strategy, "variant": variant, "world": world, "faults": faults,
                    "z3": {p: v["verdict"] for p, v in zv.items()}, "z3_rc": z3_rc, "z3_trace_k": trace_k,
                    "any": {p: v["verdict"] for p, v in av.items()}, "any_rc": any_rc,
                    "explicit": {k: {p: v["verdict"] for p, v in verdicts(doc).items()} for k, (doc, _) in concrete.items()},
                    "problems": problems}
            f.write(json.dumps(line) + "\n")
            f.flush()
            print(f"{shape} {strategy} {variant} {world} {faults}: {'; '.join(problems) if problems else 'no contradiction'}",
                  flush=True)
    print(json.dumps(counts))


if __name__ == "__main__":
    main()
