#!/usr/bin/env python3
"""Cross-judge agreement: two checkers' verdicts on the same grasps of one run.

An experiment whose `checker:` is a list (docs/experiments.md) judges the same best `top_n`
grasps of every synthesiser with every checker, and writes each checker's checks to
`verdicts.<label>` of the record. This script pairs the checks of two labels rank by rank and
prints, per synthesiser, the agreement with its Wilson 95 % interval, each judge's success rate,
the confusion matrix (A success/fail x B success/fail), the outcome pairs, and the disagreeing
cases (experiment, scene, trial, synthesiser, rank) in Markdown.

  nice -n 5 build/bin/graspbench run experiments/judge_agreement.yaml --out results/judges --overwrite
  python3 plugins/checker/wrench_check/tools/judge_agreement.py results/judges/results.jsonl
"""
import argparse
import collections
import json
import sys


def wilson(k, n, z=1.96):
    """Wilson 95 % score interval of k successes in n trials, in percent."""
    if n == 0:
        return (0.0, 100.0)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * ((p * (1 - p) / n + z * z / (4 * n * n)) ** 0.5) / (1 + z * z / n)
    return (100 * max(0.0, centre - half), 100 * min(1.0, centre + half))


def pct(k, n):
    lo, hi = wilson(k, n)
    return "%.0f %% [%.0f, %.0f]" % (100.0 * k / n if n else 0.0, lo, hi)


def fmt(v):
    return "-" if v is None else "%.3g" % v


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results", help="results.jsonl of a run with both checkers in its checker list")
    ap.add_argument("--a", default="bullet_check", help="label of the first judge")
    ap.add_argument("--b", default="wrench_check", help="label of the second judge")
    a = ap.parse_args()
    table = collections.defaultdict(collections.Counter)
    outcomes = collections.defaultdict(collections.Counter)
    disagreements = []
    for line in open(a.results):
        r = json.loads(line)
        verdicts = r.get("verdicts", {})
        if a.a not in verdicts or a.b not in verdicts:
            continue
        syn = r["synthesizer"]
        checks_b = {c["rank"]: c for c in verdicts[a.b].get("checks", [])}
        for ca in verdicts[a.a].get("checks", []):
            cb = checks_b.get(ca["rank"])
            if cb is None or ca.get("status") != "ok" or cb.get("status") != "ok":
                continue
            sa, sb = ca["outcome"] == "success", cb["outcome"] == "success"
            table[syn][(sa, sb)] += 1
            outcomes[syn][(ca["outcome"], cb["outcome"])] += 1
            if sa != sb:
                disagreements.append((r["experiment"], r["scene"], r["trial"], syn, ca, cb))
    if not table:
        sys.exit("%s: no record has verdicts of both '%s' and '%s'" % (a.results, a.a, a.b))
    A, B = a.a, a.b
    print("| synthesiser | grasps | agreement [Wilson 95 %%] | %s success | %s success "
          "| both success | %s only | %s only | both fail |" % (A, B, A, B))
    print("|---|---|---|---|---|---|---|---|---|")
    total = collections.Counter()
    for syn, c in sorted(table.items()):
        total.update(c)
    for syn, c in sorted(table.items()) + [("all", total)]:
        n = sum(c.values())
        agree = c[(True, True)] + c[(False, False)]
        print("| %s | %d | %s | %s | %s | %d | %d | %d | %d |" % (
            syn, n, pct(agree, n), pct(c[(True, True)] + c[(True, False)], n),
            pct(c[(True, True)] + c[(False, True)], n), c[(True, True)], c[(True, False)],
            c[(False, True)], c[(False, False)]))
    print()
    print("| synthesiser | %s outcome | %s outcome | grasps |" % (A, B))
    print("|---|---|---|---|")
    for syn, c in sorted(outcomes.items()):
        for (oa, ob), n in sorted(c.items()):
            print("| %s | %s | %s | %d |" % (syn, oa, ob, n))
    print()
    print("| experiment | scene | trial | synthesiser | rank | %s | %s | slip_m | contacts (%s) "
          "| epsilon_l1 | epsilon_linf | min_load_margin_n |" % (A, B, B))
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for exp, scene, trial, syn, ca, cb in disagreements:
        v = cb.get("diagnostics", {}).get("values", {})
        print("| %s | %s | %d | %s | %d | %s | %s | %s | %s | %s | %s | %s |" % (
            exp, scene, trial, syn, ca["rank"], ca["outcome"], cb["outcome"], fmt(ca.get("slip_m")),
            cb.get("contact_count", "-"), fmt(v.get("epsilon_l1")), fmt(v.get("epsilon_linf")),
            fmt(v.get("min_load_margin_n"))))


if __name__ == "__main__":
    main()
