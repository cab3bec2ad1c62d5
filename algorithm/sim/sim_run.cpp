// sim_run.cpp: one run of the VS algorithm against the truth, the Monte Carlo, the
// statistic and the JSON record.
#include "sim.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <thread>

namespace vssim {
namespace {

// The compiled float code, either estimator.
class Compiled : public Impl {
public:
  explicit Compiled(Estimator kind) : kind_(kind) {}
  void start(const vs::VsConfig &cfg) override {
    if (kind_ == Estimator::Dense)
      vs::vs_start_dense(s_, cfg);
    else
      vs::vs_start_split(s_, cfg);
  }
  int step(const vs::VsInput &in) override {
    if (kind_ == Estimator::Dense)
      return vs::vs_step_dense(s_, dense_, in, out_);
    return vs::vs_step_split(s_, split_, in, out_);
  }
  vs::VsParams estimate() const override { return s_.xhat; }
  vs::VsParams calibration() const override { return s_.calib; }
  void output(vs::VsOutput &out) const override { out = out_; }
  int cycles() const override { return s_.n_cycles; }
  double sigma_ratio(int i) const override {
    const int group = i / vs::kGyros, k = i % vs::kGyros;
    if (kind_ == Estimator::Dense)
      return std::sqrt(dense_.P[i][i]) / s_.sig0[group];
    double r2 = 0.0;
    for (int j = 0; j < 4; ++j)
      r2 += split_.S[k][group][j] * split_.S[k][group][j];
    return std::sqrt(r2);
  }

private:
  Estimator kind_;
  vs::VsState s_{};
  vs::VsDense dense_{};
  vs::VsSplit split_{};
  vs::VsOutput out_{};
};

} // namespace

std::unique_ptr<Impl> make_compiled(Estimator e) { return std::make_unique<Compiled>(e); }

namespace {

std::uint64_t run_seed(std::uint64_t seed, int run) {
  // splitmix64 of (seed, run): independent streams, same for any thread count.
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(run) + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double quantise(double v, double lsb) { return std::nearbyint(v / lsb) * lsb; }

} // namespace

RunResult run_one(const Truth &truth, const SimOptions &opt, int run_index) {
  Compiled impl(opt.estimator);
  return run_one(truth, opt, run_index, impl);
}

RunResult run_one(const Truth &truth, const SimOptions &opt, int run_index, Impl &f) {
  std::mt19937_64 rng(run_seed(opt.seed, run_index));
  RunResult res;
  // the truth: the calibration values known before the flight plus the in-run change drawn
  const vs::VsParams change = draw_errors(opt.error_case, rng);
  for (int k = 0; k < vs::kGyros; ++k) {
    res.truth.alpha[k] = opt.prior.alpha[k] + change.alpha[k];
    res.truth.beta[k] = opt.prior.beta[k] + change.beta[k];
    res.truth.delta[k] = opt.prior.delta[k] + change.delta[k];
    res.truth.eps[k] = opt.prior.eps[k] + change.eps[k];
  }
  std::normal_distribution<double> n01(0.0, 1.0);

  // The actual sensitive axes of this run's unit.
  Eigen::Vector3d axis[vs::kGyros];
  for (int k = 0; k < vs::kGyros; ++k)
    axis[k] = actual_matrix(k, res.truth.alpha[k], res.truth.beta[k]).col(0);

  vs::VsConfig cfg = config_for(opt.error_case, opt.noise);
  if (opt.meas_sigma > 0.0)
    cfg.meas_sigma = opt.meas_sigma;
  cfg.prior = opt.prior;
  cfg.schedule = schedule_for(opt.intervals, truth.intervals() + 1);
  f.start(cfg);

  // The quantisers' zero phase (SimOptions::random_phase), drawn after the errors so that a
  // run's errors do not depend on it.
  double gsp_phase[3] = {0, 0, 0}, gyro_phase[vs::kGyros] = {0, 0, 0, 0};
  if (opt.noise && opt.random_phase) {
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (double &p : gsp_phase)
      p = u(rng) * vs::kGspLsb;
    for (double &p : gyro_phase)
      p = u(rng) * vs::kGyroLsb;
  }

  // Gyro output with the residual carried: the cumulative output angle is quantised, the
  // increment is the difference of successive quantised values.
  double cum[vs::kGyros], cum_q[vs::kGyros];
  for (int k = 0; k < vs::kGyros; ++k) {
    cum[k] = gyro_phase[k];
    cum_q[k] = quantise(gyro_phase[k], vs::kGyroLsb);
  }
  const double arw_tick = kArwRadPerSqrtS * std::sqrt(vs::kDt);
  vs::VsInput in;
  const int n_int = truth.intervals();
  for (int c = 0; c <= n_int; ++c) {
    for (int t = 0; t < vs::kTicksPerT0; ++t) {
      for (int k = 0; k < vs::kGyros; ++k) {
        double inc = 0.0;
        if (c > 0) {
          const Eigen::Vector3d &w = truth.tick_angle[(c - 1) * vs::kTicksPerT0 + t];
          const double noise = opt.noise ? arw_tick * n01(rng) : 0.0;
          inc = distort(axis[k].dot(w) + noise, res.truth.delta[k], res.truth.eps[k], vs::kDt);
        }
        if (opt.noise) {
          cum[k] += inc;
          const double q = quantise(cum[k], vs::kGyroLsb);
          in.dgamma[t][k] = q - cum_q[k];
          cum_q[k] = q;
        } else {
          in.dgamma[t][k] = inc;
        }
      }
    }
    const Eigen::Vector3d &q = truth.gsp[c];
    const bool quantise_gsp = opt.noise && !opt.gsp_exact;
    // an encoder reads its angle from its own zero: the count of (q + phase), less the phase
    // the unit's software knows at switch-on
    in.psi = quantise_gsp ? quantise(q[0] + gsp_phase[0], vs::kGspLsb) - gsp_phase[0] : q[0];
    in.theta = quantise_gsp ? quantise(q[1] + gsp_phase[1], vs::kGspLsb) - gsp_phase[1] : q[1];
    in.gamma = quantise_gsp ? quantise(q[2] + gsp_phase[2], vs::kGspLsb) - gsp_phase[2] : q[2];
    f.step(in);
  }
  res.estimate = f.calibration(); // what the program delivers: the last final correction's
  res.cycles = f.cycles();
  const double prior[4] = {cfg.sig_misalign, cfg.sig_misalign, cfg.sig_scale, cfg.sig_bias};
  for (int i = 0; i < vs::kParams; ++i) {
    res.sigma_ratio[i] = f.sigma_ratio(i);
    res.sigma[i] = res.sigma_ratio[i] * prior[i / vs::kGyros];
  }
  return res;
}

namespace {
double param(const vs::VsParams &p, int i) {
  const int g = i / vs::kGyros, k = i % vs::kGyros;
  return g == 0 ? p.alpha[k] : g == 1 ? p.beta[k] : g == 2 ? p.delta[k] : p.eps[k];
}
// report units of each group: arcsec, arcsec, percent, arcsec/s
const double kUnit[4] = {1.0 / vs::kArcsec, 1.0 / vs::kArcsec, 100.0, 1.0 / vs::kArcsec};

// Over the runs, the mean m and the variance (unbiased, at least 0) of parameter i's final
// error x − x̂, and the paper's statistic of that parameter, 3 sqrt(m² + σ²).
struct Moments {
  double m = 0, var = 0;
  double stat() const { return 3.0 * std::sqrt(m * m + var); }
};
Moments moments(const std::vector<RunResult> &runs, int i) {
  const double n = static_cast<double>(runs.size());
  Moments mo;
  double m2 = 0.0;
  for (const RunResult &r : runs) {
    const double e = param(r.truth, i) - param(r.estimate, i);
    mo.m += e;
    m2 += e * e;
  }
  mo.m /= n;
  mo.var = n > 1 ? std::fmax((m2 - n * mo.m * mo.m) / (n - 1), 0.0) : 0.0;
  return mo;
}
// The gyro whose parameter of group g sets the group's statistic.
int worst_gyro(const std::vector<RunResult> &runs, int g) {
  int worst = 0;
  for (int k = 1; k < vs::kGyros; ++k)
    if (moments(runs, g * vs::kGyros + k).stat() > moments(runs, g * vs::kGyros + worst).stat())
      worst = k;
  return worst;
}
} // namespace

GroupDetail group_detail(const std::vector<RunResult> &runs) {
  GroupDetail d{};
  const double n = static_cast<double>(runs.size());
  for (int g = 0; g < 4; ++g) {
    const Moments mo = moments(runs, g * vs::kGyros + worst_gyro(runs, g));
    d.m[g] = mo.m * kUnit[g];
    d.s[g] = std::sqrt(mo.var) * kUnit[g];
    double nees = 0.0;
    for (int i = g * vs::kGyros; i < (g + 1) * vs::kGyros; ++i)
      for (const RunResult &r : runs) {
        const double e = param(r.truth, i) - param(r.estimate, i);
        nees += r.sigma[i] > 0 ? e * e / (r.sigma[i] * r.sigma[i]) : 0.0;
      }
    d.nees[g] = n > 0 ? nees / (n * vs::kGyros) : 0.0;
  }
  return d;
}

GroupStat group_stat(const std::vector<RunResult> &runs) {
  auto stat = [&](int g) { return moments(runs, g * vs::kGyros + worst_gyro(runs, g)).stat(); };
  GroupStat g;
  g.alpha_arcsec = stat(0) / vs::kArcsec;
  g.beta_arcsec = stat(1) / vs::kArcsec;
  g.delta_percent = stat(2) * 100.0;
  g.eps_arcsec_per_s = stat(3) / vs::kArcsec;
  return g;
}

MonteCarloResult monte_carlo(const Truth &truth, const SimOptions &opt, const ImplFactory &factory) {
  MonteCarloResult out;
  out.runs.resize(opt.runs);
  const auto t0 = std::chrono::steady_clock::now();
  int threads = opt.threads > 0 ? opt.threads
                                : static_cast<int>(std::thread::hardware_concurrency());
  if (threads < 1)
    threads = 1;
  std::atomic<int> next{0}, done{0};
  auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < opt.runs;) {
      if (factory) {
        std::unique_ptr<Impl> impl = factory(opt);
        out.runs[i] = run_one(truth, opt, i, *impl);
      } else {
        out.runs[i] = run_one(truth, opt, i);
      }
      const int d = done.fetch_add(1) + 1;
      if (opt.progress && (d % 10 == 0 || d == opt.runs))
        std::fprintf(stderr, "\r  %s %s %s: run %d/%d", case_name(opt.error_case),
                     opt.noise ? "noise" : "noise-free", estimator_name(opt.estimator), d,
                     opt.runs);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(worker);
  worker();
  for (std::thread &t : pool)
    t.join();
  if (opt.progress)
    std::fprintf(stderr, "\n");
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.stat = group_stat(out.runs);
  out.detail = group_detail(out.runs);
  for (int i = 0; i < vs::kParams; ++i) {
    double m = 0.0;
    for (const RunResult &r : out.runs)
      m += r.sigma_ratio[i];
    out.sigma_ratio_mean[i] = m / opt.runs;
  }
  return out;
}

std::string to_json(const SimOptions &opt, const MonteCarloResult &r) {
  std::ostringstream o;
  o.precision(6);
  o << "{\n  \"case\": \"" << case_name(opt.error_case) << "\",\n  \"noise\": \""
    << (opt.noise ? (opt.gsp_exact ? "gyro-only" : "on") : "off") << "\",\n  \"random_phase\": "
    << (opt.noise && opt.random_phase ? "true" : "false") << ",\n  \"estimator\": \"" << estimator_name(opt.estimator)
    << "\",\n  \"runs\": " << opt.runs << ",\n  \"seed\": " << opt.seed
    << ",\n  \"duration_s\": " << opt.duration_s << ",\n  \"stat\": {\"alpha_arcsec\": "
    << r.stat.alpha_arcsec << ", \"beta_arcsec\": " << r.stat.beta_arcsec
    << ", \"delta_percent\": " << r.stat.delta_percent
    << ", \"eps_arcsec_per_s\": " << r.stat.eps_arcsec_per_s
    << "},\n  \"observability\": [";
  for (int i = 0; i < vs::kParams; ++i)
    o << (i ? ", " : "") << r.sigma_ratio_mean[i];
  auto per_group = [&](const char *key, const double *v) {
    o << "],\n  \"" << key << "\": [";
    for (int g = 0; g < 4; ++g)
      o << (g ? ", " : "") << v[g];
  };
  per_group("mean_error", r.detail.m);
  per_group("sigma", r.detail.s);
  per_group("nees", r.detail.nees);
  o << "],\n  \"cycles\": " << (r.runs.empty() ? 0 : r.runs[0].cycles)
    << ",\n  \"wall_s\": " << r.wall_s << "\n}\n";
  return o.str();
}

} // namespace vssim
