// ErrorTransfer.h: the range stage's abstract value, and the interface through which its
// walk asks the roundoff stage for error bounds.
//
// The walk (Interp: every loop unrolled, every call inlined, each branch arm refined by its
// condition) computes exact ranges. In the roundoff pass it is given an ErrorTransfer
// (roundoff/Transfer.h, built from the plan's prices): at every point where a value is
// made, converted, stored, joined or compared, the walk hands the exact result and its
// operands to the transfer, which fills in the error part of the value (err, fx, price,
// flip). So each error bound is computed on the range the value has at that program point,
// while the error arithmetic itself (roundings, rescales, the runtime's stated errors) lives
// in roundoff/ and nowhere else. Without a transfer (the range passes) every error part
// stays 0.
#ifndef FX_RANGE_ERRORTRANSFER_H
#define FX_RANGE_ERRORTRANSFER_H

#include "ir/IR.h"
#include "range/Affine.h"
#include "range/Analysis.h"

#include <memory>
#include <string>

namespace fx::roundoff {
class Form; // roundoff/Form.h: the range stage only carries it
}

namespace fx::ranges {

struct AVal {
  Interval iv;
  Affine af;
  bool has_af = false;
  // The range's bounds rest on an assumption (each bound separately, so that a saturation
  // to proven constants makes its bound proven again).
  bool assumed_lo = false, assumed_hi = false;
  bool assumed() const { return assumed_lo || assumed_hi; }
  void set_assumed(bool b) { assumed_lo = assumed_hi = b; }
  int why = -1; // the fx::range (expr id) an assumed range rests on, if one (for reports)
  bool init = true;
  int sym = -1;          // node in the SymGraph (-1: none)
  long long vid = 0;     // identity: equal vids are the same abstract value
  // Roundoff pass: err bounds |fixed − exact|; fx (when has_fx) bounds the fixed-point value
  // itself (on the grid of `price`, the price it is held at), which can leave the exact
  // range by up to err and which the word must hold.
  double err = 0;
  Interval fx;
  bool has_fx = false;
  double price = 0;
  // Roundoff pass: the error's first-order Taylor form (roundoff/Form.h), valid while err is
  // form_err: where the walk raises err itself (a flipped branch's spread) the form no
  // longer describes the value and the transfer starts a fresh one. taylor: err is the
  // form's bound, below the interval propagation's.
  std::shared_ptr<const roundoff::Form> form;
  double form_err = -1;
  bool taylor = false;
  // Roundoff pass, a condition: the fixed-point code may decide it otherwise than exact
  // arithmetic (its operands' errors reach across the comparison's boundary).
  bool flip = false;
  // A state cell's value may still be the one the kernel was called with (set on entry,
  // cleared by a store, kept by a join with such a value): Interp::run_kernel learns from it
  // which kernels initialise a cell (PassState::initialised).
  bool entry = false;
  Interval range() const { return has_af && af.bounded() ? meet(iv, af.range()) : iv; }
  // the fixed-point values it can take: fx, or range ± err
  Interval fixed() const { return has_fx ? fx : widen(range(), err); }
};

class ErrorTransfer {
public:
  virtual ~ErrorTransfer() = default;

  // ---- memory ----
  // A real cell of a kernel's parameters on entry (range iv): quantised to its price.
  virtual void entry(AVal &a, int key, const Interval &iv) const = 0;
  // An element of a constant table (exact value `value`) as emitted at its cell's price.
  virtual void table(AVal &a, int key, double value) const = 0;
  // The indices a fixed-point index value can take.
  virtual Interval index_cells(const AVal &index) const = 0;
  // A value stored to the real cell `key`: rescaled to the cell's price.
  virtual void store(AVal &v, int key) const = 0;
  // c is the stored value v clamped to its annotation: the error part of the clamped value.
  virtual void clamped(AVal &c, const AVal &v, const Interval &clamped) const = 0;
  // j joins a and b (two paths): its error part.
  virtual void join(AVal &j, const AVal &a, const AVal &b) const = 0;
  // |one value's fixed point − the other's exact value| at most: the error of a flipped branch.
  virtual double flip_spread(const AVal &a, const AVal &b) const = 0;
  // What a cell (load or store) or an expression holds: its error bound and fixed-point hull.
  virtual void note(ValueRange &vr, const AVal &v) const = 0;
  virtual void note(ExprRange &r, const ir::Expr *e, const AVal &v) const = 0;

  // ---- expressions ----
  // The value of expression e (a real one) brought to e's price.
  virtual void at_price(const ir::Expr *e, AVal &v) const = 0;
  virtual void constant(const ir::Expr *e, AVal &a) const = 0;
  // A comparison of a and b: can the fixed-point code decide it otherwise than exact
  // arithmetic (the operands' errors reach across its boundary)?
  virtual bool flips(const ir::Expr *cmp, const AVal &a, const AVal &b) const = 0;
  // c is fx::range's assumption on a (e an Op::Assume): its error part.
  virtual void assume(const ir::Expr *e, const AVal &a, AVal &c) const = 0;
  // Every other operation (arithmetic, conversions, math functions): r holds the exact result
  // of e on a (and b); fills r's error part from the operands'. Returns a domain message when
  // the fixed-point operands can leave the operation's domain where the exact ones do not
  // (empty: none).
  virtual std::string op(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const = 0;
};

} // namespace fx::ranges

#endif // FX_RANGE_ERRORTRANSFER_H
