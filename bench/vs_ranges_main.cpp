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
// Flights of a stress profile (vssim::Profile::Envelope) are checked for soundness too. Then
// the slack against the ascent is split in two by witnesses, real calls of the kernels inside
// the annotations: the stress flights, and a search of the box the analysis starts from
// (box_search.h). The envelope (how far the annotated inputs and state let a value go beyond
// the ascent) and the analysis' own over-approximation (static max against the largest
// witness).
//
//   vs-ranges [--runs N] [--box-calls N] [--out FILE] [--list]
#include "box_search.h"
#include "verify/Verify.h"
#include "vs_fx.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

namespace {

struct Args {
  int runs = 100;
  std::string out = "reports/ranges.md";
  bool list = false;      // --list: every proven value's slack to stdout
  long box_calls = 40000; // per kernel, for the box search (0: no search)
};

// -1 when the arguments hold, else the exit status.
int parse_args(int argc, char **argv, Args &args) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      args.runs = std::atoi(argv[++i]);
    else if (a == "--out" && i + 1 < argc)
      args.out = argv[++i];
    else if (a == "--box-calls" && i + 1 < argc)
      args.box_calls = std::atol(argv[++i]);
    else if (a == "--list")
      args.list = true;
    else {
      std::fprintf(stderr, "usage: vs-ranges [--runs N] [--box-calls N] [--out FILE] [--list]\n");
      return 2;
    }
  }
  if (args.runs < 1 || args.runs > 100000) {
    std::fprintf(stderr, "vs-ranges: --runs must be in 1..100000\n");
    return 2;
  }
  if (args.box_calls < 0 || args.box_calls > 10000000) {
    std::fprintf(stderr, "vs-ranges: --box-calls must be in 0..10000000\n");
    return 2;
  }
  return -1;
}

constexpr vssim::Estimator est = vssim::Estimator::Split;

// Where a value's static bound comes from: an input's annotation (the user's envelope,
// never written by a kernel), loop-carried state (annotated, written: its annotation or the
// proven hull of its stores), or computation from those (locals, results).
const char *const kClass[] = {"annotated inputs (never written)", "loop-carried state (annotated, written)",
                              "computed (locals, results)"};

// What the flights observed: the ascent (each condition against the compiled float run) and
// the stress profile, and the states the box search starts from.
struct Flights {
  vsfx::Observations obs, stress;
  std::vector<boxsearch::Seed> seeds, stress_seeds; // ascent, stress flights
  std::string cond; // the rows of the IR-against-compiled table
  double wall = 0;  // of the instrumented ascent runs
  int stress_runs = 0;
};

