#!/usr/bin/env python3
"""The repository stands alone: a clone has everything its text points to.

Fails when a tracked file cites a document outside the repository (the design brief, the shared
folder beside a checkout, a path on a development machine), when a relative link in the project's
own markdown points to a file or heading that does not exist, or when a citation of docs/ in any
file names a page or a section that does not exist.
"""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
SELF = pathlib.Path(__file__).resolve()
OUTSIDE = [
    (re.compile(r"DESIGN\.md"), "the design brief, which a clone does not have"),
    (re.compile(r"\.\./shared\b"), "a folder beside the checkout"),
    (re.compile(r"/work/"), "a path on a development machine"),
    (re.compile(r"steering doc", re.I), "documents outside the repository"),
]
LINK = re.compile(r"\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REF_LINK = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s|$)", re.M)
# docs/<page>.md, optionally followed by #anchor or by , "Section" (a comment marker may break the line).
CITATION = re.compile(r"\bdocs/([\w.-]+\.md)(?:#([\w-]+)|,\s*(?:(?://|#|\*)\s*)?\"([^\"\n]+)\")?")


def tracked_files():
    try:
        out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], check=True, capture_output=True).stdout
        return [ROOT / p for p in out.decode().split("\0") if p]
    except (OSError, subprocess.CalledProcessError):  # not a git checkout: a source archive, say
        return [p for p in ROOT.rglob("*") if p.is_file() and not {".git", "build"} & set(p.relative_to(ROOT).parts)]


def text_of(path):
    try:
        data = path.read_bytes()
    except OSError:
        return None
    return None if b"\0" in data[:8192] else data.decode("utf-8", "replace")


def without_code(markdown):
    """Markdown with fenced blocks and inline code blanked, so code is never read as a link."""
    out, fenced = [], False
    for line in markdown.splitlines():
        if line.lstrip().startswith(("```", "~~~")):
            fenced = not fenced
            out.append("")
        else:
            out.append("" if fenced else re.sub(r"`[^`]*`", "``", line))
    return "\n".join(out)


def headings(path):
    """GitHub's anchors for the headings of a markdown file, and their texts."""
    slugs, texts, seen, fenced = set(), set(), {}, False
    for line in path.read_text().splitlines():
        if line.lstrip().startswith(("```", "~~~")):
            fenced = not fenced
            continue
        m = None if fenced else re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
        if not m:
            continue
        text = m.group(1)
        texts.add(text)
        slug = re.sub(r"[^\w\- ]", "", text.lower()).replace(" ", "-")
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        slugs.add(slug if n == 0 else f"{slug}-{n}")
    return slugs, texts


def project_markdown(files):
    """README.md, docs/*.md and each top folder's README.md: the copies under suites/assets/ stay as they came."""
    for f in files:
        rel = f.relative_to(ROOT)
        if rel.suffix == ".md" and (len(rel.parts) == 1 or rel.parts[0] == "docs" and len(rel.parts) == 2 or
                                    rel.name == "README.md" and len(rel.parts) == 2):
            yield f


def main():
    files = tracked_files()
    problems = []
    for f in files:
        if f.resolve() == SELF:
            continue
        text = text_of(f)
        if text is None:
            continue
        rel = f.relative_to(ROOT)
        for lineno, line in enumerate(text.splitlines(), 1):
            for pattern, what in OUTSIDE:
                if pattern.search(line):
                    problems.append(f"{rel}:{lineno}: cites {what}: {line.strip()[:120]}")
        for m in CITATION.finditer(text):
            page = ROOT / "docs" / m.group(1)
            lineno = text.count("\n", 0, m.start()) + 1
            if not page.is_file():
                problems.append(f"{rel}:{lineno}: cites docs/{m.group(1)}, which does not exist")
                continue
            slugs, texts = headings(page)
            if m.group(2) and m.group(2) not in slugs:
                problems.append(f"{rel}:{lineno}: docs/{m.group(1)} has no heading #{m.group(2)}")
            if m.group(3) and m.group(3) not in texts:
                problems.append(f"{rel}:{lineno}: docs/{m.group(1)} has no section \"{m.group(3)}\"")
    for f in project_markdown(files):
        rel = f.relative_to(ROOT)
        text = without_code(f.read_text())
        for m in list(LINK.finditer(text)) + list(REF_LINK.finditer(text)):
            target = m.group(1)
            if re.match(r"[a-zA-Z][a-zA-Z0-9+.-]*:", target):
                continue  # a URL
            lineno = text.count("\n", 0, m.start()) + 1
            path, _, anchor = target.partition("#")
            dest = (f.parent / path).resolve() if path else f
            if not dest.exists():
                problems.append(f"{rel}:{lineno}: link to {target}: no such file")
            elif anchor and dest.suffix == ".md" and anchor not in headings(dest)[0]:
                problems.append(f"{rel}:{lineno}: link to {target}: no such heading")
            elif not dest.is_relative_to(ROOT):
                problems.append(f"{rel}:{lineno}: link to {target}: outside the repository")
    for p in problems:
        print(p)
    print(f"{len(problems)} problem(s) in {len(files)} tracked files" if problems else f"ok: {len(files)} tracked files")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
