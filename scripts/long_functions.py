#!/usr/bin/python3
"""Lists functions longer than a limit (default 80 lines) outside bench/.

A function is a definition that opens at the start of a line (namespace
level, the house style) and ends at the brace that closes it. A function may
be longer when the comment just above its definition says why, with the
words "Long because" (for example a table of cases that reads best whole).
Usage: long_functions.py [--limit N] [ROOT]; exit 1 when one is found.
"""
import pathlib
import re
import sys

DEFINITION = re.compile(r"^[A-Za-z_][\w:<>,*&\s~\[\]]*\([^;]*$")


def functions(lines):
    i = 0
    while i < len(lines):
        line = lines[i]
        if DEFINITION.match(line) and not line.startswith(("namespace", "struct", "class", "enum", "union", "#")):
            j = i
            while j < len(lines) and "{" not in lines[j] and not lines[j].rstrip().endswith(";"):
                j += 1
            if j < len(lines) and "{" in lines[j] and not lines[j].rstrip().endswith(";"):
                depth = 0
                k = j
                while k < len(lines):
                    depth += lines[k].count("{") - lines[k].count("}")
                    if depth <= 0:
                        break
                    k += 1
                yield i, k, line.strip()
                i = k + 1
                continue
        i += 1


def main():
    args = sys.argv[1:]
    limit = 80
    if args[:1] == ["--limit"]:
        limit = int(args[1])
        args = args[2:]
    root = pathlib.Path(args[0] if args else ".").resolve()
    found = []
    for path in sorted(root.rglob("*.cpp")):
        rel = path.relative_to(root).as_posix()
        if rel.startswith(("build", "bench/")):
            continue
        lines = path.read_text(errors="replace").splitlines()
        for start, end, signature in functions(lines):
            length = end - start + 1
            above = "\n".join(lines[max(0, start - 6):start])
            if length > limit and "Long because" not in above:
                found.append(f"{rel}:{start + 1}: {length} lines: {signature[:90]}")
    for f in found:
        print(f)
    print(f"long_functions: {len(found)} function(s) over {limit} lines")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
