#!/usr/bin/env python3
"""mutate.py SRC BUILD [--report FILE] [--only N,...]: mutation testing of fxscale.

Plants one bug at a time in the sources (SRC: a checkout; BUILD: its Ninja build directory),
rebuilds fxscale and the unit tests, runs the kill suite, and restores the file, whatever happens (the original bytes
are written back and checked; never by hand). The kill suite is the fast part of the test
suite: the lit goldens (analysis, emission, verify on every golden, the fuzz reproducers),
the analyzer's and the runtime's GoogleTests, and a seeded random-program run of 40
programs. A mutant is killed when any of these fails. Prints one line per mutant and writes
the table and the kill rate to --report. Run it on a clone, not on a tree with unsaved work.
"""
import argparse
import os
import subprocess
import sys
import time

# (stage, file, original, mutant, what the planted bug is)
MUTANTS = [
    ("frontend", "analyzer/frontend/LowerStmt.cpp", "case BO_LE: to = bound + 1; break;", "case BO_LE: to = bound; break;",
     "`<=` loop one trip short"),
    ("frontend", "analyzer/frontend/LowerStmt.cpp", "case BO_GE: to = bound - 1; break;", "case BO_GE: to = bound; break;",
     "`>=` loop one trip short"),
    ("frontend", "analyzer/frontend/LowerStmt.cpp", "(to - from + step - 1) / step", "(to - from) / step",
     "trip count of a stepped loop rounded down"),
    ("frontend", "analyzer/frontend/LowerDecl.cpp", "      a.lo = v[0];\n", "      a.lo = v[0] * 0.5;\n",
     "an annotation's lower bound halved"),
    ("range", "analyzer/range/Interval.cpp",
     "const double lo = std::min({mul_rd(a.lo, b.lo), mul_rd(a.lo, b.hi), mul_rd(a.hi, b.lo), mul_rd(a.hi, b.hi)});",
     "const double lo = std::min({mul_rd(a.lo, b.lo), mul_rd(a.hi, b.lo), mul_rd(a.hi, b.hi)});",
     "interval product: a corner dropped"),
    ("range", "analyzer/range/Interval.cpp",
     "const double hi = std::max({div_ru(a.lo, b.lo), div_ru(a.lo, b.hi), div_ru(a.hi, b.lo), div_ru(a.hi, b.hi)});",
     "const double hi = std::max({div_ru(a.lo, b.hi), div_ru(a.hi, b.hi)});",
     "interval quotient: endpoints dropped"),
    ("range", "analyzer/range/Affine.cpp",
     "r.e_ = a.e_ * std::fabs(b.c_) + b.e_ * std::fabs(a.c_) + a.radius() * b.radius();",
     "r.e_ = a.e_ * std::fabs(b.c_) + b.e_ * std::fabs(a.c_);", "affine product: the nonlinear term dropped"),
    ("range", "analyzer/range/Affine.cpp", "  r.t_ = combine(a.t_, 1, b.t_, 1);\n  r.e_ = a.e_ + b.e_;",
     "  r.t_ = combine(a.t_, 1, b.t_, 1);\n  r.e_ = a.e_;", "affine sum: an error term dropped"),
    ("range", "analyzer/range/Interp.cpp", "op = op == ir::Op::Lt ? ir::Op::Ge", "op = op == ir::Op::Lt ? ir::Op::Gt",
     "branch refinement: the negation of < off by one"),
    ("range", "analyzer/range/Interp.cpp", "    if (!ann.contains(r)) {", "    if (false && !ann.contains(r)) {",
     "stores not checked against their annotation"),
    ("range", "analyzer/range/InterpExpr.cpp", "    if (ra.lo < 0)\n      domain(e, \"sqrt",
     "    if (ra.lo < -1)\n      domain(e, \"sqrt", "sqrt domain check off"),
    ("range", "analyzer/range/Analysis.cpp", "!vr.global && !p1.input_keys.count(key))", "!vr.global)",
     "state refinement narrows a struct's input role"),
    ("roundoff", "analyzer/range/InterpExpr.cpp", "return pricing_->rounding == Rounding::Nearest ? 0.5 * to : to;",
     "return pricing_->rounding == Rounding::Nearest ? 0.25 * to : to;", "a rounding counted as a quarter LSB"),
    ("roundoff", "analyzer/range/InterpExpr.cpp", "const double rt = pricing_ ? pricing_->trig_err_lsb *",
     "const double rt = pricing_ ? 0.0 *", "the runtime's sqrt/sin/cos error dropped"),
    ("roundoff", "analyzer/range/InterpExpr.cpp", "      flip = !(d.lo > tol || d.hi < -tol);", "      flip = false;",
     "branch flips ignored"),
    ("roundoff", "analyzer/range/InterpExpr.cpp",
     "r.err = std::max(up(a.err + requant(a.price, p)), up(b->err + requant(b->price, p)));",
     "r.err = std::max(a.err, b->err);", "min/max: the winner's rounding dropped"),
    ("roundoff", "analyzer/range/InterpExpr.cpp",
     "r.err = den > 0 ? (a.err + r.range().mag() * eb) / den + requant(0, p) : INFINITY;",
     "r.err = den > 0 ? a.err / den + requant(0, p) : INFINITY;", "quotient: the divisor's error term dropped"),
    ("scale", "analyzer/scale/Scale.cpp", "  while (std::ldexp(mag, -e) + 0.5 > word_max(bits))",
     "  while (std::ldexp(mag, -e) > word_max(bits) + 1.0)", "a price one bit too fine at the word's edge"),
    ("scale", "analyzer/scale/Scale.cpp", "  e = std::max(e, kMinExp);\n", "  e = std::max(e, kMinExp) - 1;\n",
     "every price one bit too fine"),
    ("scale", "analyzer/scale/Scale.cpp", "if (!p.unbounded && !exact.unbounded && exact.exp > p.exp) {",
     "if (false) {", "a zero-range value's LSB choose its price"),
    ("check", "analyzer/check/Check.cpp", "      const double lost = std::log2(pr.price / px.price);",
     "      const double lost = std::log2(pr.price / px.price) - 1;", "lost bits off by one"),
    ("check", "analyzer/check/Check.cpp", "if (dr.range.contains_zero() || !dr.has_fixed || !dr.fixed.contains_zero())",
     "if (true)", "a divisor rounding to zero not reported"),
    ("emit", "analyzer/emit/EmitCode.cpp", "return \"fx_mul(\" + a + \", \" + b + \", \" + std::to_string(expr_exp(e) - ea - eb) + \")\";",
     "return \"fx_mul(\" + a + \", \" + b + \", \" + std::to_string(expr_exp(e) - ea - eb + 1) + \")\";",
     "a product's rescale off by one bit"),
    ("emit", "analyzer/emit/EmitCode.cpp", "std::to_string(ea - eb - expr_exp(e)) + \")\";",
     "std::to_string(expr_exp(e) - ea + eb) + \")\";", "a quotient's pre-shift reversed"),
    # (an earlier mutant here, s = 31 - e, was equivalent: m in [2^30, 2^31) is as correct)
    ("emit", "analyzer/emit/EmitCode.cpp", "  const double ratio = from_price / to_price;",
     "  const double ratio = to_price / from_price;", "a dictated price's conversion ratio inverted"),
    ("emit", "analyzer/emit/EmitCode.cpp", "    const int em = std::min(ea, eb); // compare exactly",
     "    const int em = std::max(ea, eb); // compare exactly", "comparisons at the coarser price"),
    ("emit", "analyzer/emit/EmitCode.cpp", "<< (s->step > 0 ? \" < \" : \" > \") << s->to",
     "<< (s->step > 0 ? \" <= \" : \" > \") << s->to", "emitted loops one trip long"),
    ("emit", "analyzer/emit/EmitCode.cpp",
     "return \"INT32_C(\" + std::to_string(std::llround(e->value / plan_.exprs[e->id].price)) + \")\";",
     "return \"INT32_C(\" + std::to_string(std::llround(e->value / plan_.exprs[e->id].price) + 1) + \")\";",
     "constants one LSB off"),
    ("runtime", "runtime/fx_runtime.h", "    if (v >= 0 && v <= INT64_MAX - h)\n      return (v + h) / d;",
     "    if (v >= 0 && v <= INT64_MAX - h)\n      return (v + h - 1) / d;", "positive ties rounded down"),
    ("runtime", "runtime/fx_runtime.h", "  if (ea - eb > 32) {\n    if (a != 0)", "  if (ea - eb > 30) {\n    if (a != 0)",
     "exact comparison's shortcut two bits early"),
    ("runtime", "runtime/fx_runtime.h", "  if (r > d - r || (r == d - r && q >= 0)) /* ties away from zero */",
     "  if (r > d - r) /* ties away from zero */", "quotient ties rounded toward zero"),
    ("verify", "analyzer/verify/Verify.cpp", "  if (diff > v.err)\n    ++kr.above_bound;",
     "  if (diff > 2 * v.err)\n    ++kr.above_bound;", "verify tolerates twice the bound"),
    ("verify", "analyzer/verify/Verify.cpp", "  if (ld > 1e-12 * scale) {", "  if (ld > 1e-3 * scale) {",
     "verify blind to lowering differences"),
    ("runtime", "runtime/fx_runtime.h", "  return (e <= lo && hi - e > 31) ? lo : e;",
     "  return (e <= lo && hi - e > 62) ? lo : e;", "a wide sum aligned at a result price far finer than its operands"),
    ("roundoff", "analyzer/range/Analysis.cpp", "    if (!r.exprs[i].seen && res.exprs[i].seen) {",
     "    if (false) {", "arms only the fixed code reaches left unpriced"),
    ("scale", "analyzer/scale/Scale.cpp", "      if (v.scalar == ir::Scalar::Real && v.annot && v.annot->has_range) {",
     "      if (false) {", "an unused field's annotated price dropped"),
    ("verify", "analyzer/verify/Verify.cpp", "s.fixed < fr.lo || s.fixed > fr.hi;", "false;",
     "verify blind to fixed values outside their range"),
    ("exec", "analyzer/exec/Exec.cpp", "    throw std::runtime_error(\"call depth exceeded\");",
     "    return V{};", "the interpreter returns 0 past its call depth"),
]


