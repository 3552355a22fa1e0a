#!/usr/bin/python3
"""Fails when a source includes a header of a layer it may not use.

The allowed edges are the ones CMakeLists.txt links (docs/architecture.md):
each layer may include itself and the layers listed for it, transitively.
Usage: check_layering.py [ROOT]; exit 1 and one line per offending include.
"""
import pathlib
import re
import sys

# layer folder -> the layers it may include directly (the graph is closed
# transitively below). "rlvsim" is the generated headers' prefix.
ALLOWED = {
    "model": [],
    "solvers": [],
    "io": ["model", "rlvsim"],
    "sim/config": ["io", "model", "solvers"],
    "sim/core": ["sim/config"],
    "sim/generic": ["sim/core"],
    "sim/daveml": ["sim/core"],
    "sim/mission": ["sim/core"],
    "sim/run": ["sim/mission", "sim/generic", "sim/daveml", "rlvsim"],
    "sim/campaign": ["sim/run"],
    "sim/reference": ["sim/mission", "rlvsim"],
    "app": ["sim/campaign", "sim/reference", "rlvsim"],
    "validation": ["sim/run", "sim/reference"],
    "bench": ["app", "sim/campaign", "sim/reference"],
    "fuzz": ["sim/campaign", "sim/reference"],
    "tests": ["app", "sim/campaign", "sim/reference"],
    "rlvsim": [],
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def closure(layer, seen=None):
    seen = set() if seen is None else seen
    for dep in ALLOWED[layer]:
        if dep not in seen:
            seen.add(dep)
            closure(dep, seen)
    return seen | {layer}


def layer_of(path):
    """The longest declared layer folder that path lies in, or None."""
    best = None
    for layer in ALLOWED:
        if path == layer or path.startswith(layer + "/"):
            if best is None or len(layer) > len(best):
                best = layer
    return best


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    problems = []
    for source in sorted(root.rglob("*")):
        if source.suffix not in (".h", ".cpp") or "build" in source.relative_to(root).parts[0]:
            continue
        rel = source.relative_to(root).as_posix()
        own = layer_of(rel)
        if own is None:
            problems.append(f"{rel}: not inside a declared layer (scripts/check_layering.py ALLOWED)")
            continue
        allowed = closure(own)
        for number, line in enumerate(source.read_text(errors="replace").splitlines(), 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            target = layer_of(match.group(1))
            if target is None:
                problems.append(f"{rel}:{number}: include \"{match.group(1)}\" names no layer")
            elif target not in allowed:
                problems.append(f"{rel}:{number}: {own} may not include {target} (\"{match.group(1)}\")")
    for p in problems:
        print(p)
    if problems:
        print(f"check_layering: {len(problems)} include(s) against the layering")
        return 1
    print("check_layering: every include runs downwards")
    return 0


if __name__ == "__main__":
    sys.exit(main())
