// vs_sim_main.cpp: the `vs-sim` command: one Monte Carlo condition of the VS algorithm.
//
//   vs-sim [--runs N] [--seed S] [--case zero|20arcmin|60arcmin] [--noise off|on]
//          [--estimator dense|split] [--duration SEC] [--intervals A-B,...] [--threads N]
//          [--json FILE] [--quiet]
//
// Prints the paper's statistic per group beside the paper's Table 2 (and Table 1 for the
// noisy mode) and the observability of each parameter (final sigma over prior sigma).
// Unknown flags or values: prints what is accepted and exits 2.
#include "paper.h"
#include "sim.h"
#include "vs_fixed.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <algorithm>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

using namespace vssim;

namespace {

const char kUsage[] =
    "usage: vs-sim [--runs N] [--seed S] [--case zero|20arcmin|60arcmin] [--noise off|on|gyro-only]\n"
    "              [--estimator dense|split] [--duration SEC] [--threads N] [--meas-sigma R]\n"
    "              [--phase random|fixed] [--impl float|fixed] [--intervals A-B,...]\n"
    "              [--json FILE] [--quiet]\n"
    "  --runs N        Monte Carlo runs, 1..100000 (default 100)\n"
    "  --seed S        seed, a non-negative integer (default 1)\n"
    "  --case C        error case (default 20arcmin)\n"
    "  --noise M       off: the paper's noise-free conditions; on: ARW, gyro and GSP\n"
    "                  quantisation; gyro-only: ARW and gyro quantisation, exact GSP\n"
    "  --phase P       with noise: random (default): each run draws the zero phase of the\n"
    "                  GSP encoders and gyro counters; fixed: every run quantises on one grid\n"
    "  --estimator E   dense: the paper's 16-state filter; split: four 4-state filters\n"
    "                  (default split)\n"
    "  --duration SEC  flight segment, 60..3600 s (default 600)\n"
    "  --intervals L   the dispatcher's estimation intervals, seconds of flight, in order and\n"
    "                  inside it: e.g. 0-300,300-600 (default: one, the whole flight); the\n"
    "                  figures are of the calibration values after the last one\n"
    "  --threads N     worker threads, 0 = all cores (default 0)\n"
    "  --impl I        float: the compiled float code (default); fixed: the fixed-point C\n"
    "                  that fxscale emitted from it (split estimator, one thread; the\n"
    "                  dense estimator's: vs-dense-fixed)\n"
    "  --meas-sigma R  sigma of one cycle's residual (rad), 1e-12..1e-4 (default:\n"
    "                  1e-9 noise-free, 1.36e-6 with noise)\n"
    "  --json FILE     also write the result as JSON\n"
    "  --quiet         no progress line\n";

[[noreturn]] void usage_error(const std::string &what) {
  std::fprintf(stderr, "vs-sim: %s\n%s", what.c_str(), kUsage);
  std::exit(2);
}

long parse_int(const char *flag, const char *v, long lo, long hi) {
  char *end = nullptr;
  errno = 0;
  const long n = std::strtol(v, &end, 10);
  if (errno || end == v || *end || n < lo || n > hi)
    usage_error(std::string("invalid value '") + v + "' for " + flag);
  return n;
}

void print_row(const char *label, const double (&v)[4]) {
  std::printf("  %-22s %12.4g %12.4g %12.4g %12.4g\n", label, v[0], v[1], v[2], v[3]);
}
void print_row(const char *label, const GroupStat &g) {
  print_row(label, {g.alpha_arcsec, g.beta_arcsec, g.delta_percent, g.eps_arcsec_per_s});
}

} // namespace

