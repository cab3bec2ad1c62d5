#!/usr/bin/env python3
"""rescale.py: the users' loop on the VS algorithm, timed (issue 10's target: a one-line
change re-analysed, re-emitted, one case re-verified and diffed in under 30 s).

For each one-line change: copy algorithm/vs into WORK, accept its analysis as the baseline
(the state before the change; not timed), change the one line, then time
  1. fxscale analyze --baseline (the comparison, and the new JSON report),
  2. fxscale emit (the new C sources),
  3. fxscale verify of the kernel the change concerns,
  4. fxscale diff --format json of the two reports.
The values whose price moved are then computed here, from the two JSON reports, without
fxscale's diff, and compared with the price entries of fxscale's diff: they must name
exactly the same values. Writes a Markdown report; exit 1 if they do not (the times are
figures of the report, not verdicts: the test suite runs this too, on a noisy machine).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

KERNELS = "split|block0|block4[13]"
SOURCES = ["vs/vs_blocks.cpp", "vs/vs_dense.cpp", "vs/vs_split.cpp"]
FLAGS = ["--", "-std=c++17", "-Ivs"]

# (title, file, the line as it is, the line after the change, the kernel to verify)
CASES = [
    ("a range: the scale-factor bound, 4 times wider (the estimates, their saturation, the corrected output)",
     "vs/vs_config.h",
     "constexpr double kMaxScale = 2.0 * 5.0 * (0.01e-2 / 3.0);",
     "constexpr double kMaxScale = 4 * 2.0 * 5.0 * (0.01e-2 / 3.0);", "block43_correct"),
    ("one line of block 4.3: the scale-factor estimate saturated at half its bound", "vs/vs_blocks.cpp",
     "    s.xhat.delta[k] = fmin(fmax(s.xhat.delta[k] + dx.delta[k], -kMaxScale), kMaxScale);",
     "    s.xhat.delta[k] = fmin(fmax(s.xhat.delta[k] + dx.delta[k], -0.5 * kMaxScale), 0.5 * kMaxScale);",
     "block43_correct"),
    ("one line of block 4.1: the gimbal-rate assumption doubled", "vs/vs_blocks.cpp",
     "      dq[c] = fx::range(acc_dq, -kMaxT0GimbalStep, kMaxT0GimbalStep);",
     "      dq[c] = fx::range(acc_dq, -2 * kMaxT0GimbalStep, 2 * kMaxT0GimbalStep);", "block41_influence"),
]


def run(cmd, cwd, ok=(0,)):
    t0 = time.monotonic()
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    dt = time.monotonic() - t0
    if p.returncode not in ok:
        sys.stderr.write("rescale: %s exited %d\n%s%s" % (" ".join(cmd), p.returncode, p.stdout, p.stderr[-4000:]))
        raise SystemExit(1)
    return dt, p.stdout


def prices(path):
    with open(path) as f:
        return {v["name"]: v["price"] for v in json.load(f)["values"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fxscale")
    ap.add_argument("--src", required=True, help="the repository root")
    ap.add_argument("--work", required=True, help="scratch directory (created; inside the build tree)")
    ap.add_argument("--report", required=True)
    args = ap.parse_args()
    fx = os.path.abspath(args.fxscale)
    rows, details, failed = [], [], False
    for n, (title, path, before, after, kernel) in enumerate(CASES):
        work = os.path.abspath(os.path.join(args.work, "case%d" % n))
        if os.path.isdir(work):
            shutil.rmtree(work)
        os.makedirs(work)
        shutil.copytree(os.path.join(args.src, "algorithm", "vs"), os.path.join(work, "vs"))
        os.remove(os.path.join(work, "vs", "baseline-split.json"))
        analyze = [fx, "analyze"] + SOURCES + ["--kernels=" + KERNELS]
        run(analyze + ["--baseline", "base.json", "--accept"] + FLAGS, work)
        with open(os.path.join(work, path)) as f:
            lines = f.read().split("\n")
        hits = [i for i, l in enumerate(lines) if l == before]
        if len(hits) != 1:
            sys.stderr.write("rescale: the line to change is not once in %s: %r\n" % (path, before))
            return 1
        lines[hits[0]] = after
        with open(os.path.join(work, path), "w") as f:
            f.write("\n".join(lines))
        t_an, diff_text = run(analyze + ["--baseline", "base.json", "--format", "json", "-o", "new.json"] + FLAGS,
                              work, ok=(0, 1))
        t_em, _ = run([fx, "emit"] + SOURCES + ["--kernels=" + KERNELS, "--unroll=16", "-o", "gen"] + FLAGS, work)
        t_ve, _ = run([fx, "verify"] + SOURCES + ["--kernels=^%s$" % kernel, "--trials", "200"] + FLAGS, work)
        t_di, dj = run([fx, "diff", "base.json", "new.json", "--format", "json"], work, ok=(0, 1))
        total = t_an + t_em + t_ve + t_di
        old, new = prices(os.path.join(work, "base.json")), prices(os.path.join(work, "new.json"))
        moved = sorted(k for k in set(old) | set(new) if k in old and k in new and old[k] != new[k])
        named = sorted(c["name"] for c in json.loads(dj)["changes"] if c["kind"] == "price")
        same = moved == named
        failed = failed or not same  # the time is a figure for the report, never a test verdict
        rows.append("| %s (`%s:%d`) | %.1f | %.1f | %.1f (`%s`) | %.1f | **%.1f** | %d | %s |" % (
            title, path, hits[0] + 1, t_an, t_em, t_ve, kernel, t_di, total, len(moved),
            "yes" if same else "**no**: diff names %s, the reports differ in %s" % (named, moved)))
        section = diff_text[diff_text.find("prices moved"):]
        section = section[:section.find("\nranges") if "\nranges" in section else len(section)]
        details.append("### %s\n\n`%s`, line %d:\n\n```\n- %s\n+ %s\n```\n\nWhat `fxscale analyze --baseline` "
                       "printed as prices moved (file paths as given):\n\n```\n%s\n```\n" % (
                           title, path, hits[0] + 1, before.strip(), after.strip(),
                           section.strip() if moved else "(no price moved)"))
    with open(args.report, "w") as f:
        f.write("# Re-scaling the VS algorithm after a one-line change\n\n"
                "Generated by `bench/rescale.py` (run by the README's main command); do not edit. Each "
                "change is made to a copy of `algorithm/vs` whose analysis was accepted as the baseline "
                "just before; the four steps are timed one after the other, wall clock, on this machine "
                "(2 cores, shared with nothing else of the main job). Target: under 30 s in all, and the "
                "diff names exactly the values whose price moved (checked here against the two JSON "
                "reports, without fxscale's diff).\n\n"
                "| change | analyze --baseline (s) | emit (s) | verify one kernel, 200 calls (s) | diff (s) | "
                "total (s) | prices moved | diff names exactly them |\n|---|---|---|---|---|---|---|---|\n")
        f.write("\n".join(rows) + "\n\n" + "\n".join(details))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