void fly(const fx::driver::Analysis &a, int runs, Flights &fl) {
  const vssim::Truth truth = vssim::make_truth(vssim::Trajectory(600.0));
  auto options = [&](vssim::Case c, bool noise, int n) {
    vssim::SimOptions o;
    o.error_case = c;
    o.noise = noise;
    o.estimator = est;
    o.runs = n;
    if (!noise)
      o.meas_sigma = 1e-6;
    return o;
  };
  // Seeds for the box search: the objects on entry to steps that run the estimator (the
  // cycle's last interval), at a few cycles of every run.
  const fx::verify::CellMap st_cells = fx::verify::cells_of(vsfx::analysed(a), "VsState"),
                            f_cells = fx::verify::cells_of(vsfx::analysed(a), "VsSplit"),
                            in_cells = fx::verify::cells_of(vsfx::analysed(a), "VsInput");
  std::mutex seeds_mu;
  bool stress_flight = false; // set while the stress flights run (before their threads start)
  auto capture = [&](const fx::exec::Machine &m, int state, int filter, int input) {
    if (m.get(state, "n_intervals") != vs::kT0PerCycle - 1)
      return;
    const int c = static_cast<int>(m.get(state, "n_cycles"));
    if (c != 2 && c != 20 && c != 100 && c != 300 && c != 600)
      return;
    boxsearch::Seed sd;
    auto take = [&](const fx::verify::CellMap &cm, int obj, const char *name) {
      std::vector<double> &v = sd.cells[name];
      for (const std::string &p : cm.path)
        v.push_back(m.get(obj, p));
    };
    take(st_cells, state, "VsState");
    take(f_cells, filter, "VsSplit");
    take(in_cells, input, "VsInput");
    std::lock_guard<std::mutex> l(seeds_mu);
    (stress_flight ? fl.stress_seeds : fl.seeds).push_back(std::move(sd));
  };
  std::ostringstream cond;
  const auto t0 = std::chrono::steady_clock::now();
  for (vssim::Case c : {vssim::Case::Zero, vssim::Case::Arcmin20, vssim::Case::Arcmin60})
    for (bool noise : {false, true}) {
      vssim::SimOptions o = options(c, noise, runs);
      o.progress = true;
      const vssim::MonteCarloResult ir = vssim::monte_carlo(truth, o, [&](const vssim::SimOptions &) {
        auto impl = std::make_unique<vsfx::IrImpl>(a, est, fx::exec::Mode::Float, &fl.obs);
        impl->before_step = capture;
        return impl;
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
      cond << "| " << vssim::case_name(c) << " | " << (noise ? "on" : "off") << " | " << runs << " | "
           << ir.stat.alpha_arcsec << " | " << compiled.stat.alpha_arcsec << " | " << mismatch << " |\n";
    }
  fl.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fl.cond = cond.str();

  // Flights of the stress profile (vssim::Profile::Envelope: the GSP ranges swept at rates
  // near the gyros' saturation): more real calls, near the annotated envelope, for the
  // soundness check and as witnesses and seeds of the box search. Not part of the tightness
  // figures against the flight above.
  fl.stress_runs = std::max(2, runs / 10);
  {
    const vssim::Truth st = vssim::make_truth(vssim::Trajectory(600.0, vssim::Profile::Envelope));
    stress_flight = true;
    for (vssim::Case c : {vssim::Case::Zero, vssim::Case::Arcmin20, vssim::Case::Arcmin60})
      for (bool noise : {false, true}) {
        vssim::monte_carlo(st, options(c, noise, fl.stress_runs), [&](const vssim::SimOptions &) {
          auto impl = std::make_unique<vsfx::IrImpl>(a, est, fx::exec::Mode::Float, &fl.stress);
          impl->before_step = capture;
          return impl;
        });
      }
  }
}

struct Worst {
  double bits;
  std::string name;
};

// Soundness and tightness over the proven values.
struct Tightness {
  int proven = 0, outside = 0, assumed_keys = 0, stress_outside = 0;
  std::vector<double> slack;
  std::vector<double> by_class[3];
  std::vector<Worst> worst;
  std::string violations, assumed; // table rows
  double median = 0, max_slack = 0;
};

Tightness tightness(const fx::driver::Analysis &a, const Flights &fl, bool list) {
  Tightness t;
  std::ostringstream violations, assumed;
  for (size_t k = 0; k < a.r.values.size(); ++k) {
    const auto &v = a.r.values[k];
    if (!v.seen || v.scalar != fx::ir::Scalar::Real || v.global)
      continue;
    // what the ascent and the stress flights observed (a value either reached is checked)
    const fx::exec::Observed o = k < fl.obs.keys.size() ? fl.obs.keys[k] : fx::exec::Observed{};
    const fx::exec::Observed so = k < fl.stress.keys.size() ? fl.stress.keys[k] : fx::exec::Observed{};
    if (!o.seen && !so.seen)
      continue;
    auto inside = [&](const fx::exec::Observed &x) { return !x.seen || (v.range.lo <= x.lo && x.hi <= v.range.hi); };
    auto observed = [&](const fx::exec::Observed &x) {
      std::ostringstream c;
      if (x.seen)
        c << "[" << x.lo << ", " << x.hi << "] | " << (inside(x) ? "held" : "**violated**");
      else
        c << "not reached | ";
      return c.str();
    };
    if (v.assumed) {
      ++t.assumed_keys;
      assumed << "| `" << v.name << "` | " << v.range.str() << " | " << observed(o) << " | " << observed(so) << " |\n";
      continue;
    }
    ++t.proven;
    if (!inside(o)) {
      ++t.outside;
      violations << "| `" << v.name << "` | ascent | " << v.range.str() << " | [" << o.lo << ", " << o.hi << "] |\n";
    }
    if (!inside(so)) {
      ++t.stress_outside;
      violations << "| `" << v.name << "` | stress | " << v.range.str() << " | [" << so.lo << ", " << so.hi << "] |\n";
    }
    const double om = o.seen ? std::max(std::fabs(o.lo), std::fabs(o.hi)) : 0.0, sm = v.range.mag();
    if (om > 0 && std::isfinite(sm)) {
      const double b = std::log2(sm / om);
      t.slack.push_back(b);
      t.worst.push_back({b, v.name});
      const bool annotated = v.annot && v.annot->has_range;
      t.by_class[annotated ? (v.written ? 1 : 0) : 2].push_back(b);
    }
  }
  std::sort(t.slack.begin(), t.slack.end());
  if (list)
    for (const Worst &w : t.worst)
      std::printf("%.3f %s\n", w.bits, w.name.c_str());
  std::sort(t.worst.begin(), t.worst.end(), [](const Worst &x, const Worst &y) { return x.bits > y.bits; });
  t.median = t.slack.empty() ? 0 : t.slack[t.slack.size() / 2];
  t.max_slack = t.slack.empty() ? 0 : t.slack.back();
  t.violations = violations.str();
  t.assumed = assumed.str();
  return t;
}

// The box search: witnesses beyond the flight, and what is left to the analysis (the
// report's section; a witness outside a proven range counts as an observation outside).
std::string box_section(const fx::driver::Analysis &a, Flights &fl, Tightness &t, const Args &args) {
  std::ostringstream box;
  boxsearch::Options bo;
  bo.max_calls = args.box_calls;
  bo.random_points = args.box_calls / 3;
  // In an order that does not depend on the threads' timing: the stress flights' states
  // first (nearest the envelope), then the ascent's, evenly thinned to an eighth of the calls.
  auto by_value = [](const boxsearch::Seed &x, const boxsearch::Seed &y) { return x.cells < y.cells; };
  std::sort(fl.seeds.begin(), fl.seeds.end(), by_value);
  std::sort(fl.stress_seeds.begin(), fl.stress_seeds.end(), by_value);
  const size_t want = static_cast<size_t>(args.box_calls / 8);
  for (size_t i = 0; i < fl.stress_seeds.size() && bo.seeds.size() < want; ++i)
    bo.seeds.push_back(fl.stress_seeds[i]);
  const size_t room = want - bo.seeds.size();
  for (size_t i = 0; i < room && i < fl.seeds.size(); ++i)
    bo.seeds.push_back(fl.seeds[fl.seeds.size() <= room ? i : i * fl.seeds.size() / room]);
  bo.known.assign(a.r.values.size(), 0.0);
  for (const vsfx::Observations *ob : {&fl.obs, &fl.stress})
    for (size_t k = 0; k < ob->keys.size() && k < bo.known.size(); ++k)
      if (ob->keys[k].seen)
        bo.known[k] = std::max(bo.known[k], std::max(std::fabs(ob->keys[k].lo), std::fabs(ob->keys[k].hi)));
  std::fprintf(stderr, "vs-ranges: searching the analysis' entry box (%ld calls per kernel)\n", args.box_calls);
  const boxsearch::Result br = boxsearch::search(a, bo);
  struct Split {
    double total, envelope, analysis, stress; // stress: the part of the envelope a stress flight shows
    std::string name;
  };
  std::vector<Split> sp;
  std::vector<double> env_c[3], ana_c[3], env_all, ana_all, stress_all;
  int beyond_static = 0; // a witness above the static max: unsound (must be 0)
  std::ostringstream above;
  for (size_t k = 0; k < a.r.values.size(); ++k) {
    const auto &v = a.r.values[k];
    if (!v.seen || v.scalar != fx::ir::Scalar::Real || v.global || v.assumed || k >= fl.obs.keys.size())
      continue;
    const double sm = v.range.mag();
    const double bm = k < br.max_mag.size() && br.seen[k] ? br.max_mag[k] : 0.0;
    if (bm > sm * (1 + 1e-12)) {
      ++beyond_static;
      above << "| `" << v.name << "` | " << v.range.str() << " | " << bm << " |\n";
    }
    const fx::exec::Observed &o = fl.obs.keys[k];
    if (!o.seen || !std::isfinite(sm))
      continue;
    const double om = std::max(std::fabs(o.lo), std::fabs(o.hi));
    if (om <= 0)
      continue;
    const double stm = k < fl.stress.keys.size() && fl.stress.keys[k].seen
                           ? std::max(std::fabs(fl.stress.keys[k].lo), std::fabs(fl.stress.keys[k].hi))
                           : 0.0;
    const double w = std::max({om, stm, bm});
    const Split s{std::log2(sm / om), std::log2(w / om), std::log2(sm / w), std::log2(std::max(om, stm) / om),
                  v.name};
    sp.push_back(s);
    const bool annotated = v.annot && v.annot->has_range;
    const int c = annotated ? (v.written ? 1 : 0) : 2;
    env_c[c].push_back(s.envelope);
    ana_c[c].push_back(s.analysis);
    env_all.push_back(s.envelope);
    stress_all.push_back(s.stress);
    ana_all.push_back(s.analysis);
  }
  auto med = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  auto mx = [](const std::vector<double> &v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
  box << "## Where the slack comes from: the annotated envelope or the analysis\n\n"
         "The static range of a value covers every call of every kernel from any inputs and state inside "
         "the ranges the analysis starts them from (annotations; the refined entry of state), not only "
         "the calls one flight profile makes. Witnesses, real calls in which a value goes beyond the "
         "ascent flights, come from two sources: flights of a stress profile (the GSP ranges swept at "
         "rates near the gyros' saturation, "
      << fl.stress_runs << " runs of each of the 6 conditions) and a search of the box (each kernel run in "
         "the reference interpreter in float from "
      << args.box_calls << " points per kernel at most: states of the flights, random points with each input "
         "at an end of its range, at 0 or uniform, then coordinate ascent and hill climbing for each value "
         "still loose; a call that violates an fx::range assumption is discarded). With w = the largest of "
         "the ascent's, the stress flights' and the search's maxima per value, the slack log2(static max / "
         "ascent max) splits into the envelope log2(w / ascent max), which no sound analysis of these "
         "annotations can remove, and the analysis' own slack log2(static max / w), an upper bound of its "
         "over-approximation (a better search can only lower it). Search time: "
      << br.seconds << " s.\n\n"
      << "| measure | median (bits) | worst (bits) | values |\n|---|---|---|---|\n"
      << "| slack against the ascent flights (as above) | " << t.median << " | " << t.max_slack << " | " << sp.size()
      << " |\n"
      << "| envelope: witness beyond the ascent | " << med(env_all) << " | " << mx(env_all) << " | |\n"
      << "| of which the stress flights show | " << med(stress_all) << " | " << mx(stress_all) << " | |\n"
      << "| the analysis' own slack (static max / witness) | " << med(ana_all) << " | " << mx(ana_all)
      << " | |\n\n"
      << "Values whose own slack is above 1 bit: " << std::count_if(ana_all.begin(), ana_all.end(), [](double b) {
           return b > 1;
         })
      << "; above 4 bits: " << std::count_if(ana_all.begin(), ana_all.end(), [](double b) { return b > 4; })
      << " (of " << ana_all.size() << "). Against the witnesses, the tightness targets (median ≤ 1, worst ≤ 4) "
      << (med(ana_all) <= 1 && mx(ana_all) <= 4 ? "are met" : med(ana_all) <= 1 ? "are met for the median, not shown for the worst" : "are not met")
      << ".\n\n"
      << "Witnesses above their static max (each would be a soundness bug; must be 0): " << beyond_static
      << ".\n\n";
  if (beyond_static)
    box << "| value | static range | witness max |\n|---|---|---|\n" << above.str() << "\n";
  box << "| values | envelope median | envelope worst | analysis median | analysis worst |\n"
         "|---|---|---|---|---|\n";
  for (int c = 0; c < 3; ++c)
    box << "| " << kClass[c] << " | " << med(env_c[c]) << " | " << mx(env_c[c]) << " | " << med(ana_c[c])
        << " | " << mx(ana_c[c]) << " |\n";
  box << "\nThe search per kernel (rejected: an fx::range assumption of the kernel violated at that "
         "point; errors: an index out of bounds or a value that is not finite):\n\n"
         "| kernel | calls | from flight seeds | rejected | errors |\n|---|---|---|---|---|\n";
  for (const boxsearch::KernelStats &ks : br.kernels) {
    if (!ks.skipped.empty())
      box << "| `" << ks.name << "` | not searched: " << ks.skipped << " | | | |\n";
    else
      box << "| `" << ks.name << "` | " << ks.calls << " | " << ks.seeded << " | " << ks.rejected << " | "
          << ks.errors << " |\n";
  }
  // The 15 values first by `by`, split.
  auto top15 = [&](const char *title, double Split::*by) {
    std::sort(sp.begin(), sp.end(), [&](const Split &x, const Split &y) { return x.*by > y.*by; });
    box << "\nThe 15 values " << title << ":\n\n"
        << "| value | against the ascent | envelope | of which stress flights | the analysis' own |\n"
           "|---|---|---|---|---|\n";
    for (size_t i = 0; i < sp.size() && i < 15; ++i)
      box << "| `" << sp[i].name << "` | " << sp[i].total << " | " << sp[i].envelope << " | " << sp[i].stress
          << " | " << sp[i].analysis << " |\n";
  };
  top15("loosest against the ascent, split", &Split::total);
  top15("with the most slack of the analysis' own", &Split::analysis);
  box << "\n";
  if (args.list)
    for (const Split &s : sp)
      std::printf("split %.3f %.3f %.3f %s\n", s.total, s.envelope, s.analysis, s.name.c_str());
  if (beyond_static)
    t.outside += beyond_static; // a witness outside a proven range fails the run like an observation
  return box.str();
}

std::string report(const Args &args, const Flights &fl, const Tightness &t, const std::string &box) {
  std::ostringstream md;
  md << "# Soundness and tightness of fxscale's ranges on the VS algorithm\n\n"
        "Generated by `vs-ranges --runs " << args.runs << "` (run by the README's main command); do not edit. "
        "The split estimator's sources, analysed by fxscale, run in fxscale's reference interpreter in "
        "float, driven by the truth simulation; every value each run holds is observed. "
        "Noise-free runs use meas_sigma = 1e-6, the floor of VsConfig's fixed-point envelope (the float "
        "Table 2 uses 1e-9 for conditioning only, outside that envelope).\n\n";
  md << "## The instrumented run is the float algorithm\n\n"
        "| case | noise | runs | α statistic, IR (″) | α statistic, compiled (″) | largest estimate difference (rad) |\n"
        "|---|---|---|---|---|---|\n" << fl.cond
     << "\nWall time of the instrumented runs: " << fl.wall << " s (" << fl.obs.ops << " interpreted operations).\n\n";
  md << "## Soundness\n\n"
     << "| measure | value | target |\n|---|---|---|\n"
     << "| proven values observed | " << t.proven << " | |\n"
     << "| observed outside their proven range (ascent flights) | " << t.outside << " | 0 |\n"
     << "| observed outside their proven range (stress flights, " << fl.stress_runs << " runs per condition) | "
     << t.stress_outside << " | 0 |\n"
     << "| fx::range and fx::assume assumptions violated (evaluations, ascent) | " << fl.obs.assumption_violations << " | reported |\n"
     << "| fx::range and fx::assume assumptions violated (evaluations, stress) | " << fl.stress.assumption_violations
     << " | reported |\n"
     << "| assumed values observed | " << t.assumed_keys << " | |\n\n";
  if (t.outside || t.stress_outside)
    md << "| value | flights | static range | observed |\n|---|---|---|---|\n" << t.violations << "\n";
  md << "Assumed values (their ranges rest on the fx::range statements in the source), static range "
        "against what the runs showed:\n\n| value | assumed range | observed (ascent) | assumption | "
        "observed (stress) | assumption |\n|---|---|---|---|---|---|\n"
     << t.assumed << "\n";
  md << "## Tightness (proven values with a nonzero observed maximum)\n\n"
     << "| measure | bits | target |\n|---|---|---|\n"
     << "| median of log2(static max / observed max) | " << t.median << " | ≤ 1 |\n"
     << "| worst | " << t.max_slack << " | ≤ 4 |\n\n"
     << "Targets met: " << (t.outside == 0 && t.median <= 1 && t.max_slack <= 4 ? "yes" : "no") << ".\n\n"
     << "By where the static bound comes from (the slack of an input is its annotation's envelope "
        "against the flight's: the gyro's saturation, 14.3 °/s, against a profile below 5 °/s; the "
        "analysis adds nothing there):\n\n| values | count | median slack (bits) | worst (bits) |\n|---|---|---|---|\n";
  for (int c = 0; c < 3; ++c) {
    std::vector<double> v = t.by_class[c];
    std::sort(v.begin(), v.end());
    md << "| " << kClass[c] << " | " << v.size() << " | " << (v.empty() ? 0 : v[v.size() / 2]) << " | "
       << (v.empty() ? 0 : v.back()) << " |\n";
  }
  md << "\nThe 15 loosest values:\n\n| value | bits of slack |\n|---|---|\n";
  for (size_t i = 0; i < t.worst.size() && i < 15; ++i)
    md << "| `" << t.worst[i].name << "` | " << t.worst[i].bits << " |\n";
  md << "\n" << box;
  return md.str();
}

} // namespace

int main(int argc, char **argv) {
  Args args;
  if (const int status = parse_args(argc, argv, args); status >= 0)
    return status;
  auto a = vsfx::analyse_vs(est);
  if (a->status != fx::driver::Status::Ok) {
    std::fprintf(stderr, "vs-ranges: analysis failed: %s\n", a->error.c_str());
    return 1;
  }
  Flights fl;
  fly(*a, args.runs, fl);
  Tightness t = tightness(*a, fl, args.list);
  const std::string box = args.box_calls > 0 ? box_section(*a, fl, t, args) : std::string();
  const std::string md = report(args, fl, t, box);
  std::ofstream f(args.out);
  f << md;
  if (!f) {
    std::fprintf(stderr, "vs-ranges: cannot write %s\n", args.out.c_str());
    return 1;
  }
  std::printf("wrote %s: %d proven values, %d outside, median slack %.2f bits, worst %.2f bits\n", args.out.c_str(),
              t.proven, t.outside, t.median, t.max_slack);
  return t.outside == 0 && t.stress_outside == 0 ? 0 : 1;
}
