#!/usr/bin/env python3
"""The agreement table (issue 26): for each counterexample the model's
verdict (violated, the property), the replay's outcome, and whether physics
takes every rule the trace uses, by the per-rule table of a conformance
bench (bench/conformance_table.py --rules-json).

A trace "uses only physical rules" when each of its rules was taken in some
conformance run, is a loss (IR and bus losses are injected physically under
their fault; the monitor cannot see a lost copy), or is named with
--physical (a rule a test shows physics takes, e.g. die:Docking, which the
bench's rate of deaths does not reach). Otherwise it uses a rule physics
never took (offered in the runs, never taken) or one the runs never offered
("unmeasured": under a fault the bench does not run, e.g. jostle).

    bench/replay_agreement.py RULES.json [--sweeps DIR] [--findings FILE.jsonl] [--physical R1,R2]

--sweeps: the directory bench/replay_agreement.sh fills (each sweep's JSON
k*.json and its traces tr-k*/); --findings: bench/replay_findings.sh's
outcomes.jsonl (one replay per line, with its trace). Markdown on stdout:
the table per K and world, then every disagreement (only physical rules,
not reproduced) with the step and the cause the replay names, then the
reproductions that use a never-taken rule."""
import collections
import glob
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from trace_rules import is_loss, rules_of  # noqa: E402

VERDICTS = ["reproduced", "reproduced with named settings", "not reproduced", "error"]


def classify(rules, table, physical):
    taken = table["taken"]
    never = sorted({r for r in rules if r in table["never_taken"] and r not in physical})
    unmeasured = sorted({r for r in rules if r not in taken and r not in table["never_taken"] and not is_loss(r)
                         and r not in physical and r not in table["unobservable"]})
    if never:
        return "never-taken", never
    if unmeasured:
        return "unmeasured", unmeasured
    return "physical", []


def sweep_outcomes(sweeps):
    """(row key, outcome, trace path) for every replayed counterexample of the sweeps."""
    for path in sorted(glob.glob(os.path.join(sweeps, "k*.json"))):
        try:
            j = json.load(open(path))
        except ValueError:
            print("unreadable:", path, file=sys.stderr)
            continue
        traces = {}
        for c in j.get("cases", []):
            if c.get("trace_file"):
                cfg = c["configuration"]
                traces[(c["sequence"], cfg["strategy"], cfg["variant"], cfg["world"], cfg["free_robots"],
                        cfg["faults"])] = c["trace_file"]
        for o in j.get("replay", {}).get("outcomes", []):
            inst = o.get("configuration", {}).get("instance", {})
            key = (inst.get("sequence"), inst.get("strategy"), inst.get("variant"), inst.get("world"),
                   inst.get("free_robots"), inst.get("faults"))
            yield (inst.get("free_robots", "?"), inst.get("world", "?")), o, traces.get(key)


def finding_outcomes(path):
    for line in open(path):
        if line.strip():
            r = json.loads(line)
            yield (r["id"], r.get("configuration", {}).get("instance", {}).get("world", "")), r, r["trace_file"]


def cause(o):
    if o.get("verdict", o.get("outcome")) == "error":
        return "error: " + o.get("error", "")
    return "step %s: %s | rule: %s" % (o.get("diverged_step"), o.get("physics", ""), o.get("world_rule", ""))


def short_rule(o):
    rule = o.get("world_rule", o.get("error", "?"))
    return rule.split(" (")[0] if not rule.startswith("none of model.md") else "model: " + rule.split(": ", 1)[-1][:70]


def table_of(items, table, physical, label):
    rows = collections.OrderedDict()
    disagree, reproduced_never = [], []
    permissive = collections.Counter()
    never_used = collections.Counter()
    for key, o, trace in items:
        verdict = o.get("verdict", o.get("outcome"))
        if trace is None or not os.path.exists(trace):
            kind, which = "no trace", []
        else:
            kind, which = classify(rules_of(json.load(open(trace))), table, physical)
        for rule in which:
            never_used[(kind, rule, verdict)] += 1
        r = rows.setdefault(key, collections.Counter())
        r["n"] += 1
        r[(verdict, kind)] += 1
        inst = o.get("configuration", {}).get("instance", {})
        what = "%s %s %s %s K=%s %s %s" % (o.get("case", o.get("id", "")), inst.get("strategy", ""),
                                         inst.get("variant", ""), inst.get("world", ""), inst.get("free_robots", ""),
                                         inst.get("faults", ""), o.get("property", ""))
        if kind == "physical" and verdict in ("not reproduced", "error"):
            if inst.get("world") == "permissive":
                permissive[short_rule(o)] += 1
            else:
                disagree.append((key, what, cause(o), o))
        if kind != "physical" and verdict == "reproduced":
            reproduced_never.append((key, what, ", ".join(which)))
    print("| %s | counterexamples | reproduced: physical rules only / never-taken / unmeasured | with named settings: "
          "physical / never-taken / unmeasured | not reproduced: physical / never-taken / unmeasured | errors |" % label)
    print("|---|---:|---|---|---|---:|")
    for (a, b), r in sorted(rows.items(), key=lambda kv: str(kv[0])):
        cells = []
        for v in VERDICTS[:3]:
            cells.append(" / ".join(str(r[(v, k)]) for k in ("physical", "never-taken", "unmeasured")))
        errors = sum(n for k, n in r.items() if isinstance(k, tuple) and k[0] not in VERDICTS[:3])
        print("| %s %s | %d | %s | %d |" % (a, b, r["n"], " | ".join(cells), errors))
    if never_used:
        print("\nRules physics never took (or the bench never offered), by the counterexamples that use them:")
        for (kind, rule, verdict), n in sorted(never_used.items(), key=lambda kv: -kv[1]):
            print("- `%s` (%s): %d %s" % (rule, kind, n, verdict))
    if permissive:
        print("\nPermissive world, only physical rules by name, not reproduced (its steps need no occlusion): %d, by "
              "the world rule the replay names:" % sum(permissive.values()))
        for rule, n in permissive.most_common():
            print("- %s: %d" % (rule, n))
    print("\nDisagreements (exclusive world or a finding: only physical rules, not reproduced): %d, by the cause "
          "the replay names (the first case's words in full)" % len(disagree))
    by_cause = collections.OrderedDict()
    for key, what, why, o in disagree:
        by_cause.setdefault(short_rule(o), []).append((key, what, why))
    for rule, cases in sorted(by_cause.items(), key=lambda kv: -len(kv[1])):
        print("- **%s** (%d): %s" % (rule, len(cases), cases[0][2]))
        for key, what, _ in cases:
            print("  - %s %s: %s" % (key[0], key[1], what))
    print("\nReproduced although a rule was never taken or not measured: %d" % len(reproduced_never))
    for key, what, which in reproduced_never:
        print("- %s %s: %s: %s" % (key[0], key[1], what, which))
    return rows


def main(argv):
    table = json.load(open(argv[0]))
    args = argv[1:]
    opts = {}
    while args:
        opts[args[0]] = args[1]
        args = args[2:]
    physical = set(filter(None, opts.get("--physical", "").split(",")))
    print("conformance rules: %d runs; never taken: %s; counted as physical: %s\n" %
          (table["runs"], ", ".join(table["never_taken"]) or "none", ", ".join(sorted(physical)) or "none"))
    if "--sweeps" in opts:
        table_of(list(sweep_outcomes(opts["--sweeps"])), table, physical, "K world")
    if "--findings" in opts:
        print()
        table_of(list(finding_outcomes(opts["--findings"])), table, physical, "finding world (one row per seed)")


if __name__ == "__main__":
    main(sys.argv[1:])
