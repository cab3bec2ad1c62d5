#!/usr/bin/env python3
"""emit_goldens.py FXSCALE RUNTIME OUT GOLDEN...: for every golden whose analysis has no
error-level finding, run `fxscale emit` and compile what it wrote with
gcc -std=c99 -Wall -Wextra -Werror -pedantic and clang -Weverything (apart from the C90
declaration-after-statement warning), then run it against its float original with
`fxscale verify` (random inputs inside the ranges), for both targets. Prints one line per golden; exit 1 when
a golden does not compile (a failed verification is printed, and checked by the caller)."""
import json
import os
import subprocess
import sys

fxscale, runtime, out = sys.argv[1:4]
failed = 0
for golden in sorted(sys.argv[4:]):
    name = os.path.splitext(os.path.basename(golden))[0]
    d = os.path.join(out, name)
    r = subprocess.run([fxscale, "emit", golden, "-o", d, "--"], capture_output=True, text=True)
    if r.returncode == 1:
        print(f"{name}: refused (error-level findings)")
        continue
    if r.returncode != 0:
        print(f"{name}: input error, not emitted")
        continue
    ok = True
    for c in sorted(f for f in os.listdir(d) if f.endswith(".c") and not f.endswith("_eva.c")):
        for cmd in (["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"],
                    ["clang-14", "-std=c99", "-Weverything", "-Werror", "-Wno-declaration-after-statement"]):
            cc = subprocess.run(cmd + ["-I" + runtime, "-I" + d, "-c", os.path.join(d, c), "-o", os.devnull],
                                capture_output=True, text=True)
            if cc.returncode != 0:
                ok = False
                print(cc.stderr)
    verdicts = []
    for target in ("malachite3", "truncating"):  # round to nearest; truncation
        v = subprocess.run([fxscale, "verify", golden, "--trials", "300", "--target", target, "--format=json", "--"],
                           capture_output=True, text=True)
        if v.returncode == 2:
            verdicts.append("not run: " + (v.stderr.strip().splitlines() or ["?"])[0])
            continue
        rep = json.loads(v.stdout)
        ks = [k for k in rep["kernels"] if "skipped" not in k]
        above = sum(k["above_bound"] for k in ks)
        over = sum(k["overflows"] for k in ks)
        outside = sum(k["outside_static_range"] for k in ks)
        viol = sum(k["assumptions_violated_fixed"] + k["assumptions_violated_float"] for k in ks)
        verdicts.append("clean" if rep["clean"] else (f"FAILED ({above} above bound, {outside} outside range, "
                                                      f"{over} overflows, {viol} fx::range violated)"))
    verdict = verdicts[0] if verdicts[0] == verdicts[1] else f"{verdicts[0]}; truncating: {verdicts[1]}"
    print(f"{name}: emitted, compiles: {'yes' if ok else 'NO'}, verify: {verdict}")
    failed += not ok
sys.exit(1 if failed else 0)
