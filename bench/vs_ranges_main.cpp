// vs_ranges_main.cpp: `vs-ranges`: soundness and tightness of fxscale's ranges on the VS
// algorithm, by an instrumented float run.
//
// The VS sources are analysed (split estimator, the recommended one), then the simulation
// drives the analysed IR in fxscale's reference interpreter in float (bit-identical to the
// compiled code: the run also checks the estimates against the compiled float run), over
// every case, with and without noise, observing every value. Reported:
//  - soundness: values observed outside their proven static range (must be 0), and every
//    violation of an assumed one (fx::range statements; annotations of state);
//  - tightness: per proven value with a nonzero observed maximum, log2(static max / observed
//    max): median and worst;
//  - the input contract: the noise-free runs use meas_sigma = 1e-6 (the floor of the
//    fixed-point envelope of VsConfig) instead of the float table's 1e-9.
//
//   vs-ranges [--runs N] [--out FILE]
#include "vs_fx.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

int main(int argc, char **argv) {
  int runs = 100;
  std::string out = "reports/ranges.md";
  bool list = false; // --list: every proven value's slack to stdout
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if (a == "--out" && i + 1 < argc)
      out = argv[++i];
    else if (a == "--list")
      list = true;
    else {
      std::fprintf(stderr, "usage: vs-ranges [--runs N] [--out FILE] [--list]\n");
      return 2;
    }
  }
  if (runs < 1 || runs > 100000) {
    std::fprintf(stderr, "vs-ranges: --runs must be in 1..100000\n");
    return 2;
  }
  const auto est = vssim::Estimator::Split;
  auto a = vsfx::analyse_vs(est);
  if (a->status != fx::driver::Status::Ok) {
    std::fprintf(stderr, "vs-ranges: analysis failed: %s\n", a->error.c_str());
    return 1;
  }
  const vssim::Truth truth = vssim::make_truth(vssim::Trajectory(600.0));
  vsfx::Observations obs;
  double worst_mismatch = 0;
  std::ostringstream cond;
  const auto t0 = std::chrono::steady_clock::now();
  for (vssim::Case c : {vssim::Case::Zero, vssim::Case::Arcmin20, vssim::Case::Arcmin60})
    for (bool noise : {false, true}) {
      vssim::SimOptions o;
      o.error_case = c;
      o.noise = noise;
      o.estimator = est;
      o.runs = runs;
      o.progress = true;
      if (!noise)
        o.meas_sigma = 1e-6;
      const vssim::MonteCarloResult ir = vssim::monte_carlo(truth, o, [&](const vssim::SimOptions &) {
        return std::make_unique<vsfx::IrImpl>(*a, est, fx::exec::Mode::Float, &obs);
      });
      const vssim::MonteCarloResult compiled = vssim::monte_carlo(truth, [&] {
        vssim::SimOptions q = o;
        q.progress = false;
        return q;
      }());
      double mismatch = 0;
      for (int r = 0; r < runs; ++r)
        for (int k = 0; k < vs::kGyros; ++k) {
          mismatch = std::max(mismatch, std::fabs(ir.runs[r].estimate.alpha[k] - compiled.runs[r].estimate.alpha[k]));
          mismatch = std::max(mismatch, std::fabs(ir.runs[r].estimate.delta[k] - compiled.runs[r].estimate.delta[k]));
        }
      worst_mismatch = std::max(worst_mismatch, mismatch);
      cond << "| " << vssim::case_name(c) << " | " << (noise ? "on" : "off") << " | " << runs << " | "
           << ir.stat.alpha_arcsec << " | " << compiled.stat.alpha_arcsec << " | " << mismatch << " |\n";
    }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Soundness and tightness over the proven values.
  int proven = 0, outside = 0, assumed_keys = 0;
  std::vector<double> slack;
  struct Worst {
    double bits;
    std::string name;
  };
  // Where a value's static bound comes from: an input's annotation (the user's envelope,
  // never written by a kernel), loop-carried state (annotated, written: its annotation or
  // the proven hull of its stores), or computation from those (locals, results).
  const char *kClass[] = {"annotated inputs (never written)", "loop-carried state (annotated, written)",
                          "computed (locals, results)"};
  std::vector<double> by_class[3];
  std::vector<Worst> worst;
  std::ostringstream violations, assumed;
  for (size_t k = 0; k < a->r.values.size(); ++k) {
    const auto &v = a->r.values[k];
    if (!v.seen || v.scalar != fx::ir::Scalar::Real || v.global || k >= obs.keys.size())
      continue;
    const fx::exec::Observed &o = obs.keys[k];
    if (!o.seen)
      continue;
    if (v.assumed) {
      ++assumed_keys;
      assumed << "| `" << v.name << "` | " << v.range.str() << " | [" << o.lo << ", " << o.hi << "] | "
              << (v.range.lo <= o.lo && o.hi <= v.range.hi ? "held" : "**violated**") << " |\n";
      continue;
    }
    ++proven;
    if (o.lo < v.range.lo || o.hi > v.range.hi) {
      ++outside;
      violations << "| `" << v.name << "` | " << v.range.str() << " | [" << o.lo << ", " << o.hi << "] |\n";
    }
    const double om = std::max(std::fabs(o.lo), std::fabs(o.hi)), sm = v.range.mag();
    if (om > 0 && std::isfinite(sm)) {
      const double b = std::log2(sm / om);
      slack.push_back(b);
      worst.push_back({b, v.name});
      const bool annotated = v.annot && v.annot->has_range;
      by_class[annotated ? (v.written ? 1 : 0) : 2].push_back(b);
    }
  }
  std::sort(slack.begin(), slack.end());
  if (list)
    for (const Worst &w : worst)
      std::printf("%.3f %s\n", w.bits, w.name.c_str());
  std::sort(worst.begin(), worst.end(), [](const Worst &x, const Worst &y) { return x.bits > y.bits; });
  const double median = slack.empty() ? 0 : slack[slack.size() / 2];
  const double max_slack = slack.empty() ? 0 : slack.back();

  std::ostringstream md;
  md << "# Soundness and tightness of fxscale's ranges on the VS algorithm\n\n"
        "Generated by `vs-ranges --runs " << runs << "` (run by the README's main command); do not edit. "
        "The split estimator's sources, analysed by fxscale, run in fxscale's reference interpreter in "
        "float, driven by the truth simulation; every value each run holds is observed. "
        "Noise-free runs use meas_sigma = 1e-6, the floor of VsConfig's fixed-point envelope (the float "
        "Table 2 uses 1e-9 for conditioning only, outside that envelope).\n\n";
  md << "## The instrumented run is the float algorithm\n\n"
        "| case | noise | runs | α statistic, IR (″) | α statistic, compiled (″) | largest estimate difference (rad) |\n"
        "|---|---|---|---|---|---|\n" << cond.str()
     << "\nWall time of the instrumented runs: " << wall << " s (" << obs.ops << " interpreted operations).\n\n";
  md << "## Soundness\n\n"
     << "| measure | value | target |\n|---|---|---|\n"
     << "| proven values observed | " << proven << " | |\n"
     << "| observed outside their proven range | " << outside << " | 0 |\n"
     << "| fx::range assumptions violated (evaluations) | " << obs.assumption_violations << " | reported |\n"
     << "| assumed values observed | " << assumed_keys << " | |\n\n";
  if (outside)
    md << "| value | static range | observed |\n|---|---|---|\n" << violations.str() << "\n";
  md << "Assumed values (their ranges rest on the fx::range statements in the source), static range "
        "against what the runs showed:\n\n| value | assumed range | observed | assumption |\n|---|---|---|---|\n"
     << assumed.str() << "\n";
  md << "## Tightness (proven values with a nonzero observed maximum)\n\n"
     << "| measure | bits | target |\n|---|---|---|\n"
     << "| median of log2(static max / observed max) | " << median << " | ≤ 1 |\n"
     << "| worst | " << max_slack << " | ≤ 4 |\n\n"
     << "Targets met: " << (outside == 0 && median <= 1 && max_slack <= 4 ? "yes" : "no") << ".\n\n"
     << "By where the static bound comes from (the slack of an input is its annotation's envelope "
        "against the flight's: the gyro's saturation, 14.3 °/s, against a profile below 5 °/s; the "
        "analysis adds nothing there):\n\n| values | count | median slack (bits) | worst (bits) |\n|---|---|---|---|\n";
  for (int c = 0; c < 3; ++c) {
    std::vector<double> &v = by_class[c];
    std::sort(v.begin(), v.end());
    md << "| " << kClass[c] << " | " << v.size() << " | " << (v.empty() ? 0 : v[v.size() / 2]) << " | "
       << (v.empty() ? 0 : v.back()) << " |\n";
  }
  md << "\nThe 15 loosest values:\n\n| value | bits of slack |\n|---|---|\n";
  for (size_t i = 0; i < worst.size() && i < 15; ++i)
    md << "| `" << worst[i].name << "` | " << worst[i].bits << " |\n";
  std::ofstream f(out);
  f << md.str();
  if (!f) {
    std::fprintf(stderr, "vs-ranges: cannot write %s\n", out.c_str());
    return 1;
  }
  std::printf("wrote %s: %d proven values, %d outside, median slack %.2f bits, worst %.2f bits\n", out.c_str(),
              proven, outside, median, max_slack);
  return outside == 0 ? 0 : 1;
}
