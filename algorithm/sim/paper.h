// paper.h: the published figures the simulation is compared with (vs-algorithm.md sec. 8).
#ifndef VS_SIM_PAPER_H
#define VS_SIM_PAPER_H

#include "sim.h"

namespace vssim {

// Paper Table 2 (noise-free): alpha, beta (arcsec), delta (%), eps (arcsec/s).
inline GroupStat paper_table2(Case c) {
  switch (c) {
  case Case::Zero: return {6.15e-07, 1.36e-06, 8.64e-11, 1.49e-08};
  case Case::Arcmin20: return {0.009, 0.012, 0.0017, 0.0009};
  case Case::Arcmin60: return {0.23, 0.28, 0.016, 0.001};
  }
  return {0, 0, 0, 0};
}

// Paper Table 1: the in-run stability (3 sigma) the estimates should beat.
inline GroupStat paper_table1_stability() { return {7.5, 7.5, 0.005, 0.003}; }

} // namespace vssim

#endif
