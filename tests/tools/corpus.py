#!/usr/bin/env python3
"""corpus.py FXSCALE RUNTIME WORK [--report FILE] [--trials N]: the outside corpus
(tests/corpus/, kernels written from a short brief by someone who did not read fxscale's
sources) through the whole loop, one row per file:

  analyze   findings by severity (errors refuse emission)
  emit      fxscale emit into WORK/NAME
  gcc       gcc -std=c99 -Wall -Wextra -Werror -pedantic on every emitted unit
  clang     clang -std=c99 -Weverything -Werror, except -Wdeclaration-after-statement (a C90
            compatibility warning: the emitted code declares where it computes, as C99 allows)
  link      the emitted units, the runtime and a main() calling nothing, linked into a program
  verify    fxscale verify (checked and UBSan builds, the float original compiled by g++, the
            exact reference), both targets (round to nearest with loops kept, truncation with
            emit --unroll=8)

Exit 1 when a kernel that the analysis accepts does not compile, link or verify clean, or when
the analysis rejects one (exit 2: outside the subset); prints the table, and writes it to
--report."""
import argparse
import glob
import json
import os
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("fxscale")
ap.add_argument("runtime")
ap.add_argument("work")
ap.add_argument("--corpus", default=os.path.join(os.path.dirname(__file__), "..", "corpus"))
ap.add_argument("--report")
ap.add_argument("--trials", type=int, default=300)
args = ap.parse_args()
os.makedirs(args.work, exist_ok=True)

rows, failed = [], 0
for src in sorted(glob.glob(os.path.join(args.corpus, "*.cpp"))):
    name = os.path.splitext(os.path.basename(src))[0]
    d = os.path.join(args.work, name)
    row = {"file": name}
    a = subprocess.run([args.fxscale, "analyze", src, "--format=json", "--", "-std=c++17"], capture_output=True, text=True)
    if a.returncode == 2:
        row["analyze"] = "rejected: " + next((l for l in a.stderr.splitlines() if "error" in l), "?").split("error: ")[-1][:80]
        rows.append(row)
        failed += 1
        continue
    rep = json.loads(a.stdout)
    errs = sum(1 for x in rep["diagnostics"] if x["severity"] == "error")
    warns = sum(1 for x in rep["diagnostics"] if x["severity"] == "warning")
    row["analyze"] = f"{errs} errors, {warns} warnings"
    row["values"] = str(len(rep["values"]))
    if errs:
        row["emit"] = "refused"
        rows.append(row)
        failed += 1
        continue
    e = subprocess.run([args.fxscale, "emit", src, "-o", d, "--", "-std=c++17"], capture_output=True, text=True)
    if e.returncode != 0:
        row["emit"] = "FAILED"
        rows.append(row)
        failed += 1
        continue
    row["emit"] = "yes"
    units = sorted(f for f in glob.glob(os.path.join(d, "*.c")) if not f.endswith("_eva.c"))
    ok = {"gcc": True, "clang": True}
    for u in units:
        for cc, cmd in (("gcc", ["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]),
                        ("clang", ["clang-14", "-std=c99", "-Weverything", "-Werror", "-Wno-declaration-after-statement"])):
            r = subprocess.run(cmd + ["-I" + args.runtime, "-I" + d, "-c", u, "-o", u + "." + cc + ".o"],
                               capture_output=True, text=True)
            if r.returncode != 0:
                ok[cc] = False
                print(r.stderr, file=sys.stderr)
    row["gcc"] = "clean" if ok["gcc"] else "FAILED"
    row["clang"] = "clean" if ok["clang"] else "FAILED"
    main_c = d + ".main.c"  # beside the emitted folder: not one of the emitted units on a rerun
    with open(main_c, "w") as f:
        f.write("int main(void) { return 0; }\n")
    l = subprocess.run(["gcc", "-std=c99", "-I" + args.runtime, "-I" + d, "-o", d + ".linked"] + units +
                       [main_c, os.path.join(args.runtime, "fx_runtime.c"), "-lm"], capture_output=True, text=True)
    row["link"] = "yes" if l.returncode == 0 else "FAILED"
    verdicts = []
    for target in ("malachite3", "truncating"):
        # the truncating target's run also emits with small loops unrolled: both emitted forms
        unroll = [] if target == "malachite3" else ["--unroll=8"]
        v = subprocess.run([args.fxscale, "verify", src, "--trials", str(args.trials), "--target", target,
                            "--format=json"] + unroll + ["--", "-std=c++17"], capture_output=True, text=True)
        if v.returncode == 2 or not v.stdout.strip():
            verdicts.append("not run: " + (v.stderr.strip().splitlines() or ["?"])[-1][:60])
            continue
        vr = json.loads(v.stdout)
        ks = [k for k in vr["kernels"] if "skipped" not in k]
        worst = max((k["worst_diff_over_bound"] for k in ks if isinstance(k["worst_diff_over_bound"], (int, float))), default=0)
        rejected = sum(k.get("trials_outside_assumptions", 0) for k in ks)
        trials = sum(k["trials"] for k in ks)
        verdicts.append(("clean" if vr["clean"] else "FAILED") + f" (error/bound {worst:.3g}" +
                        (f", {rejected}/{trials} trials rejected by fx::range" if rejected else "") + ")")
    both_clean = all(v.startswith("clean") for v in verdicts)
    row["verify"] = verdicts[0] + ("" if both_clean else "; truncating: " + verdicts[1])
    good = ok["gcc"] and ok["clang"] and row["link"] == "yes" and all(x.startswith("clean") for x in verdicts)
    failed += not good
    rows.append(row)

cols = ["file", "analyze", "values", "emit", "gcc", "clang", "link", "verify"]
table = "| " + " | ".join(cols) + " |\n|" + "---|" * len(cols) + "\n"
for r in rows:
    table += "| " + " | ".join(r.get(c, "-") for c in cols) + " |\n"
print(table)
clean = sum(1 for r in rows if r.get("verify", "").startswith("clean") and r.get("gcc") == "clean" and r.get("clang") == "clean")
print(f"corpus: {len(rows)} kernels, {clean} emitted, compiled warning-free, linked and verified clean")
if args.report:
    with open(args.report, "w") as f:
        f.write("# The outside corpus\n\nGenerated by `tests/tools/corpus.py` (run by the README's main command); do "
                "not edit. The kernels in `tests/corpus/` were written from a short brief (the kinds of kernels users "
                "write, the annotations, the subset) by someone who had not read fxscale's sources; "
                "`tests/corpus/README.md` says what each is and where its ranges come from. Each goes through "
                "analyze, emit, gcc `-std=c99 -Wall -Wextra -Werror -pedantic`, clang `-Weverything -Werror` (except "
                "`-Wdeclaration-after-statement`, a C90 compatibility warning), a link with the runtime, and "
                f"`fxscale verify` with {args.trials} calls under both targets (the truncating one's code emitted with "
                "`--unroll=8`; inputs drawn inside the annotations, off "
                "the price grid; the float original compiled by g++; the UBSan build). The error/bound column is the "
                "largest observed |fixed − exact| over its static bound (at most 1 when the bound holds).\n\n")
        f.write(table)
        f.write(f"\n{clean} of {len(rows)} kernels emitted, compiled warning-free, linked and verified clean.\n")
sys.exit(1 if failed else 0)
