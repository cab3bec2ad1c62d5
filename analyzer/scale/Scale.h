// Scale.h: price selection.
//
// In: the ranges of the range stage. Out: a price per value (key) and per IR expression,
// and the alignment plan of every operation (Align): the one place scaling is decided.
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

#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace fx::scale {

// The target's rounding of every rescale and operation result.
enum class Rounding { Nearest, Truncate };

// The plan's prices by key and by expression, flattened for the stages that compute with
// fixed-point values (roundoff's error transfer, exec's fixed-point interpreter).
struct Pricing {
  std::vector<double> key_price;  // by key
  std::vector<double> expr_price; // by expr id (0 = not priced: int/bool)
  // by expr id: the price the plan forms a product or quotient by a power of two at before it
  // is brought to expr_price (scale::Form::Scaled: the other operand's word read at 2^shift);
  // 0: formed as the general product (at pa·pb) or quotient
  std::vector<double> formed_price;
  Rounding rounding = Rounding::Nearest;
  double trig_err_lsb = 3.0; // runtime sin/cos/sqrt error bound, in LSBs of the result (fx_runtime.h)
  // by key and by expr id: the magnitude bits of the word the value is held in (31 for a
  // 32-bit word, kWideBits - 1 for a double word); 0: not priced
  std::vector<int> key_bits, expr_bits;
  // by expr id, per operand: the price a double-word operand is read at by an operation that
  // takes one word (a math function, fmin/fmax, atan2, a conversion to an integer): narrowed
  // once to the finest price holding its range (0: read at its own price)
  std::vector<std::array<double, 2>> narrow_read;
};

// A double word (FX_WIDE, fx_runtime.h): an int64_t raw word of at most 2^62 - 1 in
// magnitude, priced as a 63-bit word (reported as 64 bits), one bit below int64_t so that
// the sum of two is defined C.
constexpr int kWideBits = 63;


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
  bool wide = false;      // held in a double word (FX_WIDE, or formed in one for a double word)
};

// The alignment plan of one operation: how its operands are brought to it and to its
// result's price. It is the one place scaling is decided (architecture.md, scale): emit
// writes it as C, check reads its lost bits, report prints its shifts. Every expression's
// price is a power of two (a dictated price that is not is converted at its load), so each
// operand is read at an exponent.
enum class Form {
  None,        // not a real operation of the plan, or never evaluated
  Word,        // each operand brought to the result's price, the operation in the word
  Wide,        // a ± b: an operand does not fit the result's word at the result's price (x - x,
               // a cancelling difference): both aligned in 64 bits (fx_add_at / fx_sub_at)
  Product,     // the 64-bit product of the operands, shifted right by `shift` (fx_mul)
  Square,      // a · a of one value: non-negative; fx_sqr shifted right by `shift`
  Quotient,    // the dividend shifted left by `shift`, then divided (fx_div)
  Scaled,      // a product or quotient by a positive power of two whose raw word is one: the
               // other operand's raw word read at 2^`shift`, then moved to the result's price
  OwnPrices,   // each operand at its own price (the runtime aligns them exactly: atan2, min,
               // max, the math functions, a real's truncation to an integer)
  Compare,     // both operands at the finer exponent `shift`, compared exactly in 64 bits
  CompareWide, // the exponents differ by more than 31: compared by fx_cmp_at
  Assume,      // fx::range checked on the operand's raw word, between `lo_raw` and `hi_raw`
  AssumeWide,  // fx::range on a product or quotient checked on its 64-bit value (formed with
               // `shift` as Product or Quotient), then narrowed
  Constant,    // a real constant: `raw` at the result's price
};

struct Operand {
  int exp = 0;         // the exponent 2^exp the operand's raw word is read at
  bool narrowed = false; // a double word read as one word at 2^exp (Pricing::narrow_read)
  double bits = 0;     // the right shift that brings it to the result's price (log2 of the
                       // price ratio; negative: a left shift; 0 when either is not priced)
  double lost = 0;       // (a ± b) the low bits the alignment drops (0 where it drops nothing
                         // that can be nonzero: a finer result, an exact 0, a constant the
                         // result's price holds, a zero or unbounded result)
  bool vanishes = false; // (a ± b) its whole range is below the result's LSB: it aligns to 0
};

