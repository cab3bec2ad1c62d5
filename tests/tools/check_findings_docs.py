#!/usr/bin/env python3
"""The finding pages (docs/findings/<id>.md) against the tool: every ID of
analyzer/ir/Findings.def has a page listed in docs/findings/README.md; each page's example
program (its ```cpp block) run through `fxscale analyze` prints each message of its output
block (compared after the file:line:col prefix); a page without a program shows a message
that one of the tests it names holds. Each page's tests begin with the finding's own golden,
tests/analyzer/findings/<id>.cpp, and name every test file that checks a message with the ID:
from the ID a reader finds the definition, the raising code, the page and all its goldens.
Usage: check_findings_docs.py FXSCALE ROOT WORKDIR"""
import os
import re
import subprocess
import sys


def test_files(root):
    out = []
    for d, _, files in os.walk(os.path.join(root, "tests")):
        for f in files:
            if f.endswith((".cpp", ".fxir", ".c")):
                out.append(os.path.relpath(os.path.join(d, f), root))
    return sorted(out)


def main():
    fx, root, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    ids = re.findall(r'FX_FINDING\(\w+, "(fx-[a-z-]+)"', open(os.path.join(root, "analyzer/ir/Findings.def")).read())
    docs = os.path.join(root, "docs/findings")
    index = open(os.path.join(docs, "README.md")).read()
    bad = []
    for fid in ids:
        page = os.path.join(docs, fid + ".md")
        if not os.path.exists(page):
            bad.append(f"{fid}: no page docs/findings/{fid}.md")
            continue
        if f"({fid}.md)" not in index:
            bad.append(f"{fid}: not listed in docs/findings/README.md")
        text = open(page).read()
        named = re.findall(r"`(tests/[\w/.-]+)`", text.split("**Tests:**", 1)[1]) if "**Tests:**" in text else []
        own = f"tests/analyzer/findings/{fid}.cpp"
        if not named or named[0] != own:
            bad.append(f"{fid}: the page's tests do not begin with {own}")
        if not os.path.exists(os.path.join(root, own)) or f"[{fid}]" not in open(os.path.join(root, own)).read():
            bad.append(f"{fid}: {own} is missing or checks no [{fid}] message")
        for t in test_files(root):
            if t not in named and f"[{fid}]" in open(os.path.join(root, t), errors="replace").read():
                bad.append(f"{fid}: {t} checks [{fid}] but the page does not name it")
        blocks = re.findall(r"```(\w*)\n(.*?)```", text, re.S)
        prog = next((b for lang, b in blocks if lang == "cpp"), None)
        shown = [b for lang, b in blocks if lang == ""]
        if not shown:
            bad.append(f"{fid}: no example output")
            continue
        expected = [l for l in shown[0].splitlines() if l.strip()]
        if not any(f"[{fid}]" in l for l in expected):
            bad.append(f"{fid}: the example output shows no [{fid}]")
        msgs = [re.sub(r"^[\w.]+(:\d+:\d+)?: ", "", l) for l in expected]
        if prog is not None:
            src = os.path.join(work, fid + ".cpp")
            with open(src, "w") as f:
                f.write('#include "fx/annotate.h"\n#include <cmath>\n' + prog)
            p = subprocess.run([fx, "analyze", src, "--", "-I" + os.path.join(root, "annotations")],
                               capture_output=True, text=True)
            out = p.stdout + p.stderr
        else:
            tests = re.findall(r"`(tests/[\w/.-]+)`", text)
            out = "".join(open(os.path.join(root, t)).read() for t in tests if os.path.exists(os.path.join(root, t)))
        for m in msgs:
            if m not in out:
                bad.append(f"{fid}: the page shows '{m}', the tool does not print it")
        print(f"{fid}: page, {len(msgs)} message(s) checked" + (" against the tool" if prog else " against its tests"))
    for b in bad:
        print("FAIL: " + b)
    print(f"{len(ids)} findings, {len(bad)} problem(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
