#!/usr/bin/env python3
"""fxtables.py FXSCALE --work DIR [--seed S] [--count N]: random table kernels through verify.

Each program is the table idiom fxscale analyses value by value (range/Parts.cpp): a random
constant table, a random input range, s = x * scale, `int i = (int)s;` clamped, and one of
four uses of i and s - i (linear interpolation, a step table, a quadratic blend, a clamped
fraction). Each is verified on both shipped targets (round to nearest, truncating), twice:
300 random trials, and inputs a few LSBs of x either side of every integer boundary of s,
where the fixed-point index can differ from the exact one. Any failure (a difference above
its bound, a crash, a refusal) is kept in DIR/fail and fails the run. The programs are drawn
from the seed, not from anything the analysis computed.
"""
import argparse
import os
import random
import subprocess
import sys


def program(rng):
    n = rng.randint(3, 12)
    tab = [round(rng.uniform(-5, 5), 3) for _ in range(n + 1)]
    lo, hi = round(rng.uniform(-0.5, 0.3), 3), round(rng.uniform(0.5, 1.0), 3)
    scale = n - 1 if lo >= 0 else (n - 1) / 2
    form = rng.choice(["interp", "step", "quad", "clamped"])
    body = (f"  const double s = x * {scale:.1f};\n  int i = (int)s;\n  if (i < 0)\n    i = -i;\n"
            f"  if (i > {n - 1})\n    i = {n - 1};\n")
    body += {
        "interp": "  const double t = s - i;\n  return kT[i] + t * (kT[i + 1] - kT[i]);\n",
        "step": "  return kT[i] * 0.5 + y;\n",
        "quad": "  const double t = s - i;\n  return t * t * kT[i] + (1.0 - t) * kT[i + 1];\n",
        "clamped": "  double t = s - i;\n  if (t > 0.5)\n    t = 0.5;\n  return kT[i] * t + y * kT[i + 1];\n",
    }[form]
    src = (f'#include "fx/annotate.h"\nstatic const double kT[{n + 1}] = {{{", ".join(map(str, tab))}}};\n'
           f"FX_KERNEL double k(double x FX_RANGE({lo}, {hi}), double y FX_RANGE(-1.0, 1.0)) {{\n{body}}}\n")
    rows = ["kernel,k::x,k::y"]
    for v in range(-n, n + 1):
        for d in (-3, -1.5, -0.5, 0.5, 1.5, 3):
            x = v / scale + d * 2.0 ** -32
            if lo <= x <= hi:
                rows.append("k,%.17g,%.3f" % (x, rng.uniform(-1, 1)))
    return src, "\n".join(rows) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fxscale")
    ap.add_argument("--annotations", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--count", type=int, default=20)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    os.makedirs(a.work, exist_ok=True)
    src_path, csv_path = os.path.join(a.work, "k.cpp"), os.path.join(a.work, "edges.csv")
    failed = 0
    for p in range(a.count):
        src, csv = program(rng)
        with open(src_path, "w") as f:
            f.write(src)
        with open(csv_path, "w") as f:
            f.write(csv)
        logs, ok = [], True
        for target in ("malachite3", "truncating"):
            for how in (["--trials", "300"], ["--inputs", csv_path]):
                r = subprocess.run([a.fxscale, "verify", src_path, "--target", target] + how +
                                   ["--", "-I" + a.annotations, "-std=c++17"], capture_output=True, text=True)
                logs.append(" ".join([target] + how) + f": exit {r.returncode}\n" + r.stdout + r.stderr)
                ok = ok and r.returncode == 0
        if not ok:
            failed += 1
            d = os.path.join(a.work, "fail")
            os.makedirs(d, exist_ok=True)
            for ext, text in (("cpp", src), ("csv", csv), ("log", "\n".join(logs))):
                with open(os.path.join(d, f"k{p}.{ext}"), "w") as f:
                    f.write(text)
    print(f"fxtables: {a.count} table programs (seed {a.seed}), both targets, random and boundary inputs: "
          f"{a.count - failed} clean, {failed} failed" + (f" (kept in {a.work}/fail)" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
