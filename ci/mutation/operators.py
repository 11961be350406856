"""The mutations ci/mutants applies: small, realistic bugs in the renderer's shaders and pass code.

Each mutant changes one line of one file and keeps the line count, so compiler messages and
__LINE__ stay where they were. The operators are the classic ones (Offutt's relational, arithmetic
and logical replacement, constant change, statement deletion, term deletion), applied by pattern on
clang-formatted code: binary operators have spaces around them there, so `a < b` is a comparison
and `std::vector<int>` is not. Comments, preprocessor lines, string literals and layout qualifiers
are never touched. A mutant's id hashes its file and both versions of the line, so it stays the same
while the rest of the file changes (ci/mutants-equivalent.txt refers to mutants by it).
"""

import hashlib
import re
from dataclasses import dataclass

# Replacements for a binary operator found with a space on each side.
RELATIONAL = {"<": ["<=", ">"], "<=": ["<", ">"], ">": [">=", "<"], ">=": [">", "<"], "==": ["!="], "!=": ["=="]}
ARITHMETIC = {"+": ["-"], "-": ["+"], "*": ["/"], "/": ["*"]}
LOGICAL = {"&&": ["||"], "||": ["&&"]}

BINARY = re.compile(r"(?<=\s)(<=|>=|==|!=|&&|\|\||<|>|\+|-|\*|/)(?=\s)")
FLOAT = re.compile(r"(?<![\w.])(\d+\.\d*|\.\d+|\d+\.?\d*[eE][-+]?\d+)(f?)(?![\w.])")
INTEGER = re.compile(r"(?<![\w.])(\d+)(u?)(?![\w.])")
BOOLEAN = re.compile(r"\b(true|false)\b")
# `+ term` or `- term` where term is a name, a member access or an indexed name: dropping it zeroes
# the term without a type to guess (GLSL will not add an int 0 to a float).
TERM = re.compile(r" [+-] ([A-Za-z_][\w.]*(?:\[[^\]\[]*\])?)(?=[\s);,])")
# A statement the line is by itself: an assignment to one name (not a declaration, which has a type
# before the name), a call, an increment. Dropped, it leaves `;`.
STATEMENT = re.compile(r"^(\s*)((?:[A-Za-z_][\w.]*(?:\[[^\]]*\])*\s*(?:[-+*/|&]?=)\s*[^=].*|[A-Za-z_][\w:.]*\(.*\)|\+\+\w+|\w+\+\+));\s*$")
SKIP_LINE = re.compile(r"^\s*(#|//|\*|/\*|layout\s*\(|static_assert|namespace|using |template|case |return;|struct |class )")


@dataclass(frozen=True)
class Mutant:
    file: str      # relative to the repository root
    line: int      # 1-based
    operator: str  # relational, arithmetic, logical, constant, statement, term, boolean
    before: str
    after: str

    @property
    def id(self) -> str:
        h = hashlib.sha256(f"{self.file}\n{self.before}\n{self.after}".encode()).hexdigest()
        return h[:12]

    def diff(self) -> str:
        return f"--- {self.file}:{self.line}\n-{self.before}\n+{self.after}"


def code_part(line: str) -> int:
    """Where the code of a line ends: at a // comment or a string literal, whichever comes first."""
    ends = [i for i in (line.find("//"), line.find('"'), line.find("/*")) if i >= 0]
    return min(ends) if ends else len(line)


def _replace(line: str, start: int, end: int, text: str) -> str:
    return line[:start] + text + line[end:]


def _scaled(literal: str, suffix: str):
    value = float(literal)
    if value == 0.0:
        return []
    out = []
    for factor in (2.0, 0.5):
        text = repr(value * factor)
        if "." not in text and "e" not in text:
            text += ".0"
        out.append(text + suffix)
    return out


def line_mutants(file: str, number: int, line: str):
    """Every mutant of one line."""
    if SKIP_LINE.match(line) or not line.strip():
        return []
    code = code_part(line)
    out = []

    def add(operator, after):
        if after != line:
            out.append(Mutant(file, number, operator, line, after))

    for m in BINARY.finditer(line, 0, code):
        op = m.group(1)
        table = RELATIONAL if op in RELATIONAL else ARITHMETIC if op in ARITHMETIC else LOGICAL
        kind = "relational" if op in RELATIONAL else "arithmetic" if op in ARITHMETIC else "logical"
        # `*` and `-` right after `(`, `=` or `,` are unary (a dereference, a negation): not binary.
        before = line[:m.start()].rstrip()
        if not before or before[-1] in "(=,<>!&|?:":
            continue
        for replacement in table[op]:
            add(kind, _replace(line, m.start(), m.end(), replacement))
    floats = list(FLOAT.finditer(line, 0, code))
    for m in floats:
        for text in _scaled(m.group(1), m.group(2)):
            add("constant", _replace(line, m.start(), m.end(), text))
    taken = [(m.start(), m.end()) for m in floats]
    for m in INTEGER.finditer(line, 0, code):
        if any(a <= m.start() < b for a, b in taken):
            continue
        n, suffix = int(m.group(1)), m.group(2)
        add("constant", _replace(line, m.start(), m.end(), f"{n + 1}{suffix}"))  # off by one
        if n > 0:
            add("constant", _replace(line, m.start(), m.end(), f"{n - 1}{suffix}"))
    for m in BOOLEAN.finditer(line, 0, code):
        add("boolean", _replace(line, m.start(), m.end(), "false" if m.group(1) == "true" else "true"))
    for m in TERM.finditer(line, 0, code):
        add("term", _replace(line, m.start(), m.end(), ""))
    s = STATEMENT.match(line[:code] if code < len(line) else line)
    if s and code == len(line) and not line.rstrip().endswith("{"):
        add("statement", s.group(1) + ";")
    return out


def file_mutants(file: str, text: str):
    """Every mutant of a file, skipping block comments."""
    out = []
    in_block = False
    for number, line in enumerate(text.split("\n"), start=1):
        if in_block:
            in_block = "*/" not in line
            continue
        if line.lstrip().startswith("/*"):
            in_block = "*/" not in line
            continue
        out.extend(line_mutants(file, number, line))
    return out


def apply(mutant: Mutant, text: str) -> str:
    lines = text.split("\n")
    if lines[mutant.line - 1] != mutant.before:
        raise ValueError(f"{mutant.file}:{mutant.line} is not the line the mutant was made from")
    lines[mutant.line - 1] = mutant.after
    return "\n".join(lines)
