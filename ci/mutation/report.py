"""ci/mutants' reports: report.json for tools, report.md for people (survivors with their diffs)."""

import json
from collections import Counter
from pathlib import Path


def score(results, wilson):
    counts = Counter(r["status"] for r in results)
    judged = counts["killed"] + counts["survived"]
    low, high = wilson(counts["killed"], judged)
    return counts, judged, low, high


def write_reports(out_dir: Path, head, args, population, results, healthy_seconds, wilson):
    counts, judged, low, high = score(results, wilson)
    value = counts["killed"] / judged if judged else None
    by_operator = {}
    for r in results:
        by_operator.setdefault(r["operator"], Counter())[r["status"]] += 1
    killers = Counter(b for r in results if r["status"] == "killed" for b in r.get("by", [])[:1])
    report = {
        "commit": head, "seed": args.seed, "suite": args.suite, "budget_minutes": args.budget,
        "population": population, "sampled": len(results),
        "counts": {k: counts[k] for k in ("killed", "survived", "not_compiled", "equivalent")},
        "score": value, "score_interval_95": [low, high] if judged else None,
        "healthy_seconds": healthy_seconds,
        "by_operator": {k: dict(v) for k, v in sorted(by_operator.items())},
        "killed_by": dict(killers.most_common()),
        "mutants": results,
    }
    tmp = out_dir / "report.json.tmp"
    tmp.write_text(json.dumps(report, indent=2))
    tmp.replace(out_dir / "report.json")

    summary = (f"mutation score {counts['killed']}/{judged}" + (f" = {value:.1%} (95% {low:.0%}-{high:.0%})" if judged else "") +
               f" over {len(results)} sampled of {population}: {counts['killed']} killed, {counts['survived']} survived, "
               f"{counts['not_compiled']} not compiled, {counts['equivalent']} equivalent")
    lines = [f"# Mutation testing at {head[:10]}", "", f"`ci/mutants --seed {args.seed} --suite {args.suite}`: {summary}.", "",
             "| operator | killed | survived | not compiled | equivalent |", "|---|---|---|---|---|"]
    for op, c in sorted(by_operator.items()):
        lines.append(f"| {op} | {c['killed']} | {c['survived']} | {c['not_compiled']} | {c['equivalent']} |")
    lines += ["", "## Killed by", ""] + [f"- {k}: {n}" for k, n in killers.most_common()]
    lines += ["", "## Survivors", "", "Each is a scenario or gate to add, or a line for ci/mutants-equivalent.txt with the reason.", ""]
    for r in results:
        if r["status"] == "survived":
            lines += [f"### {r['id']} ({r['operator']})", "", "```diff", r["diff"], "```", ""]
    lines += ["## Every mutant", "", "| id | outcome | where | operator | by | s |", "|---|---|---|---|---|---|"]
    for r in results:
        by = "; ".join(r.get("by", [])) or r.get("detail", "")
        lines.append(f"| {r['id']} | {r['status']} | {r['file']}:{r['line']} | {r['operator']} | {by.replace('|', '/')[:120]} | {r['seconds']} |")
    (out_dir / "report.md").write_text("\n".join(lines) + "\n")
    return summary