def run(cmd, cwd, timeout):
    try:
        return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout).returncode
    except subprocess.TimeoutExpired:
        return -1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("src")
    ap.add_argument("build")
    ap.add_argument("--report")
    ap.add_argument("--only", help="comma-separated mutant numbers (1-based)")
    ap.add_argument("--previous", action="append", default=[],
                    help="an earlier --report of this script, or its printed lines: its results for the mutants "
                    "not run now are kept (marked as from that run), so a run split in parts gives one table")
    args = ap.parse_args()
    # the first failing golden kills a mutant: no need to run the rest
    lit = ["python3", "/usr/lib/llvm-14/build/utils/lit/lit.py", "-q", "--max-failures=1",
           os.path.join(args.build, "tests")]
    units = [os.path.join(args.build, "tests", t) for t in
             ("analyzer_tests", "runtime_nearest_tests", "runtime_truncate_tests")]
    fuzz = ["python3", os.path.join(args.src, "tests/fuzz/fxfuzz.py"), os.path.join(args.build, "analyzer/fxscale"),
            "--count", "40", "--seed", "3", "--work", os.path.join(args.build, "mutate-fuzz")]
    pick = set(int(x) for x in args.only.split(",")) if args.only else None
    env_tmp = os.path.join(args.build, "mutate-tmp")
    os.makedirs(env_tmp, exist_ok=True)
    os.environ["TMPDIR"] = env_tmp
    rows = []
    t0 = time.time()
    for n, (stage, rel, old, new, what) in enumerate(MUTANTS, 1):
        if pick and n not in pick:
            continue
        path = os.path.join(args.src, rel)
        original = open(path, "rb").read()
        text = original.decode()
        if text.count(old) != 1:
            rows.append((n, stage, what, "NOT PLANTED (snippet not unique or missing)"))
            print(f"{n:2} {stage:9} {what}: not planted", flush=True)
            continue
        try:
            open(path, "w").write(text.replace(old, new))
            if run(["ninja", "-C", args.build, "fxscale", "analyzer_tests", "runtime_nearest_tests",
                    "runtime_truncate_tests"], args.src, 900) != 0:
                verdict, by = "killed", "the build (a test program does not compile)"
            else:
                by = None
                for name, cmd in [("lit goldens", lit)] + [(os.path.basename(u), [u]) for u in units] + [("fuzz", fuzz)]:
                    if run(cmd, args.src, 1200) != 0:
                        by = name
                        break
                verdict = "killed" if by else "SURVIVED"
        finally:
            open(path, "wb").write(original)
            assert open(path, "rb").read() == original
        rows.append((n, stage, what, verdict + (f" by {by}" if by else "")))
        print(f"{n:2} {stage:9} {what}: {verdict}{' by ' + by if by else ''}", flush=True)
    run(["ninja", "-C", args.build, "fxscale", "analyzer_tests", "runtime_nearest_tests", "runtime_truncate_tests"],
        args.src, 900)  # the restored tree
    for prev in args.previous:
        for line in open(prev):
            done = {r[0] for r in rows}
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) != 4:  # a printed line: "NN stage what: result"
                parts = line.split(None, 2)
                if len(parts) == 3 and parts[0].isdigit() and ": " in parts[2]:
                    what, res = parts[2].rstrip("\n").rsplit(": ", 1)
                    cells = [parts[0], parts[1], what, res]
            if len(cells) == 4 and cells[0].isdigit() and int(cells[0]) not in done and \
                    not cells[3].startswith("not planted"):
                res = cells[3] if cells[3].endswith("(earlier run)") else cells[3] + " (earlier run)"
                rows.append((int(cells[0]), cells[1], cells[2], res))
    rows.sort(key=lambda r: r[0])
    planted = [r for r in rows if not r[3].startswith("NOT")]
    killed = [r for r in planted if r[3].startswith("killed")]
    rate = 100.0 * len(killed) / len(planted) if planted else 0
    summary = f"{len(killed)} of {len(planted)} planted bugs killed ({rate:.0f} %), {time.time() - t0:.0f} s"
    print(summary)
    if args.report:
        with open(args.report, "w") as f:
            f.write("# Mutation testing of the analyzer\n\nGenerated by `tests/tools/mutate.py` (see its header); "
                    "do not edit. One bug planted at a time by the script (restored by it), the tree rebuilt, and the "
                    "kill suite run: the lit goldens, the analyzer's and runtime's GoogleTests, and 40 random "
                    "programs through verify. A run may be split in parts (--previous): rows marked (earlier run) "
                    "come from an earlier part, against the same mutants.\n\n| # | stage | planted bug | result |\n|---|---|---|---|\n")
            for r in rows:
                f.write(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} |\n")
            f.write(f"\n{summary}.\n")
    sys.exit(0)


if __name__ == "__main__":
    main()
