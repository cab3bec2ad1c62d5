#!/usr/bin/env python3
"""fxfuzz.py: random-program differential testing of fxscale, the way Csmith and YARPGen test
compilers.

Each program is a random kernel in fxscale's subset: scalar inputs and struct inputs whose
ranges span many magnitudes, dictated prices (powers of two and not), one struct type used
both as an input and as state, arrays walked by constant-trip loops, branches, a helper
call, sqrt/sin/cos/asin/acos/atan2/exp/log/fabs/fmin/fmax, divisions by values kept away from zero, constants from
1e-8 to 1e6, truncations to integers ((int) of a rounded value, which rounding can move by
one), state saturated to its annotation, and scalars and arrays taken by reference and by-value
parameters assigned in the body (the caller's value read before, the stored one after). Every program goes through
`fxscale verify` (analysis, emission, the checked build, the UBSan build, the float original
compiled by a real compiler, the exact reference), from inputs drawn inside the
annotations. The outcome of a program is one of:

  clean      verified: every value within its error bound and range, no overflow, no UB,
             the compiled original equal to fxscale's reading of it
  refused    the analysis has error-level findings (a price cannot hold a value, ...): no
             code is written, which is the tool saying so, not wrong code
  rejected   exit 2 with a diagnostic (outside the subset): a generator/tool limit
  WRONG      verify found wrong code (a bug)
  CRASH      a signal, an uncaught exception, or exit 2 without a diagnostic (a bug)
  HANG       no answer within the time limit (a bug)

Usage: fxfuzz.py FXSCALE --count N [--seed S] [--jobs J] [--work DIR] [--trials T]
                 [--batch B] [--keep DIR] [--report FILE] [--wide] [--rounding truncate]
--wide puts FX_WIDE on some unpriced values (fields, parameters, locals, state), drawn from a
random stream of its own: the same seeds give the same programs otherwise.
Programs are verified B at a time (one file, each program with its own names, so the
compilers run once per batch); a program that is not clean in its batch is rerun alone, so
every outcome and every kept reproducer is that of the single program.
Exit status 1 when any program is WRONG, CRASH or HANG (0 with --no-fail: the main job's
long run reports them instead of stopping).
"""
import argparse
import json
import os
import random
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor


def mag(rng):
    return 10.0 ** rng.uniform(-4, 4)


def fmt(x):
    return repr(float(x))


