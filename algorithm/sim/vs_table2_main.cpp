// vs_table2_main.cpp: `vs-table2`, which regenerates reports/table2.md.
//
//   vs-table2 [--runs N] [--seed S] [--out FILE] [--json-dir DIR]
//
// Runs every condition of the paper's Table 2 (zero, 20', 60'), noise-free and with noise,
// with both estimators, plus the error-budget and observability studies, and writes the
// Markdown report with each target and whether it is met. Generated: never edit the output.
#include "paper.h"
#include "sim.h"
#include "vs_fixed.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

using namespace vssim;

namespace {

[[noreturn]] void usage_error(const std::string &what) {
  std::fprintf(stderr,
               "vs-table2: %s\nusage: vs-table2 [--runs N] [--seed S] [--out FILE] "
               "[--json-dir DIR]\n  --runs N  Monte Carlo runs per condition, 2..100000 "
               "(default 100)\n",
               what.c_str());
  std::exit(2);
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

struct Cell {
  SimOptions opt;
  MonteCarloResult res;
  bool fixed = false; // the fixed-point C that fxscale emitted (split estimator)
};

std::string noise_label(const SimOptions &o) {
  return o.noise ? (o.gsp_exact ? "gyro noise only" : "ARW + quantisation") : "none (paper)";
}

double get(const GroupStat &g, int i) {
  return i == 0 ? g.alpha_arcsec : i == 1 ? g.beta_arcsec : i == 2 ? g.delta_percent
                                                                   : g.eps_arcsec_per_s;
}

} // namespace

int main(int argc, char **argv) {
  int runs = 100;
  std::uint64_t seed = 1;
  std::string out = "reports/table2.md", json_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc)
      usage_error(a.rfind("--", 0) == 0 ? "missing value for " + a : "unknown argument '" + a + "'");
    const std::string v = argv[++i];
    char *end = nullptr;
    if (a == "--runs") {
      const long n = std::strtol(v.c_str(), &end, 10);
      if (*end || n < 2 || n > 100000)
        usage_error("invalid value '" + v + "' for --runs");
      runs = static_cast<int>(n);
    } else if (a == "--seed") {
      const long long n = std::strtoll(v.c_str(), &end, 10);
      if (*end || n < 0)
        usage_error("invalid value '" + v + "' for --seed");
      seed = static_cast<std::uint64_t>(n);
    } else if (a == "--out") {
      out = v;
    } else if (a == "--json-dir") {
      json_dir = v;
    } else {
      usage_error("unknown argument '" + a + "'");
    }
  }

  const Truth truth = make_truth(Trajectory(600.0));
  std::vector<Cell> cells;
  for (Case c : {Case::Zero, Case::Arcmin20, Case::Arcmin60})
    for (int noise = 0; noise < 2; ++noise)
      for (Estimator e : {Estimator::Dense, Estimator::Split}) {
        Cell cell;
        cell.opt.error_case = c;
        cell.opt.noise = noise != 0;
        cell.opt.estimator = e;
        cell.opt.runs = runs;
        cell.opt.seed = seed;
        cell.res = monte_carlo(truth, cell.opt);
        cells.push_back(cell);
        if (e == Estimator::Split && noise) { // and the same in fixed point, through fxscale emit
          Cell fx = cell;
          fx.fixed = true;
          fx.opt.threads = 1; // the checked build's counters are global
          fx.res = monte_carlo(truth, fx.opt, [](const SimOptions &) { return vsfixed::make_fixed(); });
          cells.push_back(fx);
        }
        if (!json_dir.empty()) {
          std::ofstream(json_dir + "/" + case_name(c) + "-" + (noise ? "on" : "off") + "-" +
                        estimator_name(e) + ".json")
              << to_json(cell.opt, cell.res);
        }
      }
  // Error budget: the realistic mode without the GSP quantisation.
  Cell budget;
  budget.opt.noise = budget.opt.gsp_exact = true;
  budget.opt.runs = runs;
  budget.opt.seed = seed;
  budget.res = monte_carlo(truth, budget.opt);

  // The same realistic mode with one quantiser phase shared by every run (the runs then
  // share one realisation of the quantisation error: a mean error, not noise).
  Cell one_phase;
  one_phase.opt.noise = true;
  one_phase.opt.random_phase = false;
  one_phase.opt.runs = runs;
  one_phase.opt.seed = seed;
  one_phase.res = monte_carlo(truth, one_phase.opt);

  // The program's schedule (the dispatcher's estimation intervals, paper Fig. 3): the same
  // flights estimated over one interval, two, and one that starts late; float and fixed point.
  struct Schedule {
    const char *label;
    std::vector<std::pair<double, double>> intervals;
    MonteCarloResult flt, fix;
    long overflows = 0, violations = 0;
  };
  std::vector<Schedule> schedules = {{"one interval, 0–600 s (the table above)", {}, {}, {}},
                                     {"two intervals, 0–300 s and 300–600 s", {{0, 300}, {300, 600}}, {}, {}},
                                     {"one interval, 100–600 s", {{100, 600}}, {}, {}}};
  for (Schedule &sc : schedules) {
    SimOptions o;
    o.noise = true;
    o.runs = runs;
    o.seed = seed;
    o.intervals = sc.intervals;
    sc.flt = monte_carlo(truth, o);
    o.threads = 1;
    vsfixed::reset_counters();
    sc.fix = monte_carlo(truth, o, [](const SimOptions &) { return vsfixed::make_fixed(); });
    sc.overflows = vsfixed::overflows();
    sc.violations = vsfixed::assumption_violations();
  }

  // Speed: 100 runs of one 600 s case (noise on, the costliest), truth included.
  SimOptions speed;
  speed.noise = true;
  speed.runs = 100;
  speed.seed = seed;
  speed.progress = false;
  const auto t0 = std::chrono::steady_clock::now();
  const Truth truth2 = make_truth(Trajectory(600.0));
  const MonteCarloResult speed_res = monte_carlo(truth2, speed);
  const double speed_wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Observability of eps against flight time (noise on, split).
  std::map<int, double> eps_obs;
  for (int dur : {600, 1800, 3600}) {
    SimOptions o;
    o.noise = true;
    o.runs = std::min(runs, 20);
    o.seed = seed;
    o.duration_s = dur;
    o.progress = false;
    const MonteCarloResult r = monte_carlo(make_truth(Trajectory(dur)), o);
    double m = 0;
    for (int k = 0; k < vs::kGyros; ++k)
      m += r.sigma_ratio_mean[3 * vs::kGyros + k] / vs::kGyros;
    eps_obs[dur] = m;
  }

  std::ostringstream md;
  md << "# Table 2: the VS algorithm in float against the paper\n\n"
     << "Generated by `vs-table2 --runs " << runs << " --seed " << seed
     << "` (run by the README's main command); do not edit. " << runs
     << " Monte Carlo runs per condition, 600 s default trajectory (algorithm/README.md), "
        "statistic per group: max over gyros of 3·sqrt(m² + σ²) of the final error x − x̂. "
        "Paper values are its Table 2 (noise-free); the noisy rows are compared with its "
        "Table 1 in-run stability (3σ). With noise every run draws the gyro noise, the 16 "
        "errors, and the zero phase of the GSP angle encoders and of the gyro pulse counters "
        "(uniform over one LSB: a unit is switched on at an arbitrary angle).\n\n";
  md << "| condition | sensor noise | estimator | α (″) | β (″) | δ (%) | ε (″/s) |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const Cell &c : cells)
    md << "| " << case_name(c.opt.error_case) << " | " << noise_label(c.opt) << " | "
       << estimator_name(c.opt.estimator) << (c.fixed ? ", fixed point (fxscale emit)" : "") << " | "
       << fmt(c.res.stat.alpha_arcsec) << " | "
       << fmt(c.res.stat.beta_arcsec) << " | " << fmt(c.res.stat.delta_percent) << " | "
       << fmt(c.res.stat.eps_arcsec_per_s) << " |\n";
  for (Case c : {Case::Zero, Case::Arcmin20, Case::Arcmin60}) {
    const GroupStat p = paper_table2(c);
    md << "| " << case_name(c) << " | paper Table 2 | — | " << fmt(p.alpha_arcsec) << " | "
       << fmt(p.beta_arcsec) << " | " << fmt(p.delta_percent) << " | "
       << fmt(p.eps_arcsec_per_s) << " |\n";
  }
  const GroupStat t1 = paper_table1_stability();
  md << "| — | paper Table 1 stability | — | " << fmt(t1.alpha_arcsec) << " | "
     << fmt(t1.beta_arcsec) << " | " << fmt(t1.delta_percent) << " | "
     << fmt(t1.eps_arcsec_per_s) << " |\n\n";

  // Targets.
  md << "## Targets\n\n| target | measured (worst of both estimators) | limit | met |\n"
     << "|---|---|---|---|\n";
  const char *gname[4] = {"α", "β", "δ", "ε"};
  const char *gunit[4] = {"″", "″", " %", " ″/s"};
  bool all_met = true;
  auto worst = [&](Case c, bool noise, int g) {
    double w = 0;
    for (const Cell &cell : cells)
      if (cell.opt.error_case == c && cell.opt.noise == noise && !cell.fixed)
        w = std::fmax(w, get(cell.res.stat, g));
    return w;
  };
  auto row = [&](const std::string &what, double measured, double limit, const char *unit) {
    const bool met = measured <= limit;
    all_met = all_met && met;
    md << "| " << what << " | " << fmt(measured) << unit << " | " << fmt(limit) << unit
       << " | " << (met ? "yes" : "**no**") << " |\n";
    return met;
  };
  for (Case c : {Case::Arcmin20, Case::Arcmin60})
    for (int g = 0; g < 4; ++g)
      row(std::string("noise-free ") + case_name(c) + ", " + gname[g] + " ≤ paper",
          worst(c, false, g), get(paper_table2(c), g), gunit[g]);
  const double zero_lim[4] = {0.01, 0.01, 1e-5, 1e-5};
  for (int g = 0; g < 4; ++g)
    row(std::string("noise-free zero, ") + gname[g] + " (method error)", worst(Case::Zero, false, g),
        zero_lim[g], gunit[g]);
  bool noisy_met = true;
  for (Case c : {Case::Arcmin20, Case::Arcmin60})
    for (int g = 0; g < 3; ++g)
      noisy_met &= row(std::string("with noise, ") + case_name(c) + ", " + gname[g] +
                           " < Table 1 stability",
                       worst(c, true, g), get(t1, g), gunit[g]);
  // Consistency: the filter's own σ against its actual error, NEES per group (expected 1).
  for (Case c : {Case::Arcmin20, Case::Arcmin60})
    for (const Cell &cell : cells)
      if (cell.opt.error_case == c && cell.opt.noise && !cell.fixed)
        for (int g = 0; g < 3; ++g) {
          const double nees = cell.res.detail.nees[g];
          const bool met = nees >= 0.8 && nees <= 1.25;
          all_met = all_met && met;
          md << "| with noise, " << case_name(c) << ", " << estimator_name(cell.opt.estimator) << ", " << gname[g]
             << ": NEES (the filter's σ against its error) | " << fmt(nees) << " | 0.8 .. 1.25 | "
             << (met ? "yes" : "**no**") << " |\n";
        }
  row("100 runs of one 600 s case (noise on, truth included), wall", speed_wall, 60.0, " s");
  // The fixed-point code fxscale emitted against the float split estimator, with noise.
  for (Case c : {Case::Zero, Case::Arcmin20, Case::Arcmin60})
    for (int g = 0; g < 4; ++g) {
      const Cell *fl = nullptr, *fx = nullptr;
      for (const Cell &cell : cells)
        if (cell.opt.error_case == c && cell.opt.noise && cell.opt.estimator == Estimator::Split)
          (cell.fixed ? fx : fl) = &cell;
      if (!fl || !fx)
        continue;
      const double ratio = get(fx->res.stat, g) / get(fl->res.stat, g);
      row(std::string("with noise, ") + case_name(c) + ", " + (g == 3 ? "ε" : gname[g]) +
              ": fixed point within 10 % of float (split)",
          100.0 * std::fabs(ratio - 1.0), 10.0, " %");
    }
  (void)speed_res;

  // m and σ separately, and the consistency, of every noisy cell.
  md << "\n## With noise: mean error m, spread σ and consistency\n\n"
     << "Per group, the gyro that sets the statistic: its mean error m and standard deviation "
        "σ over the runs (3·sqrt(m² + σ²) is the statistic above), and NEES, the mean over runs "
        "and gyros of (x − x̂)² / σ̂² with σ̂ the filter's own final σ: 1 for a filter that knows "
        "its accuracy, above 1 overconfident, below 1 pessimistic. The last row quantises every "
        "run on one grid (the encoders' and counters' phase fixed, as before this table drew it): "
        "its mean error is one realisation of the quantisation shared by all runs.\n\n"
     << "| condition | estimator | α m / σ (″) | β m / σ (″) | δ m / σ (%) | ε m / σ (″/s) | NEES α | NEES β | NEES δ | NEES ε |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  auto detail_row = [&](const Cell &c, const std::string &label) {
    md << "| " << case_name(c.opt.error_case) << label << " | " << estimator_name(c.opt.estimator)
       << (c.fixed ? ", fixed point" : "");
    for (int g = 0; g < 4; ++g)
      md << " | " << fmt(c.res.detail.m[g]) << " / " << fmt(c.res.detail.s[g]);
    for (int g = 0; g < 4; ++g)
      md << " | " << fmt(c.res.detail.nees[g]);
    md << " |\n";
  };
  for (const Cell &c : cells)
    if (c.opt.noise)
      detail_row(c, "");
  detail_row(one_phase, ", one quantiser phase");

  md << "\n## Error budget with noise (20arcmin, split)\n\n"
     << "| sensor noise | α (″) | β (″) | δ (%) | ε (″/s) |\n|---|---|---|---|---|\n";
  auto find = [&](Case c, bool noise, Estimator e) -> const Cell & {
    for (const Cell &cell : cells)
      if (cell.opt.error_case == c && cell.opt.noise == noise && cell.opt.estimator == e && !cell.fixed)
        return cell;
    std::abort();
  };
  const Cell &nf = find(Case::Arcmin20, false, Estimator::Split);
  const Cell &wn = find(Case::Arcmin20, true, Estimator::Split);
  for (const Cell *c : {&nf, &wn, static_cast<const Cell *>(&budget)})
    md << "| " << noise_label(c->opt) << " | " << fmt(c->res.stat.alpha_arcsec) << " | "
       << fmt(c->res.stat.beta_arcsec) << " | " << fmt(c->res.stat.delta_percent) << " | "
       << fmt(c->res.stat.eps_arcsec_per_s) << " |\n";
  md << "\nThe difference between the last two rows is the GSP angle quantisation (1″ LSB). Its "
        "error enters a cycle's residual where the cycle's window begins and ends: with a "
        "rectangular window, the full error of one sample at each end (consecutive residuals "
        "negatively correlated, shared by all four gyros, which a white per-gyro R does not "
        "model); with the tapered window (vs_config.h kRamp = "
     << vs::kRamp << " intervals) each of the ramps' samples with weight 1/" << vs::kRamp
     << ", so their independent errors average. The window and R's model are in "
        "algorithm/README.md (\"With noise: the measurement window\"), with the alternatives "
        "measured.";
  if (!noisy_met)
    md << " Where a noisy cell above misses its target, this is the reason: without the GSP "
          "quantisation the same runs give the last row.";
  md << "\n\n## The program's schedule (20arcmin, with noise, split)\n\n"
        "The dispatcher (paper Fig. 3; algorithm/README.md, \"The program\") estimates over a schedule of "
        "intervals: each restarts from the calibration values with the prior covariance (block 4.0) and "
        "ends with the final correction, which makes its estimates the calibration values the gyro output "
        "is corrected with. The figures are of the calibration values after the last interval; fixed "
        "point is the emitted code running the whole program (checked build).\n\n"
        "| schedule | α (″) | β (″) | δ (%) | ε (″/s) | fixed point: α (″) | β (″) | δ (%) | ε (″/s) | "
        "overflows, violated fx::range |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Schedule &sc : schedules)
    md << "| " << sc.label << " | " << fmt(sc.flt.stat.alpha_arcsec) << " | " << fmt(sc.flt.stat.beta_arcsec)
       << " | " << fmt(sc.flt.stat.delta_percent) << " | " << fmt(sc.flt.stat.eps_arcsec_per_s) << " | "
       << fmt(sc.fix.stat.alpha_arcsec) << " | " << fmt(sc.fix.stat.beta_arcsec) << " | "
       << fmt(sc.fix.stat.delta_percent) << " | " << fmt(sc.fix.stat.eps_arcsec_per_s) << " | " << sc.overflows
       << ", " << sc.violations << " |\n";
  md << "\nA later interval starts again from the prior covariance: it does not use what the earlier "
        "one learnt beyond its estimates, so the last interval's length sets the accuracy.";
  md << "\n\n## Observability (final σ / prior σ, mean over runs, 20arcmin, split)\n\n"
     << "| parameter | gyro 1 | gyro 2 | gyro 3 | gyro 4 | gyro 1 | gyro 2 | gyro 3 | gyro 4 |\n"
     << "|---|---|---|---|---|---|---|---|---|\n"
     << "| | noise-free | | | | with noise | | | |\n";
  for (int g = 0; g < 4; ++g) {
    md << "| " << gname[g];
    for (const Cell *c : {&nf, &wn})
      for (int k = 0; k < vs::kGyros; ++k)
        md << " | " << fmt(c->res.sigma_ratio_mean[g * vs::kGyros + k]);
    md << " |\n";
  }
  const vs::VsConfig cfg = config_for(Case::Arcmin20, true);
  md << "\nε with noise, mean over gyros of final σ / prior σ against flight time (same "
        "profile stretched, " << std::min(runs, 20) << " runs each): ";
  for (auto &kv : eps_obs)
    md << kv.first << " s: " << fmt(kv.second) << "; ";
  md << "a ratio near 1 means the flight segment teaches little about the bias: the "
        "modelled noise of one cycle's residual (" << fmt(cfg.meas_sigma) << " rad) is "
     << fmt(cfg.meas_sigma / (cfg.sig_bias * vs::kTcycle))
     << " times the prior 1σ of ε·T (" << fmt(cfg.sig_bias * vs::kTcycle)
     << " rad), and ε's influence function T is constant, so only flight time helps, "
        "as its square root.\n";
  md << "\nAll targets met: " << (all_met ? "yes" : "no") << ".\n";

  std::ofstream f(out);
  f << md.str();
  if (!f) {
    std::fprintf(stderr, "vs-table2: cannot write '%s'\n", out.c_str());
    return 1;
  }
  std::printf("wrote %s (%d runs per condition)\n", out.c_str(), runs);
  for (const Schedule &sc : schedules)
    if (sc.overflows > 0 || sc.violations > 0) {
      std::fprintf(stderr, "vs-table2: the fixed-point program (%s) had %ld overflows, %ld violated fx::range\n",
                   sc.label, sc.overflows, sc.violations);
      return 1;
    }
  return 0;
}
