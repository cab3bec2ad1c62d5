// vs_fx.cpp: see vs_fx.h.
#include "exec_run.h"
#include "vs_fx.h"

#include "driver/Paths.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <cmath>

namespace vsfx {

std::unique_ptr<fx::driver::Analysis> analyse_vs(vssim::Estimator e, const std::vector<std::string> &extra_flags) {
  const std::string src = FX_SOURCE_DIR "/algorithm/vs/";
  fx::driver::Config cfg;
  cfg.kernels = e == vssim::Estimator::Split ? "split|block0|block4[13]" : "dense|block0|block4[13]";
  return fx::driver::analyse({src + "vs_blocks.cpp", src + "vs_dense.cpp", src + "vs_split.cpp"},
                             [&] {
                               std::vector<std::string> f = {"-std=c++17", "-I" + src};
                               f.insert(f.end(), extra_flags.begin(), extra_flags.end());
                               return f;
                             }(),
                             cfg);
}

void Observations::merge(const fx::exec::Machine &m) {
  std::lock_guard<std::mutex> lock(mu);
  const auto &o = m.observed();
  if (keys.size() < o.size())
    keys.resize(o.size());
  for (size_t k = 0; k < o.size(); ++k) {
    if (!o[k].seen)
      continue;
    keys[k].add(o[k].lo);
    keys[k].add(o[k].hi);
    keys[k].outside_annotation += o[k].outside_annotation;
  }
  assumption_violations += m.assumption_violations();
  for (auto &[e, n] : m.assumption_violations_by_expr())
    assumption_by_expr[e] += n;
  overflows += m.overflows();
  ops += m.ops();
}

IrImpl::IrImpl(const fx::driver::Analysis &a, vssim::Estimator e, fx::exec::Mode mode, Observations *obs)
    : a_(a), e_(e), m_(*a.m, a.r, mode, mode == fx::exec::Mode::Fixed ? &a.pricing : nullptr),
      obs_(obs) {
  const bool split = e == vssim::Estimator::Split;
  state_ = m_.object("VsState");
  filter_ = m_.object(split ? "VsSplit" : "VsDense");
  config_ = m_.object("VsConfig");
  input_ = m_.object("VsInput");
  output_ = m_.object("VsOutput");
  start_fn_ = split ? "vs_start_split" : "vs_start_dense";
  step_fn_ = split ? "vs_step_split" : "vs_step_dense";
  for (int t = 0; t < vs::kTicksPerT0; ++t)
    for (int k = 0; k < vs::kGyros; ++k)
      dgamma_paths_.push_back("dgamma[" + std::to_string(t) + "][" + std::to_string(k) + "]");
}

IrImpl::~IrImpl() {
  if (obs_)
    obs_->merge(m_);
}

void set_config(fx::exec::Machine &m, int obj, const vs::VsConfig &cfg) {
  m.set(obj, "sig_misalign", cfg.sig_misalign);
  m.set(obj, "sig_scale", cfg.sig_scale);
  m.set(obj, "sig_bias", cfg.sig_bias);
  m.set(obj, "meas_sigma", cfg.meas_sigma);
  m.set(obj, "unit.cone", cfg.unit.cone);
  for (int k = 0; k < vs::kGyros; ++k) {
    const std::string i = "[" + std::to_string(k) + "]";
    m.set(obj, "unit.azimuth" + i, cfg.unit.azimuth[k]);
    m.set(obj, "prior.alpha" + i, cfg.prior.alpha[k]);
    m.set(obj, "prior.beta" + i, cfg.prior.beta[k]);
    m.set(obj, "prior.delta" + i, cfg.prior.delta[k]);
    m.set(obj, "prior.eps" + i, cfg.prior.eps[k]);
  }
  m.set(obj, "schedule.count", cfg.schedule.count);
  for (int i = 0; i < vs::kMaxEstIntervals; ++i) {
    const std::string n = "[" + std::to_string(i) + "]";
    m.set(obj, "schedule.start" + n, cfg.schedule.start[i]);
    m.set(obj, "schedule.end" + n, cfg.schedule.end[i]);
  }
}

void IrImpl::start(const vs::VsConfig &cfg) {
  set_config(m_, config_, cfg);
  fxbench::must(m_.call(start_fn_, {state_, config_}), start_fn_);
}

int IrImpl::step(const vs::VsInput &in) {
  for (int t = 0; t < vs::kTicksPerT0; ++t)
    for (int k = 0; k < vs::kGyros; ++k)
      m_.set(input_, dgamma_paths_[t * vs::kGyros + k], in.dgamma[t][k]);
  m_.set(input_, "psi", in.psi);
  m_.set(input_, "theta", in.theta);
  m_.set(input_, "gamma", in.gamma);
  if (before_step)
    before_step(m_, state_, filter_, input_);
  return static_cast<int>(fxbench::must(m_.call(step_fn_, {state_, filter_, input_, output_}), step_fn_));
}

void IrImpl::output(vs::VsOutput &out) const {
  for (int t = 0; t < vs::kTicksPerT0; ++t)
    for (int k = 0; k < vs::kGyros; ++k)
      out.dgamma[t][k] = m_.get(output_, dgamma_paths_[t * vs::kGyros + k]);
}

vs::VsParams IrImpl::params(const char *prefix) const {
  vs::VsParams p;
  for (int k = 0; k < vs::kGyros; ++k) {
    const std::string i = "[" + std::to_string(k) + "]", pre = prefix;
    p.alpha[k] = m_.get(state_, pre + ".alpha" + i);
    p.beta[k] = m_.get(state_, pre + ".beta" + i);
    p.delta[k] = m_.get(state_, pre + ".delta" + i);
    p.eps[k] = m_.get(state_, pre + ".eps" + i);
  }
  return p;
}

vs::VsParams IrImpl::estimate() const { return params("xhat"); }
vs::VsParams IrImpl::calibration() const { return params("calib"); }

double IrImpl::sigma_ratio(int i) const {
  const int group = i / vs::kGyros, k = i % vs::kGyros;
  if (e_ == vssim::Estimator::Dense) {
    const std::string c = "P[" + std::to_string(i) + "][" + std::to_string(i) + "]";
    return std::sqrt(std::fmax(m_.get(filter_, c), 0.0)) / m_.get(state_, "sig0[" + std::to_string(group) + "]");
  }
  double r2 = 0;
  for (int j = 0; j < 4; ++j) {
    const double s = m_.get(filter_, "S[" + std::to_string(k) + "][" + std::to_string(group) + "][" +
                                         std::to_string(j) + "]");
    r2 += s * s;
  }
  return std::sqrt(r2);
}

int IrImpl::cycles() const { return static_cast<int>(m_.get(state_, "n_cycles")); }

fx::verify::Options verify_options(const std::string &runtime_dir) {
  fx::verify::Options vo;
  vo.trials = 300;
  vo.runtime_dir = runtime_dir;
  const std::string src = FX_SOURCE_DIR "/algorithm/vs/";
  vo.sources = {src + "vs_blocks.cpp", src + "vs_dense.cpp", src + "vs_split.cpp"};
  vo.source_flags.assign(vo.sources.size(), {"-std=c++17", "-I" + src});
  vo.annotations_dir = fx::driver::annotations_dir();
  return vo;
}

StatComparison fixed_against_float(const vssim::Truth &truth, vssim::Estimator e, int runs,
                                   const vssim::ImplFactory &fixed, std::ostream &md) {
  StatComparison out;
  for (auto c : {vssim::Case::Zero, vssim::Case::Arcmin20, vssim::Case::Arcmin60})
    for (bool noise : {true, false}) {
      if (!noise && c != vssim::Case::Arcmin20)
        continue;
      vssim::SimOptions o;
      o.error_case = c;
      o.noise = noise;
      o.runs = runs;
      o.progress = false;
      o.estimator = e;
      if (!noise)
        o.meas_sigma = 1e-6; // the floor of the fixed-point envelope (VsConfig)
      vssim::SimOptions of = o;
      of.threads = 1;
      const auto fx = vssim::monte_carlo(truth, of, fixed);
      const auto fl = vssim::monte_carlo(truth, o);
      const double r[4] = {fx.stat.alpha_arcsec / fl.stat.alpha_arcsec, fx.stat.beta_arcsec / fl.stat.beta_arcsec,
                           fx.stat.delta_percent / fl.stat.delta_percent, fx.stat.eps_arcsec_per_s / fl.stat.eps_arcsec_per_s};
      double worst = 0;
      for (double x : r) {
        out.finite = out.finite && std::isfinite(x);
        worst = std::max(worst, std::fabs(x - 1));
      }
      if (noise)
        out.worst_noisy = std::max(out.worst_noisy, worst);
      char buf[512];
      std::snprintf(buf, sizeof buf, "| %s | %s | %.4g / %.4g | %.4g / %.4g | %.4g / %.4g | %.4g / %.4g | %+.1f %% |\n",
                    vssim::case_name(c), noise ? "on" : "off (σ 1e-6)", fx.stat.alpha_arcsec, fl.stat.alpha_arcsec,
                    fx.stat.beta_arcsec, fl.stat.beta_arcsec, fx.stat.delta_percent, fl.stat.delta_percent,
                    fx.stat.eps_arcsec_per_s, fl.stat.eps_arcsec_per_s, 100 * worst);
      md << buf;
    }
  return out;
}

EvaResult run_eva(const std::string &dir, const std::string &main_fn, const std::string &files, bool strict,
                  const std::string &runtime_dir, const std::string &tag) {
  EvaResult r;
  r.log = dir + "/eva" + (tag.empty() ? "" : "-" + tag) + (strict ? "-strict" : "") + ".log";
  const std::string cmd = "cd " + dir + " && frama-c -eva -eva-precision 1 -warn-signed-overflow "
                          "-warn-signed-downcast -main " + main_fn + " -cpp-extra-args=\"" +
                          (strict ? "-DFX_PROVE_NO_OVERFLOW " : "") + "-I" + runtime_dir + " -I" + dir + "\" " +
                          files + " " + runtime_dir + "/fx_runtime.c > " + r.log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  (void)rc; // a failed run has no summary: alarms stays "?"
  std::ifstream in(r.log);
  std::string line, prev;
  while (std::getline(in, line)) {
    if (prev.rfind("[eva:alarm] ", 0) == 0) // "[eva:alarm] file:line: Warning:" then the assertion
      r.alarm_lines.push_back("`" + prev.substr(12, prev.find(": Warning") - 12) + "`: " +
                              line.substr(line.find_first_not_of(' ')));
    prev = line;
    const size_t a = line.find(" alarm");
    if (line.find("generated by the analysis") != std::string::npos && a != std::string::npos)
      r.alarms = line.substr(line.find_first_not_of(' '), a - line.find_first_not_of(' '));
    const std::string tag_v = "Values at end of function ";
    const size_t v = line.find(tag_v);
    if (v != std::string::npos)
      r.analysed.insert(line.substr(v + tag_v.size(), line.size() - v - tag_v.size() - 1));
  }
  return r;
}

} // namespace vsfx
