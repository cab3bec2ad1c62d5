// quick check (temporary): 60' with noise: compiled float, IR fixed (Exec), emitted fixed
#include "vs_fixed.h"
#include "vs_fx.h"
#include <cstdio>
int main(int argc, char **argv) {
  const int runs = argc > 1 ? atoi(argv[1]) : 20;
  auto a = vsfx::analyse_vs(vssim::Estimator::Split);
  const vssim::Truth truth = vssim::make_truth(vssim::Trajectory(600));
  vssim::SimOptions o; o.error_case = vssim::Case::Arcmin60; o.noise = true; o.runs = runs; o.progress = false;
  auto fl = vssim::monte_carlo(truth, o);
  auto ir = vssim::monte_carlo(truth, o, [&](const vssim::SimOptions &) { return std::make_unique<vsfx::IrImpl>(*a, vssim::Estimator::Split, fx::exec::Mode::Fixed, nullptr); });
  vssim::SimOptions o1 = o; o1.threads = 1;
  auto em = vssim::monte_carlo(truth, o1, [](const vssim::SimOptions &) { return vsfixed::make_fixed(); });
  std::printf("alpha: float %.4g  IR-fixed %.4g  emitted %.4g\n", fl.stat.alpha_arcsec, ir.stat.alpha_arcsec, em.stat.alpha_arcsec);
  double d = 0, d2 = 0;
  for (int r = 0; r < runs; ++r) for (int k = 0; k < 4; ++k) {
    d = std::max(d, std::fabs(ir.runs[r].estimate.alpha[k] - em.runs[r].estimate.alpha[k]));
    d2 = std::max(d2, std::fabs(fl.runs[r].estimate.alpha[k] - em.runs[r].estimate.alpha[k]));
  }
  std::printf("max |IR fixed - emitted| alpha %.3g rad, |float - emitted| %.3g rad\n", d, d2);
  for (int r = 0; r < 5; ++r) std::printf("run %d: truth %.6g float %.6g emitted %.6g\n", r, fl.runs[r].truth.alpha[0], fl.runs[r].estimate.alpha[0], em.runs[r].estimate.alpha[0]);
}