struct Align {
  Form form = Form::None;
  Operand ops[2];
  int shift = 0;        // see Form
  double wide_bits = 0; // a · b, a / b: the right shift of the 64-bit product (at pa·pb) to the
                        // result's price; the left pre-shift of a quotient's dividend (as for
                        // Operand::bits, in bits of the price ratio, 0 where one is not priced)
  int scaled_side = -1; // Form::Scaled: the power-of-two constant's side
  long long raw = 0;    // Form::Constant: the constant's raw word
  long long lo_raw = 0, hi_raw = 0; // Form::Assume(Wide): the grid points enclosing [lo, hi]
  int check_exp = 0;    // Form::Assume(Wide): the exponent the assumption is checked at
};

// analyze --lock: accepted prices by value name (powers of two). A value keeps its locked
// price where its word still holds it there; one that cannot is priced afresh and named by
// an fx-lock-moved finding.
// A value locked as one word is not held to it once it is a double word (FX_WIDE), or back:
// its interface moved with the declaration (fx-lock-moved).
struct Lock {
  double price = 0;
  int word_bits = 0; // of the accepted run: 32, 64 (a double word), 0 (not said)
};
using Locks = std::map<std::string, Lock>;

struct Plan {
  int word_bits = 32;
  std::vector<Price> keys;  // by key
  std::vector<Price> exprs; // by expr id
  std::vector<Align> align; // by expr id
};

// A change of price by a constant factor (a value moved between a power of two and a
// dictated price that is not one): raw_to = raw_from · m · 2^-s, m in [2^29, 2^30).
struct Ratio {
  long long m = 0;
  int s = 0;
};
Ratio ratio(double from_price, double to_price);
// The right shift in bits that moves a value from one price to another (log2 of their
// ratio; negative: a left shift; 0 when either is not priced).
double shift_bits(double from_price, double to_price);
// A real number's raw word at a price (rounded to nearest).
long long quantise(double value, double price);
// The raw words at a price inside [lo, hi] (the grid points of the range, clamped to a 32-bit
// word), and the ones enclosing it (a value rounded to the point just past a bound off the
// grid still keeps the range).
std::pair<long long, long long> raw_inside(double lo, double hi, double price, bool wide = false);
std::pair<long long, long long> raw_enclosing(double lo, double hi, double price, bool wide = false);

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
// The magnitude a value's word must hold: its exact range and (after the roundoff pass) its
// fixed-point values.
double held_mag(const ranges::Interval &range, bool has_fixed, const ranges::Interval &fixed);

// A reference parameter's cells have no keys of their own: element j of `param` (n elements,
// flat) stands for the cells every call binds there, through reference parameters that bind
// it in turn (out[j]; a binding index that is not a constant binds any row; cells the analysis
// never saw read, those of a call no execution reaches, are left out). False where a
// binding cannot be followed (more than 4096 rows, a chain 16 deep). (Bindings.cpp)
bool bound_cells(const ir::Module &m, const ranges::Result &r, const ir::Var *param, int64_t n,
                 std::vector<std::set<int>> &out);
// The dims of the arrays below a place's base (its innermost struct field, or its root),
// outermost first.
std::vector<int64_t> base_dims(const ir::Place &p);
// The elements of a reference parameter of a real scalar or array type (1 for a scalar); 0
// for any other parameter.
int64_t real_ref_elements(const ir::Var *p);
// One emitted function serves every call of a helper: the cells bound to one element of a
// real reference parameter get the coarsest of their prices, where the plan chose them all
// (powers of two, not dictated, not double words; emit refuses the rest). A locked price it
// moves is an fx-lock-moved finding.
void unify_bound(const ir::Module &m, const ranges::Result &r, Plan &plan, const Locks *locks, DiagList &diags);
Pricing to_pricing(const Plan &plan, Rounding rounding);
// The same price for every value and expression.
bool same_prices(const Plan &a, const Plan &b);
// The same form for every expression (a sum in the word or, where an operand's fixed-point
// values do not fit the result's word at its price, in 64 bits: Form::Wide).
bool same_forms(const Plan &a, const Plan &b);

} // namespace fx::scale

#endif // FX_SCALE_SCALE_H
