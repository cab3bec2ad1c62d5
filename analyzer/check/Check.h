// Check.h: the findings about scaling, from ranges and prices.
//
// Warns (each finding with notes on where the ranges came from, and a suggested fix):
//  fx-operand-lost     an addend of + or − whose whole range is below the result's LSB:
//                      after alignment it is always 0 (the paper's "the smaller operand
//                      disappears"). Constant zero addends are quiet.
//  fx-precision-loss   an addend whose price is finer than the result's by at least
//                      min_lost_bits: shifting it right loses that many low bits and adds
//                      up to half a result LSB (nearest) or one LSB (truncation) of error.
//                      Below the threshold it is quiet (one or two bits are the normal cost
//                      of a sum growing).
//  fx-precision-loss   also a store whose value is rounded to a price coarser by at least
//                      min_lost_bits (its destination holds values of very different sizes).
//  fx-dynamic-range    a value (or a store into a value) whose range excludes zero but whose
//                      smallest magnitude keeps fewer than min_significant_bits bits at the
//                      value's price: one price cannot hold both its largest and smallest
//                      values usefully.
// Sound with respect to the ranges: a quiet addition cannot lose more bits than reported
// for any input inside the ranges; precision of the report is that of the ranges.
#ifndef FX_CHECK_CHECK_H
#define FX_CHECK_CHECK_H

#include "ir/Diag.h"
#include "range/Analysis.h"
#include "scale/Scale.h"

namespace fx::check {

struct Options {
  int min_lost_bits = 4;
  int min_significant_bits = 8;
  scale::Rounding rounding = scale::Rounding::Nearest;
};

void run(const ir::Module &m, const ranges::Result &r, const scale::Plan &plan, const Options &opt,
         DiagList &diags);

} // namespace fx::check

#endif // FX_CHECK_CHECK_H
