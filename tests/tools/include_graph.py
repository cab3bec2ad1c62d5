#!/usr/bin/env python3
"""The include graph between the analyzer's stage folders (and algorithm/ against bench/):
prints each folder's includes of other folders and fails on a cycle. Usage:
include_graph.py ROOT"""
import os
import re
import sys


def folder_graph(root, top, folders):
    g = {f: set() for f in folders}
    inc = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
    for f in folders:
        for dirpath, _, files in os.walk(os.path.join(root, top, f)):
            for name in files:
                if not name.endswith((".h", ".cpp", ".c", ".def", ".inc")):
                    continue
                for target in inc.findall(open(os.path.join(dirpath, name), errors="replace").read()):
                    head = target.split("/")[0]
                    if "/" in target and head in g and head != f:
                        g[f].add(head)
    return g


def cycle(g):
    state, stack = {}, []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in sorted(g[n]):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if not state.get(m):
                c = visit(m)
                if c:
                    return c
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(g):
        if not state.get(n):
            c = visit(n)
            if c:
                return c
    return None


def main():
    root = sys.argv[1]
    analyzer = sorted(d for d in os.listdir(os.path.join(root, "analyzer")) if os.path.isdir(os.path.join(root, "analyzer", d)))
    g = folder_graph(root, "analyzer", analyzer)
    for f in analyzer:
        print(f"analyzer/{f} -> {', '.join(sorted(g[f])) or '(none)'}")
    bad = 0
    c = cycle(g)
    if c:
        print("CYCLE: " + " -> ".join(c))
        bad = 1
    # algorithm/ must not include bench/ (the benches use the algorithm, not the reverse)
    for dirpath, _, files in os.walk(os.path.join(root, "algorithm")):
        for name in files:
            text = open(os.path.join(dirpath, name), errors="replace").read() if name.endswith((".h", ".cpp", ".txt")) else ""
            for m in re.findall(r'"(?:\.\./)*bench/[^"]*"|\$\{PROJECT_SOURCE_DIR\}/bench|\bvs_fx\b', text):
                print(f"algorithm uses bench: {os.path.join(dirpath, name)}: {m}")
                bad = 1
    print("no cycle" if not bad else "FAILED")
    return bad


if __name__ == "__main__":
    sys.exit(main())
