#!/usr/bin/env python3
"""Aggregates bench/conformance.sh's JSON lines: per rule of the abstract
model, in how many runs physics took it (and how often), in how many the
model offered it; then every kind of missing step, with its count and a
command that reproduces it. Markdown on stdout.

    bench/conformance_table.py RUNS.jsonl [--rules-json OUT.json]

--rules-json writes the per-rule counts for tools (bench/replay_agreement.py):
format "morphcheck-conformance-rules" version 1, "runs", "taken" and
"offered" (rule -> runs), "never_taken" (offered in some run, taken in none,
and not a loss) and "unobservable" (losses, IR copies and MSG-NewRobotAttached
on the bus: a lost copy is invisible, the witness path takes the delivered
one), each sorted."""
import collections
import json
import re
import sys


def normalise(change):
    """A missing step's change without body numbers and with its faces
    named s, t, u in order of appearance: its kind."""
    parts = []
    for part in change.split("; "):
        part = re.sub(r"^body \d+: ", "", part)
        part = re.sub(r"body \d+", "a body", part)
        parts.append(part)
    text = "; ".join(sorted(parts))
    names = {}
    def face(m):
        return names.setdefault(m.group(0), "face " + "stuvwxyz"[min(len(names), 7)])
    return re.sub(r"robot \S+'s (back|left|right) face", face, text)


def is_loss(rule):
    return rule.startswith("copy-lost:") or rule.endswith(":lost") or ":lost:" in rule or ":link-lost" in rule


def rules_json(runs, taken_runs, offered_runs):
    rules = set(taken_runs) | set(offered_runs)
    return {"format": "morphcheck-conformance-rules", "version": 1, "runs": runs,
            "taken": {r: taken_runs[r] for r in sorted(taken_runs)},
            "offered": {r: offered_runs[r] for r in sorted(offered_runs)},
            "never_taken": sorted(r for r in rules if not taken_runs[r] and not is_loss(r)),
            "unobservable": sorted(r for r in rules if not taken_runs[r] and is_loss(r))}


def main(path, rules_out=None):
    runs = [json.loads(line) for line in open(path) if line.strip()]
    errors = [r for r in runs if r.get("error")]
    ok = [r for r in runs if not r.get("error")]
    taken_runs, taken_total, offered_runs = collections.Counter(), collections.Counter(), collections.Counter()
    missing = collections.defaultdict(list)
    incomplete = collections.Counter()
    changes = explained = 0
    for r in ok:
        c = r["conformance"]
        changes += c["changes"]
        explained += c["explained"]
        for rule, n in c["taken"].items():
            taken_runs[rule] += 1
            taken_total[rule] += n
        for rule in c["offered"]:
            offered_runs[rule] += 1
        for m in c["missing"]:
            missing[normalise(m["change"])].append((r["command"], m["time_s"]))
        for why in c["incomplete"]:
            incomplete[re.sub(r"^cycle \d+: ", "", why)] += 1
    if rules_out:
        with open(rules_out, "w") as f:
            json.dump(rules_json(len(ok), taken_runs, offered_runs), f, indent=1)
            f.write("\n")
    with_missing = sum(1 for r in ok if r["conformance"]["missing"])
    print(f"{len(runs)} runs ({len(errors)} refused), {changes} changes of the abstract state, "
          f"{explained} explained by the model; {with_missing} runs with a missing step\n")
    print("| rule | runs that took it | times taken | runs that offered it |")
    print("|---|---:|---:|---:|")
    for rule in sorted(set(taken_runs) | set(offered_runs)):
        print(f"| `{rule}` | {taken_runs[rule] or 'never'} | {taken_total[rule]} | {offered_runs[rule]} |")
    print("\n| missing step (what changed) | runs | first reproducer |")
    print("|---|---:|---|")
    for kind, where in sorted(missing.items(), key=lambda kv: -len(kv[1])):
        cmd, t = where[0]
        print(f"| {kind} | {len(set(c for c, _ in where))} | `{cmd}` (at {t:.1f} s) |")
    physical = [r for r in ok if r.get("physical")]
    if physical:
        violations = [(r["command"], v) for r in physical for v in r["physical"]["violations"]]
        print("\nphysical monitors (no-double-docking, no-overlap beyond %.1f cm): %d runs, %d periods, %d violations" %
              (100 * physical[0]["physical"]["overlap_tolerance_m"], len(physical),
               sum(r["physical"]["periods_checked"] for r in physical), len(violations)))
        for cmd, v in violations:
            print("- `%s`: %s at %.1f s: %s" % (cmd, v["property"], v["time_s"], v["what"]))
    if incomplete:
        print("\n| not fully checked | runs |")
        print("|---|---:|")
        for why, n in incomplete.most_common():
            print(f"| {why} | {n} |")


if __name__ == "__main__":
    args = sys.argv[1:]
    out = None
    if "--rules-json" in args:
        i = args.index("--rules-json")
        out = args[i + 1]
        del args[i:i + 2]
    main(args[0], out)
