#!/usr/bin/env python3
"""The rules of the abstract model a counterexample trace takes, named as the
conformance monitor counts them (sim::conformance_rule_name: the step kind,
then the outcome: "stall:Docking", "see-beacon:lost",
"receive-docking-ready:phantom:not-in-position", ...). Read from each step's
words, which the model writes from the step's label (model/src/describe.cpp),
its state before and its messages. A step whose words this does not know is
named "?" plus its words, so that a new rule shows up rather than hides.

    bench/trace_rules.py TRACE.json ...    one line per trace: its rules
"""
import json
import re
import sys

LOSSES = re.compile(r"(^copy-lost:|:lost$|:lost:|:link-lost)")


def is_loss(rule):
    """A lost message (IR, or MSG-NewRobotAttached on the bus: link-lost): the conformance monitor cannot
    see one (the witness path takes the delivered copy)."""
    return bool(LOSSES.search(rule))


def _lost(step, kind):
    return any(m.get("kind") == kind and not m.get("delivered", True) for m in step.get("messages", []))


def _state(words):
    """'Docking (locked)' -> 'Docking'; 'dead (Alignment)' -> 'Alignment'."""
    words = words.strip()
    m = re.match(r"dead \((\w+)", words)
    return m.group(1) if m else words.split(" ")[0]


def _free_rule(step):
    ev, before = step["event"], step.get("before", "")
    suffix = ""
    if "; also heard on" in ev:
        suffix += ":crosstalk"
    if "a copy of its repeated message is still in flight" in ev:
        suffix = ":stale" + suffix
    m = re.match(r"a copy of (\S+) (was lost|for .* was heard on .* and ignored)", ev)
    if m:
        return "copy-lost:%s%s" % (m.group(1), ":crosstalk" if "ignored" in ev else "")
    if ev.startswith("died"):
        return "die:" + _state(before)
    if ev.startswith("docking completed"):
        return "sense-lock:" + _state(before)
    if ev.startswith("gave up docking"):  # the controller's stuck-docking give-up, a rule of the model
        return "give-up"
    if ev.startswith("stalled"):
        return "stall:" + _state(before) + suffix
    table = [
        ("lost the beacon", "lose-beacon", None),
        ("heard MSG-Recruitment", "hear-recruitment", None),
        ("beacon of", "see-beacon", "MSG-InRange"),
        ("aligned with", "align", "MSG-DockingReady"),
        ("heard MSG-Expelling", "hear-expelling", None),
        ("no MSG-Recruitment any more", "leave-locate", None),
        ("recover done", "recover", None),
        (" granted its face to this robot", "grant", "MSG-Grant"),
        (" acknowledged the release of", "receive-release", None),
    ]
    for words, rule, message in table:
        if ev.startswith(words) or (words.startswith(" ") and words in ev):
            lost = ":lost" if message and _lost(step, message) else ""
            return rule + lost + suffix
    return None


def _organism_rule(step):
    ev = step["event"]
    if ev.startswith("recruitment required"):
        return "start-recruitment"
    if "MSG-InRange received" in ev or "a stale copy of MSG-InRange received" in ev:
        return "receive-in-range"
    if ev.startswith("timer T ran out"):
        return "timer-expires"
    if ev.startswith("nothing heard from the grantee"):
        return "grant-timeout"
    if ev.startswith("MSG-DockingReady received"):
        rule = "receive-docking-ready"
        if "the lock failed to close" in ev:
            rule += ":lock-failed"
        if "the lock closed on no robot" in ev:
            rule += ":phantom"
        if "(nobody was in the docking position)" in ev:
            rule += ":not-in-position"
        if re.search(r"free robots? pushed out", ev):
            rule += ":pushed"
        if "MSG-NewRobotAttached lost" in ev:
            rule += ":link-lost"
        return rule
    if ev.startswith("organism info received"):
        return "receive-info"
    if ev.startswith("organism info lost"):
        return "receive-info:lost"
    return None


def step_rule(step):
    rule = _free_rule(step) if step.get("robot", "").startswith("f") else _organism_rule(step)
    if rule is None:  # an organism robot's copy lost, or words this does not know
        rule = _free_rule(step) or _organism_rule(step)
    return rule or "?" + step["event"]


def rules_of(trace):
    return [step_rule(s) for s in trace.get("steps", [])]


def main(paths):
    for path in paths:
        with open(path) as f:
            print("%s: %s" % (path, ", ".join(rules_of(json.load(f)))))


if __name__ == "__main__":
    main(sys.argv[1:])
