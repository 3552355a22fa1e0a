#!/usr/bin/python3
"""Fails when a source comment, or README.md, carries a measurement log.

Comments state contracts and, in a sentence, why; measurements (instruction
counts, timings, kill statistics, numbered sessions) go, dated and with the
command that reproduces them, to docs/performance.md. This scans the
comments of *.h, *.cpp, *.py, *.sh, *.cmake and CMakeLists.txt, and the whole
of README.md, outside build*/ and bench/ (bench/ prints measurements) and
docs/ (where they belong). The patterns are those of a log, not of a unit: a
tolerance "1e-9 s" or a time constant "0.5 s" is not a hit.
Usage: check_comments.py [ROOT]; exit 1 and one line per hit, file:line: text.
"""
import os
import pathlib
import re
import sys

NUMBER = r"\d[\d,.]*"
# (what the hit is, pattern); case-insensitive.
PATTERNS = [
    ("instruction count", rf"{NUMBER}\s*[kMG]?\s+instructions\b"),
    ("instruction count", r"\binstructions\s+(a|per)\s+(mission|row|call|byte|value|setup|step|run)\b"),
    ("instruction count", rf"{NUMBER}\s*[MG]\s*->\s*{NUMBER}\s*[MG]?\b"),
    ("profiler result", r"\b(callgrind|cachegrind|strace|perf)\s*[:;),]"),
    ("profiler result", r"\bcallgrind\b"),
    ("numbered measurement", r"\bsession[\s-]+\d+"),
    ("numbered measurement", r"\bround\s+\d+\b"),
    ("timing of a run", rf"{NUMBER}\s*s\s+(mission|job|run|campaign)\b"),
    ("timing of a run", rf"{NUMBER}\s*(us|µs|ms)\s+(per|of|a)\b"),
    ("timing of a run", rf"{NUMBER}\s*runs/s\b"),
    ("timing of a run", rf"\b{NUMBER}\s*%\s+of\s+(all\s+|the\s+)?instructions\b"),
    ("timing of a run", rf"\b{NUMBER}\s*%\s+of\s+(a|the|its)\s+(\S+\s+){{0,3}}(run|job|wall\s+time)\b"),
    ("kill statistics", rf"\b{NUMBER}\s+(in|of)\s+{NUMBER}\s+(SIGKILLs?|kills)\b"),
    ("measurement citation", r"\(measured[;)]|\bmeasured here\b"),
    ("stale pointer", r"\bREADME[,\s]+(Performance|Monte Carlo|Throughput)\b|\bPerformance,\s*README\b"),
]
COMPILED = [(what, re.compile(p, re.IGNORECASE)) for what, p in PATTERNS]
SKIPPED_TOP = ("bench", "docs", ".git")
THIS_FILE = "scripts/check_comments.py"


def cpp_comments(lines):
    """(line number, comment text) of // and /* */ comments, strings skipped."""
    in_block = False
    for number, line in enumerate(lines, 1):
        text, i, in_string = [], 0, False
        while i < len(line):
            two = line[i:i + 2]
            if in_block:
                if two == "*/":
                    in_block, i = False, i + 2
                    continue
                text.append(line[i])
            elif in_string:
                if line[i] == "\\":
                    i += 1
                elif line[i] == '"':
                    in_string = False
            elif line[i] == '"':
                in_string = True
            elif two == "//":
                text.append(line[i + 2:])
                break
            elif two == "/*":
                in_block, i = True, i + 2
                continue
            i += 1
        if text:
            yield number, "".join(text)


def hash_comments(lines, docstrings):
    """(line number, comment text) of # comments and, for Python, docstrings."""
    in_doc = False
    for number, line in enumerate(lines, 1):
        quotes = line.count('"""') + line.count("'''") if docstrings else 0
        if in_doc or quotes:
            yield number, line
            if quotes % 2 == 1:
                in_doc = not in_doc
            continue
        hash_at = line.find("#")
        if hash_at >= 0 and not line.startswith("#!"):
            yield number, line[hash_at + 1:]


def comments_of(path, rel):
    lines = path.read_text(errors="replace").splitlines()
    if rel == "README.md":
        return enumerate(lines, 1)
    if path.suffix in (".h", ".cpp"):
        return cpp_comments(lines)
    return hash_comments(lines, docstrings=path.suffix == ".py")


def scanned(root):
    """(path, path relative to root) of every file to scan, skipped folders pruned."""
    for folder, subfolders, files in os.walk(root):
        rel_folder = pathlib.Path(folder).relative_to(root).as_posix()
        if rel_folder == ".":
            subfolders[:] = [d for d in subfolders if not d.startswith("build") and d not in SKIPPED_TOP]
        subfolders.sort()
        for name in sorted(files):
            rel = name if rel_folder == "." else f"{rel_folder}/{name}"
            path = pathlib.Path(folder) / name
            if rel == THIS_FILE:
                continue
            if rel == "README.md" or path.suffix in (".h", ".cpp", ".py", ".sh", ".cmake") \
                    or name == "CMakeLists.txt":
                yield path, rel


def hits_in(root):
    """One line per comment line that matches a pattern: file:line: kind: text."""
    for path, rel in scanned(root):
        for number, text in comments_of(path, rel):
            what = next((w for w, pattern in COMPILED if pattern.search(text)), None)
            if what is not None:
                yield f"{rel}:{number}: {what}: {text.strip()}"


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    hits = list(hits_in(root))
    verdict = (f"check_comments: {len(hits)} line(s) carry measurements; they belong in docs/performance.md"
               if hits else "check_comments: no measurement logs in comments or README.md")
    print("\n".join(hits + [verdict]))
    return 1 if hits else 0


if __name__ == "__main__":
    sys.exit(main())
