#!/usr/bin/env python3
"""ir_roundtrip.py FXSCALE INCLUDE WORK FILE...: the textual IR parses back into the module it
was printed from. For each C++ file: its located IR (fxscale analyze --dump-ir=located),
parsed and printed again, is the same text; the analysis of the IR file is the analysis of
the source (the JSON report, but for the input's name and the order of operations, which
follows node numbering); the code emitted from the IR file is the code emitted from the
source, byte for byte. Prints one line per file and a summary; exit 1 on any difference."""
import json
import os
import shutil
import subprocess
import sys


def run(cmd):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def normal(report):
    """The report without the input's name, its lists in a canonical order."""
    def norm(o):
        if isinstance(o, dict):
            return {k: norm(v) for k, v in o.items() if k != "inputs"}
        if isinstance(o, list):
            return sorted((norm(x) for x in o), key=lambda x: json.dumps(x, sort_keys=True))
        return o
    return norm(report)


def tree(d):
    out = {}
    for root, _, files in os.walk(d):
        for f in files:
            p = os.path.join(root, f)
            out[os.path.relpath(p, d)] = open(p, "rb").read()
    return out


def main():
    fx, inc, work = sys.argv[1:4]
    files = sys.argv[4:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    flags = ["--", "-std=c++17", "-I" + inc]
    bad = 0
    for i, src in enumerate(files):
        name = os.path.basename(src)
        ir = os.path.join(work, "%d.fxir" % i)
        first = run([fx, "analyze", "--dump-ir=located", src] + flags)
        if first.returncode != 0:
            print("%s: the source does not analyse (%s)" % (name, first.stderr.strip().splitlines()[-1]))
            bad += 1
            continue
        open(ir, "w").write(first.stdout)
        second = run([fx, "analyze", "--dump-ir=located", ir, "--"])
        problems = []
        if second.returncode != 0:
            problems.append("the IR does not parse: " + second.stderr.strip().splitlines()[0])
        elif second.stdout != first.stdout:
            problems.append("printed again, the IR differs")
        a = run([fx, "analyze", src, "--format", "json"] + flags)
        b = run([fx, "analyze", ir, "--format", "json", "--"])
        if a.returncode != b.returncode:
            problems.append("exit %d from the source, %d from the IR" % (a.returncode, b.returncode))
        elif normal(json.loads(a.stdout)) != normal(json.loads(b.stdout)):
            problems.append("the analysis differs")
        if a.returncode == 0:
            da, db = os.path.join(work, "%d.src" % i), os.path.join(work, "%d.ir" % i)
            ea = run([fx, "emit", src, "-o", da] + flags)
            eb = run([fx, "emit", ir, "-o", db, "--"])
            if ea.returncode != eb.returncode or tree(da) != tree(db):
                problems.append("the emitted code differs")
        print("%s: %s" % (name, "; ".join(problems) if problems else "same IR, analysis and code"))
        bad += bool(problems)
    print("%d files: %d round trips differ" % (len(files), bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
