// quick check (temporary): one run through the IR interpreter vs compiled
#include "vs_fx.h"
#include <chrono>
#include <cstdio>
int main(int argc, char **argv) {
  auto est = argc > 1 && std::string(argv[1]) == "dense" ? vssim::Estimator::Dense : vssim::Estimator::Split;
  auto a = vsfx::analyse_vs(est);
  vssim::Trajectory traj(argc > 2 ? atof(argv[2]) : 600);
  auto truth = vssim::make_truth(traj);
  vssim::SimOptions o; o.error_case = vssim::Case::Arcmin20; o.noise = true; o.estimator = est;
  auto t0 = std::chrono::steady_clock::now();
  vsfx::Observations obs;
  vssim::RunResult r1;
  { vsfx::IrImpl impl(*a, est, fx::exec::Mode::Float, &obs); r1 = vssim::run_one(truth, o, 0, impl); }
  auto t1 = std::chrono::steady_clock::now();
  auto r2 = vssim::run_one(truth, o, 0);
  std::printf("ir %.3f s; alpha0 ir %.9g compiled %.9g; ops %llu viol %lld\n", std::chrono::duration<double>(t1-t0).count(), r1.estimate.alpha[0], r2.estimate.alpha[0], obs.ops, obs.assumption_violations);
  vssim::RunResult r3;
  vsfx::Observations obs2;
  auto t2 = std::chrono::steady_clock::now();
  { vsfx::IrImpl impl(*a, est, fx::exec::Mode::Fixed, &obs2); r3 = vssim::run_one(truth, o, 0, impl); }
  auto t3 = std::chrono::steady_clock::now();
  std::printf("fixed %.3f s alpha0 %.9g truth %.9g overflows %lld viol %lld\n", std::chrono::duration<double>(t3-t2).count(), r3.estimate.alpha[0], r3.truth.alpha[0], obs2.overflows, obs2.assumption_violations);
}