class Gen:
    def __init__(self, seed, wide=False):
        self.r = random.Random(seed)
        self.lines = []
        self.n = 0
        # --wide: FX_WIDE on some unpriced values (double words), drawn from a stream of its
        # own, so that a seed's program is otherwise the same as without it
        self.w = random.Random(seed * 7919 + 17) if wide else None

    def wide(self, price=None):
        return " FX_WIDE" if self.w is not None and not price and self.w.random() < 0.3 else ""

    def rng_range(self):
        m = mag(self.r)
        if self.r.random() < 0.3:
            return (0.0, m)
        if self.r.random() < 0.2:
            return (m * 0.1, m)
        return (-m, m)

    def const(self):
        r = self.r.random()
        if r < 0.15:
            return fmt(self.r.choice([0.5, 2.0, 0.25, 1.0, 3.0, 0.1]))
        sign = -1 if self.r.random() < 0.3 else 1
        return fmt(sign * 10.0 ** self.r.uniform(-8, 6))

    def price(self):
        r = self.r.random()
        if r < 0.5:
            return None
        if r < 0.75:
            return fmt(2.0 ** self.r.randint(-20, 2))
        return self.r.choice(["0.001", "0.0005", "3.0", "0.01", "1.0 / 1024", "2.5e-7"])

    def expr(self, vars_, depth):
        r = self.r
        if depth <= 0 or r.random() < 0.25:
            if r.random() < 0.7 and vars_:
                return r.choice(vars_)
            return self.const()
        k = r.random()
        a = self.expr(vars_, depth - 1)
        if k < 0.22:
            return f"({a} + {self.expr(vars_, depth - 1)})"
        if k < 0.36:
            return f"({a} - {self.expr(vars_, depth - 1)})"
        if k < 0.56:
            return f"({a} * {self.expr(vars_, depth - 1)})"
        if k < 0.63:
            c = fmt(10.0 ** r.uniform(-2, 2))
            return f"({a} / (fabs({self.expr(vars_, depth - 1)}) + {c}))"
        if k < 0.68:
            return f"sqrt(fabs({a}))"
        if k < 0.72:
            fn = r.choice(["sin", "cos"])
            return f"{fn}(fmin(fmax({a}, -3.0), 3.0))"
        if k < 0.74:
            fn = r.choice(["asin", "acos", "atan2", "exp", "log"])
            if fn == "exp":
                return f"exp(fmin(fmax({a}, -4.0), 4.0))"
            if fn == "log":
                c = fmt(10.0 ** r.uniform(-2, 1))
                return f"log(fabs({a}) + {c})"
            if fn == "atan2":
                c = fmt(10.0 ** r.uniform(-2, 1))
                return f"atan2({a}, fabs({self.expr(vars_, depth - 1)}) + {c})"
            return f"{fn}(fmin(fmax({a}, -1.0), 1.0))"
        if k < 0.80:
            return f"fabs({a})"
        if k < 0.88:
            fn = r.choice(["fmin", "fmax"])
            return f"{fn}({a}, {self.expr(vars_, depth - 1)})"
        if k < 0.93:
            return f"(-({a}))"
        if k < 0.955:  # a truncation to an integer, which rounding can move by one
            c = fmt(10.0 ** r.uniform(-1, 2))
            t = f"(int)(fmin(fmax({a} * {c}, -1000.0), 1000.0))"
            if r.random() < 0.5:  # and a truncating integer quotient of it
                t = f"({t} / {r.randint(2, 9)})"
            return f"((double){t})"
        return f"({self.cond(vars_)} ? {a} : {self.expr(vars_, depth - 1)})"

    def cond(self, vars_):
        op = self.r.choice(["<", "<=", ">", ">="])
        return f"{self.expr(vars_, 1)} {op} {self.expr(vars_, 1)}"

    def annot(self, lo_hi, price=None):
        s = f" FX_RANGE({fmt(lo_hi[0])}, {fmt(lo_hi[1])})"
        if price:
            s += f" FX_PRICE({price})"
        return s

    def program(self):
        r = self.r
        out = ['#include "fx/annotate.h"', "#include <cmath>", ""]
        alen = r.randint(2, 4)
        fields = []
        for i in range(r.randint(1, 3)):
            lo, hi = self.rng_range()
            fields.append((f"f{i}", (lo, hi), self.price()))
        arr_range = self.rng_range()
        out.append("struct Vec {")
        for name, rg, pr in fields:
            out.append(f"  double {name}{self.wide(pr)}{self.annot(rg, pr)};")
        out.append(f"  double v[{alen}]{self.annot(arr_range)};")
        out.append("};")
        state_range = self.rng_range()
        out.append(f"struct State {{\n  double s{self.wide()}{self.annot(state_range)};\n"
                   f"  double hist[{alen}]{self.wide()}{self.annot(state_range)};\n}};")
        # a helper
        hr = self.rng_range()
        out.append(f"double helper(double a{self.annot(hr)}, double b) {{ return {self.expr(['a', 'b'], 2)}; }}")
        params = []
        scalars = []
        param_ranges = []
        for i in range(r.randint(1, 3)):
            lo, hi = self.rng_range()
            pr = self.price()
            params.append(f"double x{i}{self.wide(pr)}{self.annot((lo, hi), pr)}")
            scalars.append(f"x{i}")
            param_ranges.append((lo, hi))
        two_roles = r.random() < 0.5
        sig = ", ".join(["const Vec &in"] + (["Vec &out"] if two_roles else []) + ["State &st"] + params)
        out.append(f"FX_KERNEL double k({sig}) {{")
        vars_ = scalars + [f"in.{n}" for n, _, _ in fields] + ["st.s"]
        body = []
        for t in range(r.randint(1, 4)):
            e = self.expr(vars_, r.randint(1, 3))
            body.append(f"  double t{t}{self.wide()} = {e};")
            vars_.append(f"t{t}")
        if r.random() < 0.7:
            e = self.expr(vars_ + ["in.v[i]", "st.hist[i]"], 2)
            body.append(f"  double acc{self.wide()} = 0.0;")
            body.append(f"  for (int i = 0; i < {alen}; ++i) {{")
            body.append(f"    acc = acc + {self.expr(vars_ + ['in.v[i]'], 2)};")
            lo, hi = state_range
            body.append(f"    st.hist[i] = fmin(fmax({e}, {fmt(lo)}), {fmt(hi)});")
            body.append("  }")
            vars_.append("acc")
        if r.random() < 0.5:
            body.append(f"  double b{self.wide()} = 0.0;")
            body.append(f"  if ({self.cond(vars_)}) {{")
            body.append(f"    b = {self.expr(vars_, 2)};")
            body.append("  } else {")
            body.append(f"    b = {self.expr(vars_, 2)};")
            body.append("  }")
            vars_.append("b")
        if r.random() < 0.6:
            lo, hi = hr
            body.append(f"  double h = helper(fmin(fmax({self.expr(vars_, 1)}, {fmt(lo)}), {fmt(hi)}), {self.expr(vars_, 1)});")
            vars_.append("h")
        lo, hi = state_range
        body.append(f"  st.s = fmin(fmax({self.expr(vars_, 2)}, {fmt(lo)}), {fmt(hi)});")
        if two_roles:
            for n, rg, _ in fields:
                body.append(f"  out.{n} = fmin(fmax({self.expr(vars_, 2)}, {fmt(rg[0])}), {fmt(rg[1])});")
            body.append(f"  for (int j = 0; j < {alen}; ++j)")
            body.append(f"    out.v[j] = fmin(fmax(in.v[j] * {self.const()}, {fmt(arr_range[0])}), {fmt(arr_range[1])});")
        body.append(f"  return {self.expr(vars_, 2)};")
        # Scalars and arrays taken by reference, read and written back (drawn after the rest,
        # so that a seed's program is the one it was, with these added).
        extra = []
        if r.random() < 0.4:
            lo, hi = self.rng_range()
            extra.append(f"double &o{self.wide()}{self.annot((lo, hi))}")
            body.insert(-1, f"  o = fmin(fmax({self.expr(vars_ + ['o'], 2)}, {fmt(lo)}), {fmt(hi)});")
        if r.random() < 0.3:
            lo, hi = self.rng_range()
            extra.append(f"double (&w)[{alen}]{self.wide()}{self.annot((lo, hi))}")
            body.insert(-1, f"  for (int j = 0; j < {alen}; ++j)")
            body.insert(-1, f"    w[j] = fmin(fmax(w[j] * {self.const()} + {self.expr(vars_, 1)}, {fmt(lo)}), {fmt(hi)});")
        # A by-value parameter assigned between statements (drawn after the rest too): the
        # caller's value is read before, the stored one after; the store stays inside the
        # parameter's annotation, which keeps holding the caller's whole range.
        if r.random() < 0.35:
            i = r.randrange(len(scalars))
            lo, hi = param_ranges[i]
            base = scalars + [f"in.{n}" for n, _, _ in fields] + ["st.s"]
            tops = [j for j, line in enumerate(body) if j > 0 and line.startswith("  ") and line[2] not in " }"]
            at = r.choice(tops) if tops else len(body) - 1
            body.insert(at, f"  x{i} = fmin(fmax({self.expr(base, 2)}, {fmt(lo)}), {fmt(hi)});")
        # Helpers whose reference parameters the calls bind to cells of different prices (drawn
        # after the rest too): a Horner loop over a const table, called with one table or with
        # one of two (coefficients of their own sizes), and a scalar updated in place, called
        # on two locals of different sizes. One emitted helper reads every binding.
        helpers, added = [], []
        if r.random() < 0.35:
            n = r.randint(2, 4)
            tables = 1 if r.random() < 0.4 else 2
            for t in range(tables):
                cs = [fmt(r.choice([-1, 1]) * 10.0 ** r.uniform(-3, 1)) for _ in range(n)]
                helpers.append(f"static const double kT{t}[{n}] = {{{', '.join(cs)}}};")
            helpers.append(f"static double tab(const double (&c)[{n}], double t) {{\n  double s = 0.0;\n"
                           f"  for (int i = {n - 1}; i >= 0; --i)\n    s = s * t + c[i];\n  return s;\n}}")
            arg = f"fmin(fmax({self.expr(vars_, 1)}, -1.0), 1.0)"
            call = "tab(kT0, u)" if tables == 1 else f"({self.cond(vars_)} ? tab(kT0, u) : tab(kT1, u))"
            added.append(f"  const double u = {arg};")
            added.append(f"  const double p = {call};")
            body[-1] = body[-1][:-1] + " + p;"
        if r.random() < 0.3:
            c = fmt(r.uniform(0.1, 0.9))
            helpers.append(f"static void bump(double &y, double x) {{ y = y * {c} + x; }}")
            small, large = fmt(10.0 ** r.uniform(-3, 0)), fmt(10.0 ** r.uniform(1, 3))
            added.append(f"  double y0 = {small}, y1 = {large};")
            x = f"fmin(fmax({self.expr(vars_, 1)}, -1.0), 1.0)"
            added.append(f"  bump(y0, {x});")
            added.append(f"  bump(y1, {x});")
            body[-1] = body[-1][:-1] + " + y0 + y1;"
        # An output array the kernel takes by reference, written as running sums, so that its
        # elements have prices of their own (drawn after the rest too): the emitted kernel
        # writes it through a table of those prices (the seventh trial's biquad, all wrong).
        if r.random() < 0.3:
            c = self.const()
            bound = alen * (alen + 1) / 2 + 1
            extra.append(f"double (&z)[{alen}]{self.annot((-bound, bound))}")
            added.append("  double zs = 0.0;")
            added.append(f"  for (int j = 0; j < {alen}; ++j) {{")
            added.append(f"    zs = zs + fmin(fmax(in.v[j] * {c}, -1.0), 1.0) * (j + 1);")
            added.append("    z[j] = zs;")
            added.append("  }")
        if helpers:
            k_at = next(j for j, line in enumerate(out) if line.startswith("FX_KERNEL"))
            out[k_at:k_at] = helpers
        for line in added:
            body.insert(-1, line)
        if extra:
            out[-1] = out[-1][:-3] + ", " + ", ".join(extra) + ") {"
        out += body
        out.append("}")
        return "\n".join(out) + "\n"


