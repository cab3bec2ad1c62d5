// vs_ubsan_main.cpp: the emitted fixed-point VS code under UBSan (this program and the
// emitted code are built with -fsanitize=undefined -fno-sanitize-recover): every case, with
// and without noise, runs through the simulation; any undefined behaviour aborts it.
#include "vs_fixed.h"

#include <cstdio>

int main() {
  const vssim::Truth truth = vssim::make_truth(vssim::Trajectory(600.0));
  int runs = 0;
  for (auto c : {vssim::Case::Zero, vssim::Case::Arcmin20, vssim::Case::Arcmin60})
    for (bool noise : {false, true}) {
      vssim::SimOptions o;
      o.error_case = c;
      o.noise = noise;
      o.runs = 5;
      o.threads = 1;
      o.progress = false;
      if (!noise)
        o.meas_sigma = 1e-6;
      vssim::monte_carlo(truth, o, [](const vssim::SimOptions &) { return vsfixed::make_fixed(); });
      runs += o.runs;
    }
  std::printf("%d fixed-point runs under UBSan: no undefined behaviour; %ld overflows, %ld fx::range violations\n",
              runs, vsfixed::overflows(), vsfixed::assumption_violations());
  return vsfixed::overflows() == 0 && vsfixed::assumption_violations() == 0 ? 0 : 1;
}
