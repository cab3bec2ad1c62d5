// vs_fx.h: the VS algorithm as fxscale sees it: its sources analysed by the pipeline, and
// an implementation for the simulation that runs the analysed IR in fxscale's reference
// interpreter (float: the instrumented run; fixed: the fixed-point run at the plan's prices).
#ifndef FX_BENCH_VS_FX_H
#define FX_BENCH_VS_FX_H

#include "driver/Pipeline.h"
#include "exec/Exec.h"
#include "sim.h"
#include "verify/Verify.h"

#include <functional>
#include <memory>
#include <mutex>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace vsfx {

// The parts of a driver analysis verify reads.
inline fx::verify::Analysed analysed(const fx::driver::Analysis &a) { return {a.m.get(), a.r, a.plan, a.pricing}; }

// Analyse the VS sources for one estimator ("split" or "dense": the kernels of the other
// estimator are left out so that its values do not widen the shared helpers' ranges).
std::unique_ptr<fx::driver::Analysis> analyse_vs(vssim::Estimator e, const std::vector<std::string> &extra_flags = {});

// Set a VsConfig object of the interpreter from the simulation's configuration.
void set_config(fx::exec::Machine &m, int obj, const vs::VsConfig &cfg);

// Observations merged over the runs of a Monte Carlo.
struct Observations {
  std::mutex mu;
  std::vector<fx::exec::Observed> keys;
  long long assumption_violations = 0, overflows = 0;
  std::map<int, long long> assumption_by_expr;
  unsigned long long ops = 0;
  void merge(const fx::exec::Machine &m);
};

class IrImpl : public vssim::Impl {
public:
  IrImpl(const fx::driver::Analysis &a, vssim::Estimator e, fx::exec::Mode mode, Observations *obs);
  ~IrImpl() override;
  void start(const vs::VsConfig &cfg) override;
  int step(const vs::VsInput &in) override;
  vs::VsParams estimate() const override;
  vs::VsParams calibration() const override;
  void output(vs::VsOutput &out) const override;
  double sigma_ratio(int i) const override;
  int cycles() const override;

  // Called before each step with the machine and the objects the step is called on (state,
  // filter, input; the input already set): a look at real entry points of the step.
  std::function<void(const fx::exec::Machine &, int state, int filter, int input)> before_step;

private:
  vs::VsParams params(const char *prefix) const;
  const fx::driver::Analysis &a_;
  vssim::Estimator e_;
  fx::exec::Machine m_;
  Observations *obs_;
  int state_, filter_, config_, input_, output_;
  std::string step_fn_, start_fn_;
  std::vector<std::string> dgamma_paths_;
};

// fxscale verify's options for the VS kernels, as `fxscale verify` on the command line takes
// them: 300 trials, the float original compiled from the VS sources (the reference runs the
// user's own code, and block 4.2 draws its state through its FX_DRAW function).
fx::verify::Options verify_options(const std::string &runtime_dir);

// The paper's statistic (Table 2), an estimator's fixed-point code (`fixed`, one per run, run on
// one thread: the checked build's counters are not thread-safe) against its compiled float
// original, runs flights each: with noise in every case, and noise-free in the 20' case at the
// fixed-point envelope's measurement sigma (1e-6). Writes the table's rows to md; returns the
// worst relative difference of a cell with noise, and whether every ratio was finite.
struct StatComparison {
  double worst_noisy = 0;
  bool finite = true;
};
StatComparison fixed_against_float(const vssim::Truth &truth, vssim::Estimator e, int runs,
                                   const vssim::ImplFactory &fixed, std::ostream &md);

// Frama-C EVA on emitted VS code in `dir`: `frama-c -eva -eva-precision 1 -warn-signed-overflow
// -warn-signed-downcast` from the emitted driver function `main_fn` over `files` (relative
// to dir) and the runtime, as shipped or strict (FX_PROVE_NO_OVERFLOW: conversions instead
// of saturation); the log is dir/eva.log or dir/eva-strict.log, or with a tag
// dir/eva-TAG.log, dir/eva-TAG-strict.log.
struct EvaResult {
  std::string alarms = "?";                // EVA's own count ("0"), "?" if its summary is missing
  std::set<std::string> analysed;          // functions EVA reached
  std::vector<std::string> alarm_lines;    // "`file:line`: the assertion"
  std::string log;
};
EvaResult run_eva(const std::string &dir, const std::string &main_fn, const std::string &files, bool strict,
                  const std::string &runtime_dir, const std::string &tag = "");

} // namespace vsfx

#endif
