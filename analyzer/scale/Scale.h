// Scale.h: price selection.
//
// In: the ranges of the range stage. Out: a price per value (key) and per IR expression.
// One convention inside the tool: a power-of-two price is its exponent Exp (value =
// raw × 2^Exp); a dictated price (FX_PRICE) is kept as given, power of two or not.
// The chosen price is the finest that cannot overflow the word: the smallest Exp with
// round(max|range| / 2^Exp) ≤ 2^(W−1) − 1. Products and quotients are formed in a 2W-bit
// intermediate (raw_a · raw_b at price pa·pb; a dividend pre-shifted), then rounded to the
// result's own price. Integers keep price 1. Once the roundoff pass has bounded the
// fixed-point values (ranges::ValueRange::fixed), the word holds those too. Findings: fx-overflow when a dictated price
// cannot hold its range, when a range is unbounded, or an integer exceeds the word.
#ifndef FX_SCALE_SCALE_H
#define FX_SCALE_SCALE_H

#include "ir/Diag.h"
#include "range/Analysis.h"

#include <map>
#include <string>
#include <vector>

namespace fx::scale {

struct Price {
  double price = 0;   // value of one LSB (0: not priced: bool, unused)
  int exp = 0;        // price = 2^exp when pow2
  bool pow2 = true;
  bool dictated = false;
  bool zero = false;      // the value is identically 0
  bool unbounded = false; // no finite range: no safe price exists
  bool too_large = false; // (unbounded) a finite range beyond 2^(kMaxExp + bits - 1)
  double raw_max = 0;     // max |raw integer|
  int headroom_bits = 0;  // free high bits of the word at max|range|
  int word_bits = 32;     // 64 for a product/quotient intermediate
  // a + b, a - b: an operand does not fit the result's word at the result's price (x - x,
  // a cancelling difference), so both are aligned in 64 bits (fx_add_at / fx_sub_at)
  bool wide = false;
};

// analyze --lock: accepted prices by value name (powers of two). A value keeps its locked
// price where its word still holds it there; one that cannot is priced afresh and named by
// an fx-lock-moved finding.
using Locks = std::map<std::string, double>;

struct Plan {
  int word_bits = 32;
  std::vector<Price> keys;  // by key
  std::vector<Price> exprs; // by expr id
};

// The exponents fxscale's prices keep to: a product of two prices (a 64-bit intermediate)
// stays a normal double, and every shift between them is one the runtime defines. A value
// above 2^kMaxExp LSBs has no safe price (fx-overflow); one below 2^kMinExp is held at it.
constexpr int kMinExp = -500, kMaxExp = 480;
// The finest power-of-two price for a magnitude in a word of `bits` bits.
Price pow2_price(double mag, int bits);
// Check a dictated price against a magnitude.
Price dictated_price(double price, double mag, int bits);
// Human notation: "2^-33", or the decimal for a non-power-of-two price.
std::string price_str(const Price &p);
// Qm.n notation of a power-of-two price in a word (m integer bits, n fractional).
std::string q_format(const Price &p, int bits);

Plan choose(const ir::Module &m, const ranges::Result &r, DiagList &diags, int word_bits = 32,
            const Locks *locks = nullptr);
ranges::Pricing to_pricing(const Plan &plan, ranges::Rounding rounding);
// The same price for every value and expression.
bool same_prices(const Plan &a, const Plan &b);

} // namespace fx::scale

#endif // FX_SCALE_SCALE_H