def seed_of(args, i):
    return args.seed * 1000003 + i


def emit_opts(args, i):
    """The emitted form a program is verified in: every other batch unrolled (--unroll=8),
    the same for a program rerun alone as for its batch; --rounding truncate: for the
    truncating target (runtime/targets/truncating.target: every floor a one-sided rounding of
    the error bounds; verify takes the rounding from the target)."""
    opts = ["--unroll=8"] if (i // max(args.batch, 1)) % 2 else []
    if args.rounding == "truncate":
        opts.append("--target=truncating")
    return opts


def run_one(args, i):
    seed = seed_of(args, i)
    src = Gen(seed, args.wide).program()
    path = os.path.join(args.work, f"p{i}.cpp")
    with open(path, "w") as f:
        f.write(src)
    cmd = [args.fxscale, "verify", path, "--trials", str(args.trials), "--format=json"] + emit_opts(args, i) + \
        ["--", "-std=c++17"]
    t0 = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    except subprocess.TimeoutExpired:
        return i, seed, "HANG", f"no answer in {args.timeout} s", time.time() - t0, path
    dt = time.time() - t0
    if p.returncode < 0 or p.returncode > 2 or "terminate called" in p.stderr:
        return i, seed, "CRASH", f"exit {p.returncode}: {p.stderr.strip()[-300:]}", dt, path
    if p.returncode == 2:
        if "[fx-" in p.stderr or "fxscale:" in p.stderr:
            first = next((l for l in p.stderr.splitlines() if "error" in l), p.stderr.strip()[:200])
            if "does not build" in p.stderr or "reference interpreter" in p.stderr:
                return i, seed, "CRASH", first[:300], dt, path
            return i, seed, "rejected", first[:200], dt, path
        return i, seed, "CRASH", f"exit 2 without a diagnostic: {p.stderr.strip()[-300:]}", dt, path
    if not p.stdout.strip():
        return i, seed, "refused", (p.stderr.strip().splitlines() or ["?"])[-1][:200], dt, path
    try:
        rep = json.loads(p.stdout)
    except json.JSONDecodeError:
        return i, seed, "CRASH", "unreadable verify report", dt, path
    if rep.get("clean"):
        return i, seed, "clean", "", dt, path
    bad = []
    for k in rep["kernels"]:
        if "skipped" in k:
            continue
        for f in ("above_bound", "outside_static_range", "overflows", "assumptions_violated_fixed",
                  "original_vs_ir_mismatches"):
            if k.get(f):
                bad.append(f"{f}={k[f]}")
        if k.get("ubsan_trapped"):
            bad.append("ubsan")
    return i, seed, "WRONG", ", ".join(bad), dt, path


BATCH_NAMES = re.compile(r"\b(Vec|State|helper|k|tab|bump|kT0|kT1)\b")


def run_batch(args, first):
    """Programs first .. first+batch-1 in one file (each its own names, so nothing is shared)
    and one verify: the compilers run once for all. Any program the batch cannot classify by
    itself (the file refused or rejected, a crash, a hang, a wrong kernel) is rerun alone, so
    every outcome, and every kept reproducer, is that of the single program."""
    ids = [i for i in range(first, min(first + args.batch, args.count))]
    if len(ids) == 1:
        return [run_one(args, ids[0])]
    parts = ['#include "fx/annotate.h"', "#include <cmath>", ""]
    for i in ids:
        body = Gen(seed_of(args, i), args.wide).program().split("\n", 3)[3]
        parts.append(BATCH_NAMES.sub(lambda m: f"{m.group(1)}_{i}", body))
    path = os.path.join(args.work, f"batch{first}.cpp")
    with open(path, "w") as f:
        f.write("\n".join(parts))
    cmd = [args.fxscale, "verify", path, "--trials", str(args.trials), "--format=json",
           f"--z3-budget={2000000 * len(ids)}"] + emit_opts(args, ids[0]) + ["--", "-std=c++17"]
    t0 = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout * len(ids))
        rep = json.loads(p.stdout) if p.returncode in (0, 1) and p.stdout.strip() else None
    except (subprocess.TimeoutExpired, json.JSONDecodeError):
        rep = None
    dt = (time.time() - t0) / len(ids)
    by_name = {k["name"]: k for k in rep["kernels"]} if rep else {}
    out = []
    for i in ids:
        k = by_name.get(f"k_{i}")
        clean = k is not None and "skipped" not in k and not any(
            k.get(f) for f in ("above_bound", "outside_static_range", "overflows", "assumptions_violated_fixed",
                               "original_vs_ir_mismatches", "ubsan_trapped")) and \
            not (k.get("trials", 0) > 0 and k.get("trials_outside_assumptions", 0) == k.get("trials"))
        if clean:
            out.append((i, seed_of(args, i), "clean", "", dt, path))
        else:
            out.append(run_one(args, i))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fxscale")
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--trials", type=int, default=100)
    ap.add_argument("--timeout", type=int, default=120)
    ap.add_argument("--work", required=True)
    ap.add_argument("--keep", help="copy failing programs here")
    ap.add_argument("--report", help="write a Markdown summary here")
    ap.add_argument("--no-fail", action="store_true", help="exit 0 even when bugs were found (the report lists them)")
    ap.add_argument("--batch", type=int, default=8, help="programs per verify run (default 8; 1: each alone)")
    ap.add_argument("--wide", action="store_true", help="FX_WIDE on some unpriced values (double words)")
    ap.add_argument("--rounding", choices=["nearest", "truncate"], default="nearest",
                    help="the target's rounding (default nearest; truncate: floor, as runtime/targets/truncating)")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    t0 = time.time()
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        batches = pool.map(lambda first: run_batch(args, first), range(0, args.count, max(1, args.batch)))
        results = [r for b in batches for r in b]
    wall = time.time() - t0
    counts = {}
    for r in results:
        counts[r[2]] = counts.get(r[2], 0) + 1
    bugs = [r for r in results if r[2] in ("WRONG", "CRASH", "HANG")]
    summary = ", ".join(f"{k} {counts[k]}" for k in sorted(counts))
    print(f"fxfuzz: {args.count} programs (seed {args.seed}): {summary}; {wall:.0f} s")
    for r in bugs:
        print(f"  {r[2]} p{r[0]} (seed {r[1]}): {r[3]}")
        if args.keep:
            os.makedirs(args.keep, exist_ok=True)
            with open(r[5]) as f, open(os.path.join(args.keep, f"fuzz_{r[1]}.cpp"), "w") as g:
                g.write(f.read())
    if args.report:
        reasons = {}
        for r in results:
            if r[2] in ("refused", "rejected"):
                key = r[3].split(": ", 1)[-1][:90]
                reasons[(r[2], key)] = reasons.get((r[2], key), 0) + 1
        with open(args.report, "w") as f:
            f.write("# Random-program differential testing\n\n"
                    "Generated by `tests/fuzz/fxfuzz.py` (see its header); do not edit. Each program is a "
                    "random kernel in fxscale's subset, run through `fxscale verify` (analysis, emission, "
                    "checked and UBSan builds, the float original compiled by a real compiler, the exact "
                    "reference) from inputs drawn inside the annotations.\n\n")
            if args.rounding != "nearest":
                f.write(f"With `--rounding={args.rounding}`: verified for the truncating target "
                        "(`--target=truncating`: every shift, product, quotient and rescale rounds toward minus "
                        "infinity), against the error bounds of that rounding.\n\n")
            if args.wide:
                f.write("With `--wide`: `FX_WIDE` (a double word) on random unpriced values (struct fields, "
                        "state, parameters, locals), drawn from a random stream of its own.\n\n")
            f.write(f"Programs: {args.count} (seed {args.seed}, {args.trials} calls each); wall time {wall:.0f} s "
                    f"on {args.jobs} jobs, {args.batch} programs per verify run (any program not clean "
                    f"there is rerun alone); every other verify run emits with `--unroll=8`, the rest with loops kept, "
                    f"both with common subexpressions, loop-invariant values and sin/cos pairs computed once.\n\n"
                    f"| outcome | programs |\n|---|---|\n")
            for k in sorted(counts):
                f.write(f"| {k} | {counts[k]} |\n")
            f.write("\nBugs (WRONG, CRASH, HANG): " + (str(len(bugs)) if bugs else "none") + "\n\n")
            for r in bugs:
                f.write(f"- {r[2]} seed {r[1]}: {r[3]}\n")
            if reasons:
                f.write("\nMost frequent reasons for refusals and rejections (the tool saying so):\n\n"
                        "| outcome | reason | programs |\n|---|---|---|\n")
                for (o, why), c in sorted(reasons.items(), key=lambda x: -x[1])[:15]:
                    f.write(f"| {o} | {why.replace('|', '/')} | {c} |\n")
    sys.exit(1 if bugs and not args.no_fail else 0)


if __name__ == "__main__":
    main()
