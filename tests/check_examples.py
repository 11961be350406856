#!/usr/bin/env python3
"""The CI examples cannot run here, so hold them to the commands they call: every `shadowbench`
subcommand and flag they use exists (its --help lists it), every ci/ script exists and documents
each flag given to it, and each pipeline has the sharded nightly's shape: shards that upload, a
final job that merges and gates on the run group's history, and a scheduled ci/sanitize job.
Usage: check_examples.py SHADOWBENCH ROOT"""
import re
import shlex
import subprocess
import sys
from pathlib import Path

import yaml

sb, root = sys.argv[1], Path(sys.argv[2])
examples = sorted((root / "ci/examples").glob("*.yml"))
assert examples, "no examples"
errors = []
help_cache = {}


main_help = subprocess.run([sb, "--help"], capture_output=True, text=True, check=True).stdout
subcommands = set(re.findall(r"^  ([a-z]+)  ", main_help.split("Subcommands:", 1)[1], re.M))
assert "run" in subcommands and "merge" in subcommands, main_help


def sb_help(sub):
    if sub not in subcommands:
        return None
    if sub not in help_cache:
        p = subprocess.run([sb, sub, "--help"], capture_output=True, text=True)
        help_cache[sub] = p.stdout if p.returncode == 0 else None
    return help_cache[sub]


def commands(doc):
    """Every shell line of a GitHub Actions workflow (steps' run) or GitLab CI file (script lists)."""
    out = []

    def walk(node, job):
        if isinstance(node, dict):
            for k, v in node.items():
                if k == "run" and isinstance(v, str):
                    out.extend((job, line) for line in v.splitlines())
                elif k in ("script", "before_script", "after_script"):
                    out.extend((job, line) for line in (v if isinstance(v, list) else [v]))
                else:
                    walk(v, job)
        elif isinstance(node, list):
            for v in node:
                walk(v, job)

    jobs = doc.get("jobs", doc)
    for name, job in jobs.items():
        walk(job, name)
    return out


def words(line):
    # A CI expression or variable stands for one word.
    line = re.sub(r"\$\{\{[^}]*\}\}", "X", line)
    line = re.sub(r"\$\{?[A-Za-z_][A-Za-z0-9_]*\}?", "X", line)
    for part in re.split(r"&&|\|\||;|\|", line):
        w = shlex.split(part)
        while w and "=" in w[0] and not w[0].startswith("-"):
            w = w[1:]  # VAR=value before the command
        if w:
            yield w


for path in examples:
    doc = yaml.safe_load(path.read_text())
    seen = []  # (job, argv)
    for job, line in commands(doc):
        for argv in words(line):
            seen.append((job, argv))
            cmd = argv[0]
            flags = [a.split("=", 1)[0] for a in argv[1:] if a.startswith("--")]
            if cmd.endswith("shadowbench"):
                sub = argv[1] if len(argv) > 1 else ""
                text = sb_help(sub)
                if text is None:
                    errors.append(f"{path.name}: {job}: `shadowbench {sub}` is no subcommand")
                    continue
                for f in flags:
                    if not re.search(re.escape(f) + r"\b", text):
                        errors.append(f"{path.name}: {job}: `shadowbench {sub}` has no option {f}")
            elif cmd.startswith("ci/"):
                script = root / cmd
                if not script.is_file() or not script.stat().st_mode & 0o111:
                    errors.append(f"{path.name}: {job}: {cmd} is not an executable script")
                    continue
                text = script.read_text()
                for f in flags:
                    if f not in text:
                        errors.append(f"{path.name}: {job}: {cmd} does not take {f}")

    def uses(pred):
        return {job for job, argv in seen if pred(argv)}

    sb_cmd = lambda argv, sub: argv[0].endswith("shadowbench") and len(argv) > 1 and argv[1] == sub
    shards = uses(lambda a: "--shard" in a and ("--upload" in a or sb_cmd(a, "upload")))
    merges = uses(lambda a: sb_cmd(a, "merge"))
    gates = uses(lambda a: sb_cmd(a, "history") and "--group" in a)
    if not shards:
        errors.append(f"{path.name}: no job runs a shard and uploads it")
    if not merges & gates:
        errors.append(f"{path.name}: no final job merges the shards and gates on the group's history")
    # ci/sanitize takes hours: it belongs to the schedule, never to a push.
    jobs = doc.get("jobs", doc)
    sanitize = uses(lambda a: a[0] == "ci/sanitize")
    if not sanitize:
        errors.append(f"{path.name}: no job runs ci/sanitize")
    for job in sorted(sanitize):
        if "schedule" not in str(jobs[job].get("if", "")) + str(jobs[job].get("rules", "")):
            errors.append(f"{path.name}: {job}: ci/sanitize runs on every push, not only on the schedule")
    print(f"{path.name}: {len(seen)} commands checked; shards in {sorted(shards)}, merge and gate in {sorted(merges & gates)}, "
          f"sanitizers in {sorted(sanitize)}")

if errors:
    print("\n".join(errors))
    sys.exit(1)