int main(int argc, char **argv) {
  SimOptions opt;
  bool fixed = false;
  std::string json, intervals_text;
  bool json_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char * {
      if (i + 1 >= argc)
        usage_error("missing value for " + a);
      return argv[++i];
    };
    if (a == "--runs") {
      opt.runs = static_cast<int>(parse_int("--runs", value(), 1, 100000));
    } else if (a == "--seed") {
      opt.seed = static_cast<std::uint64_t>(parse_int("--seed", value(), 0, 1L << 62));
    } else if (a == "--case") {
      const std::string v = value();
      if (v == "zero") opt.error_case = Case::Zero;
      else if (v == "20arcmin") opt.error_case = Case::Arcmin20;
      else if (v == "60arcmin") opt.error_case = Case::Arcmin60;
      else usage_error("invalid value '" + v + "' for --case");
    } else if (a == "--noise") {
      const std::string v = value();
      if (v == "off") opt.noise = false;
      else if (v == "on") opt.noise = true;
      else if (v == "gyro-only") opt.noise = opt.gsp_exact = true;
      else usage_error("invalid value '" + v + "' for --noise");
    } else if (a == "--phase") {
      const std::string v = value();
      if (v == "random") opt.random_phase = true;
      else if (v == "fixed") opt.random_phase = false;
      else usage_error("invalid value '" + v + "' for --phase");
    } else if (a == "--estimator") {
      const std::string v = value();
      if (v == "dense") opt.estimator = Estimator::Dense;
      else if (v == "split") opt.estimator = Estimator::Split;
      else usage_error("invalid value '" + v + "' for --estimator");
    } else if (a == "--duration") {
      opt.duration_s = static_cast<double>(parse_int("--duration", value(), 60, 3600));
    } else if (a == "--intervals") {
      const std::string v = value();
      opt.intervals.clear();
      size_t pos = 0;
      while (pos <= v.size()) {
        const size_t comma = std::min(v.find(',', pos), v.size());
        const std::string item = v.substr(pos, comma - pos);
        const size_t dash = item.find('-');
        char *e1 = nullptr, *e2 = nullptr;
        const double a0 = dash == std::string::npos ? 0 : std::strtod(item.c_str(), &e1);
        const double b0 = dash == std::string::npos ? 0 : std::strtod(item.c_str() + dash + 1, &e2);
        if (dash == std::string::npos || e1 != item.c_str() + dash || e2 == item.c_str() + dash + 1 || *e2)
          usage_error("invalid value '" + v + "' for --intervals (A-B,C-D,... in seconds)");
        opt.intervals.emplace_back(a0, b0);
        pos = comma + 1;
      }
      intervals_text = v;
    } else if (a == "--threads") {
      opt.threads = static_cast<int>(parse_int("--threads", value(), 0, 256));
    } else if (a == "--meas-sigma") {
      const char *v = value();
      char *end = nullptr;
      opt.meas_sigma = std::strtod(v, &end);
      if (end == v || *end || !(opt.meas_sigma >= 1e-12 && opt.meas_sigma <= 1e-4))
        usage_error(std::string("invalid value '") + v + "' for --meas-sigma");
    } else if (a == "--json") {
      json = value();
      json_given = true;
    } else if (a == "--impl") {
      const std::string v = value();
      if (v == "float") fixed = false;
      else if (v == "fixed") fixed = true;
      else usage_error("invalid value '" + v + "' for --impl");
    } else if (a == "--quiet") {
      opt.progress = false;
    } else if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else {
      usage_error("unknown argument '" + a + "'");
    }
  }

  if (json_given) {
    // an output that cannot be written is an error before any work (nothing is created or
    // truncated here: the file is written once the run is done)
    if (json.empty() || json.back() == '/')
      usage_error("--json needs a file name");
    const size_t slash = json.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : json.substr(0, slash);
    struct stat st {};
    const bool exists = ::stat(json.c_str(), &st) == 0;
    if ((exists && (!S_ISREG(st.st_mode) || ::access(json.c_str(), W_OK) != 0)) ||
        (!exists && ::access(dir.c_str(), W_OK) != 0)) {
      std::fprintf(stderr, "vs-sim: --json '%s': cannot write there (%s)\n", json.c_str(),
                   exists ? (S_ISREG(st.st_mode) ? "not writable" : "not a regular file") : "no writable directory");
      return 2;
    }
  }
  const Truth truth = make_truth(Trajectory(opt.duration_s));
  try {
    (void)schedule_for(opt.intervals, truth.intervals() + 1);
  } catch (const std::invalid_argument &e) {
    usage_error(std::string("--intervals ") + intervals_text + ": " + e.what());
  }
  if (fixed && opt.estimator != Estimator::Split) {
    std::fprintf(stderr, "vs-sim: --impl fixed runs the split estimator's emitted code; the dense "
                         "estimator's is its own build (the two share the blocks' names, so a program "
                         "links one): build/bench/vs-dense-fixed flies it (reports/dense-fixed.md); use "
                         "--estimator split here\n");
    return 2;
  }
  if (fixed) {
    // The fixed-point code holds the configurations inside VsConfig's ranges only; the
    // noise-free run's conditioning sigma (1e-9) is outside on purpose (vs.h).
    const double ms = opt.meas_sigma > 0 ? opt.meas_sigma : config_for(opt.error_case, opt.noise).meas_sigma;
    if (!(ms >= vs::kMinMeasSigma && ms <= vs::kMaxMeasSigma)) {
      std::fprintf(stderr,
                   "vs-sim: --impl fixed: the measurement sigma %g is outside the fixed-point envelope "
                   "[%g, %g] (VsConfig::meas_sigma in algorithm/vs/vs.h)%s\n",
                   ms, vs::kMinMeasSigma, vs::kMaxMeasSigma,
                   opt.noise ? "" : "; the noise-free run's 1e-9 is for the float filter: add --meas-sigma 1.36e-6");
      return 2;
    }
    opt.threads = 1; // the checked build's counters are global
  }
  vsfixed::reset_counters();
  const MonteCarloResult r = fixed ? monte_carlo(truth, opt, [](const SimOptions &) { return vsfixed::make_fixed(); })
                                   : monte_carlo(truth, opt);

  if (fixed)
    std::printf("fixed point (fxscale emit, checked build): %ld overflows, %ld fx::range violations\n",
                vsfixed::overflows(), vsfixed::assumption_violations());
  std::printf("VS Monte Carlo: case %s, noise %s%s, estimator %s, %d runs, seed %llu, %.0f s "
              "(%d cycles%s%s), %.2f s wall\n",
              case_name(opt.error_case), opt.noise ? (opt.gsp_exact ? "gyro-only" : "on") : "off",
              opt.noise ? (opt.random_phase ? " (random quantiser phase)" : " (one quantiser phase)") : "",
              estimator_name(opt.estimator), opt.runs,
              static_cast<unsigned long long>(opt.seed), opt.duration_s, r.runs[0].cycles,
              intervals_text.empty() ? "" : " in the last interval; intervals ", intervals_text.c_str(), r.wall_s);
  std::printf("  %-22s %12s %12s %12s %12s\n", "statistic", "alpha (\")", "beta (\")",
              "delta (%)", "eps (\"/s)");
  print_row("measured", r.stat);
  print_row("paper Table 2", paper_table2(opt.error_case));
  print_row("paper Table 1 (3s)", paper_table1_stability());
  print_row("  its gyro's mean m", r.detail.m);
  print_row("  its gyro's sigma", r.detail.s);
  print_row("NEES (expected 1)", r.detail.nees);
  std::printf("  observability (final sigma / prior sigma), gyro 1..4:\n");
  const char *groups[4] = {"alpha", "beta", "delta", "eps"};
  for (int g = 0; g < 4; ++g) {
    std::printf("    %-6s", groups[g]);
    for (int k = 0; k < vs::kGyros; ++k)
      std::printf(" %10.3g", r.sigma_ratio_mean[g * vs::kGyros + k]);
    std::printf("\n");
  }
  if (fixed && (vsfixed::overflows() > 0 || vsfixed::assumption_violations() > 0)) {
    std::fprintf(stderr, "vs-sim: the fixed-point run is not valid: %ld overflows, %ld fx::range violations\n",
                 vsfixed::overflows(), vsfixed::assumption_violations());
    if (vsfixed::overflows() > 0)
      std::fprintf(stderr, "  first overflow at %s\n", vsfixed::first_overflow_site().c_str());
    if (vsfixed::assumption_violations() > 0)
      std::fprintf(stderr, "  first fx::range violated at %s\n", vsfixed::first_violation_site().c_str());
    return 1;
  }
  if (json_given) {
    std::ofstream f(json);
    f << to_json(opt, r);
    if (!f) {
      std::fprintf(stderr, "vs-sim: cannot write '%s'\n", json.c_str());
      return 1;
    }
  }
  return 0;
}
