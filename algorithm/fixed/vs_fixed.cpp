// vs_fixed.cpp: see vs_fixed.h. Compiled once per estimator: VS_FIXED_DENSE 0 drives the
// emitted split estimator (vs_emitted), 1 the dense one (vs_emitted_dense).
#include "vs_fixed.h"

#include "emit/Sites.h"

#include "fx_convert.h"
#include "vs_blocks_fx.h"
#if VS_FIXED_DENSE
#include "vs_dense_fx.h"
#else
#include "vs_split_fx.h"
#endif

#include <cmath>
#include <cstring>

namespace vsfixed {
namespace {

class Fixed : public vssim::Impl {
public:
  explicit Fixed(BlockHook around = {}) : around_(std::move(around)) {
    std::memset(&s_, 0, sizeof s_);
    std::memset(&f_, 0, sizeof f_);
    std::memset(&in_, 0, sizeof in_);
    std::memset(&out_, 0, sizeof out_);
    std::memset(&cfg_, 0, sizeof cfg_);
  }
  void start(const vs::VsConfig &c) override {
    to_fixed(c, &cfg_);
    if (!around_) {
#if VS_FIXED_DENSE
      vs_start_dense(&s_, &cfg_);
#else
      vs_start_split(&s_, &cfg_);
#endif
      return;
    }
    block("0.1", [&] { block01_orientation(&s_, &cfg_); });
    block("0.3", [&] { block03_initial(&s_, &cfg_); });
  }
  int step(const vs::VsInput &in) override {
    for (int t = 0; t < vs::kTicksPerT0; ++t)
      for (int k = 0; k < vs::kGyros; ++k)
        in_.dgamma[t][k] = fx_from_double(in.dgamma[t][k], fxp_VsInput_dgamma[t][k]);
    in_.psi = fx_from_double(in.psi, fxp_VsInput_psi);
    in_.theta = fx_from_double(in.theta, fxp_VsInput_theta);
    in_.gamma = fx_from_double(in.gamma, fxp_VsInput_gamma);
    if (!around_)
#if VS_FIXED_DENSE
      return vs_step_dense(&s_, &f_, &in_, &out_);
#else
      return vs_step_split(&s_, &f_, &in_, &out_);
#endif
    // vs_step_split, block by block: its helpers interval_begins and step_end written out
    // (algorithm/vs/vs_blocks.cpp), so that each block is measured on its own
    if (s_.estimating == 0 && s_.intervals_left > 0 && s_.t0 >= s_.t_start) {
      block("4.0s", [&] { start_interval(&s_); });
      s_.estimating = 1;
#if VS_FIXED_DENSE
      block("4.0", [&] { block40_prior_dense(&f_, &s_); });
#else
      block("4.0", [&] { block40_prior_split(&f_); });
#endif
    }
    int done = vs::kStepIdle;
    if (s_.estimating == 1) {
      block("4.1", [&] { block41_influence(&s_, &in_); });
      done = vs::kStepIntegrated;
      if (s_.n_intervals >= vs::kT0PerCycle) {
        struct VsParams dx;
        std::memset(&dx, 0, sizeof dx);
#if VS_FIXED_DENSE
        block("4.2", [&] { block42_estimate_dense(&s_, &f_, &dx); });
#else
        block("4.2", [&] { block42_estimate_split(&s_, &f_, &dx); });
#endif
        block("4.3", [&] { block43_correct(&s_, &dx); });
        done = vs::kStepEstimated;
      }
      if (s_.t0 + 1 >= s_.t_end) {
        block("4.3f", [&] { block43_final(&s_); });
        done = vs::kStepFinal;
      }
    }
    block("4.3o", [&] { block43_output(&s_, &in_, &out_); });
    if (s_.t0 < vs::kMaxT0Count)
      s_.t0 = s_.t0 + 1;
    return done;
  }
  void output(vs::VsOutput &out) const override {
    for (int t = 0; t < vs::kTicksPerT0; ++t)
      for (int k = 0; k < vs::kGyros; ++k)
        out.dgamma[t][k] = fx_to_double(out_.dgamma[t][k], fxp_VsOutput_dgamma[t][k]);
  }
  vs::VsParams estimate() const override { return params(s_.xhat); }
  vs::VsParams calibration() const override { return params(s_.calib); }
  double sigma_ratio(int i) const override {
    const int group = i / vs::kGyros, k = i % vs::kGyros;
#if VS_FIXED_DENSE
    (void)k;
    return std::sqrt(fx_from_raw64(f_.P[i][i], fxp_VsDense_P[i][i])) /
           fx_to_double(s_.sig0[group], fxp_VsState_sig0[group]);
#else
    double r2 = 0;
    for (int j = 0; j < 4; ++j) {
      const double v = fx_to_double(f_.S[k][group][j], fxp_VsSplit_S[k][group][j]);
      r2 += v * v;
    }
    return std::sqrt(r2);
#endif
  }
  int cycles() const override { return s_.n_cycles; }

private:
  static vs::VsParams params(const struct VsParams &x) {
    vs::VsParams p;
    for (int k = 0; k < vs::kGyros; ++k) {
      p.alpha[k] = fx_to_double(x.alpha[k], fxp_VsParams_alpha[k]);
      p.beta[k] = fx_to_double(x.beta[k], fxp_VsParams_beta[k]);
      p.delta[k] = fx_to_double(x.delta[k], fxp_VsParams_delta[k]);
      p.eps[k] = fx_to_double(x.eps[k], fxp_VsParams_eps[k]);
    }
    return p;
  }
  template <class F> void block(const char *name, F &&run) {
    around_(name, false);
    run();
    around_(name, true);
  }
  BlockHook around_;
  struct VsState s_;
#if VS_FIXED_DENSE
  struct VsDense f_;
#else
  struct VsSplit f_;
#endif
  struct VsInput in_;
  struct VsOutput out_;
  struct VsConfig cfg_;
};

} // namespace

void to_fixed(const vs::VsConfig &c, struct ::VsConfig *out) {
  std::memset(out, 0, sizeof *out);
  out->sig_misalign = fx_from_double(c.sig_misalign, fxp_VsConfig_sig_misalign);
  out->sig_scale = fx_from_double(c.sig_scale, fxp_VsConfig_sig_scale);
  out->sig_bias = fx_from_double(c.sig_bias, fxp_VsConfig_sig_bias);
  out->meas_sigma = fx_from_double(c.meas_sigma, fxp_VsConfig_meas_sigma);
  out->unit.cone = fx_from_double(c.unit.cone, fxp_VsUnit_cone);
  for (int k = 0; k < vs::kGyros; ++k) {
    out->unit.azimuth[k] = fx_from_double(c.unit.azimuth[k], fxp_VsUnit_azimuth[k]);
    out->prior.alpha[k] = fx_from_double(c.prior.alpha[k], fxp_VsParams_alpha[k]);
    out->prior.beta[k] = fx_from_double(c.prior.beta[k], fxp_VsParams_beta[k]);
    out->prior.delta[k] = fx_from_double(c.prior.delta[k], fxp_VsParams_delta[k]);
    out->prior.eps[k] = fx_from_double(c.prior.eps[k], fxp_VsParams_eps[k]);
  }
  out->schedule.count = c.schedule.count;
  for (int i = 0; i < vs::kMaxEstIntervals; ++i) {
    out->schedule.start[i] = c.schedule.start[i];
    out->schedule.end[i] = c.schedule.end[i];
  }
}

std::unique_ptr<vssim::Impl> make_fixed() { return std::make_unique<Fixed>(); }
std::unique_ptr<vssim::Impl> make_fixed_by_block(BlockHook around) { return std::make_unique<Fixed>(std::move(around)); }
long overflows() { return fx_overflow_count; }
long assumption_violations() { return fx_assume_count; }
void reset_counters() {
  fx_overflow_count = 0;
  fx_assume_count = 0;
  fx_first_overflow_file = fx_first_assume_file = nullptr;
  fx_first_overflow_line = fx_first_assume_line = 0;
}

std::string first_overflow_site() { return fx::emit::source_of_line(fx_first_overflow_file, fx_first_overflow_line); }
std::string first_violation_site() { return fx::emit::source_of_line(fx_first_assume_file, fx_first_assume_line); }

} // namespace vsfixed
