// Exec.h: the reference interpreter of the IR, in float or in fixed point.
//
// Float mode runs the IR in double, as the compiled float source does (same operations in
// the same order), and observes every value: the instrumented float run that checks the
// static ranges (soundness, tightness) and counts violated assumptions. Fixed mode runs the
// IR on integers at the prices of a scale::Plan with the target's rounding: every operation
// result is rounded to its own price, products are formed exactly (64-bit raw product,
// then a rounding shift), quotients from a pre-shifted dividend, sqrt/sin/cos rounded to
// nearest from the exact function of the fixed input; a double word that an operation taking
// one word reads is narrowed first, as emitted. This is the semantics the emitted C
// implements; measured against long double it checks the roundoff bounds.
//
// Objects (a kernel's reference arguments) persist across calls: state lives in them.
#ifndef FX_EXEC_EXEC_H
#define FX_EXEC_EXEC_H

#include "ir/IR.h"
#include "range/Analysis.h"
#include "scale/Scale.h"

#include "llvm/Support/Error.h"

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fx::exec {

// Float: double, as the compiled source. Exact: long double, the reference for roundoff.
// Fixed: integers at the plan's prices.
enum class Mode { Float, Exact, Fixed };

struct Observed {
  double lo = 0, hi = 0;
  bool seen = false;
  long long outside_annotation = 0; // values outside the key's FX_RANGE
  void add(double v) {
    if (!seen || v < lo) lo = v;
    if (!seen || v > hi) hi = v;
    seen = true;
  }
};

// The path of a cell below an object of type t, as Machine::set/get name it: "xhat.alpha[2]".
std::string cell_path(const ir::Type *t, int64_t cell);

class Machine {
public:
  // keys: the analysis result whose key numbering prices and observations use (the names
  // are matched, so the same IR gives the same keys). pricing: required in Fixed mode.
  Machine(const ir::Module &m, const ranges::Result &keys, Mode mode,
          const scale::Pricing *pricing = nullptr, int word_bits = 32);

  // An object of a struct type, to pass by reference; returns its handle.
  int object(const std::string &struct_name);
  // An object for a reference parameter of any type: a struct's (as above), or the cells of
  // a scalar or array parameter itself (`double &o`, `double (&a)[3]`: paths "", "[2]").
  int object(const ir::Var *param);
  // Set / get a scalar cell of an object by its name below the object ("psi",
  // "dgamma[3][1]", "xhat.alpha[2]"), in physical units (fixed mode converts).
  void set(int obj, const std::string &path, double value);
  double get(int obj, const std::string &path) const;
  // The same by a cell found once (cell_of_path), for callers that set one cell many times.
  int64_t cell_of_path(int obj, const std::string &path) const { return objects_.at(obj).cells.at(path); }
  void set_cell(int64_t c, double value);
  // The same in long double: the exact mode's value itself (a double word's 62 bits are more
  // than a double holds), and the last call's result.
  long double get_long(int obj, const std::string &path) const;
  long double last_result() const { return last_result_; }
  // Call a function: reference parameters take objects in order, value parameters the
  // scalars in order. Returns the result (0 for void), or an error where the program cannot
  // be run (a division by zero, an index out of bounds, calls nested too deep, no such
  // function): the analyzer's error style, llvm::Expected.
  llvm::Expected<double> call(const std::string &function, const std::vector<int> &objects,
              const std::vector<double> &scalars = {});

  // Observations (float and fixed): per key, and the counts of run-time checks.
  const std::vector<Observed> &observed() const { return obs_; }
  void reset_observed() { std::fill(obs_.begin(), obs_.end(), Observed{}); }
  long long assumption_violations() const { return assume_viol_; }
  std::map<int, long long> assumption_violations_by_expr() const { return assume_by_expr_; }
  long long overflows() const { return overflows_; }
  unsigned long long ops() const { return ops_; }
  // Operations evaluated, by kind (ir::Op as index): machine-cost counts.
  const std::vector<unsigned long long> &op_counts() const { return op_counts_; }
  // Accesses and control flow of the same runs: loads and stores of memory (array elements,
  // struct fields, reference parameters, globals; a struct copy counts each cell), loop
  // iterations, and if statements decided.
  struct FlowCounts {
    unsigned long long loads = 0, stores = 0, iterations = 0, branches = 0;
  };
  const FlowCounts &flow_counts() const { return flow_; }
  void reset_op_counts() {
    std::fill(op_counts_.begin(), op_counts_.end(), 0);
    flow_ = FlowCounts{};
  }

private:
  struct V { // a value: double (float mode) or raw integer at its node's price (fixed mode)
    long double f = 0;
    long long raw = 0;
  };
  struct Frame {
    // var id -> first cell, by id - lo over the function's ids (Machine::frame_layout)
    int lo = 0;
    std::vector<int64_t> slot;
    int64_t base(int id) const {
      const size_t i = static_cast<size_t>(id - lo);
      if (id < lo || i >= slot.size() || slot[i] < 0)
        throw std::logic_error("unbound variable");
      return slot[i];
    }
    void bind(int id, int64_t cell) { slot[static_cast<size_t>(id - lo)] = cell; }
    V ret;
    double ret_price = 1.0;
    bool returned = false;
  };
  double call_or_throw(const std::string &function, const std::vector<int> &objects,
                       const std::vector<double> &scalars);
  V eval(const ir::Expr *e, Frame &f);
  V eval_op(const ir::Expr *e, Frame &f);
  // the transfer function of each operation (ExecEval.cpp), and what they share
#define FX_OP(E, name, arity, kind, source, runtime) V op_##E(const ir::Expr *e, Frame &f);
#include "ir/Ops.def"
  V operand(const ir::Expr *e, const ir::Expr *a, Frame &f);
  long double real(const ir::Expr *a, const V &v) const;
  bool truth(const V &v) const;
  V add_sub(const ir::Expr *e, Frame &f, bool add);
  V min_max(const ir::Expr *e, Frame &f, bool mn);
  V and_or(const ir::Expr *e, Frame &f, bool is_and);
  V math(const ir::Expr *e, Frame &f, long double (*exact)(long double), double (*dbl)(double), bool clamp_unit);
  template <typename Cmp> V compare(const ir::Expr *e, Frame &f, Cmp cmp);
  void exec(const std::vector<const ir::Stmt *> &body, Frame &f);
  bool exec(const ir::Stmt *s, Frame &f); // false: returned
  int64_t cell_of(const ir::Place &p, Frame &f);
  bool relation_holds(const ir::Expr *rel, Frame &f); // fx::assume (float and exact modes)
  long double relation_value(const ir::Expr *e, Frame &f, long double &mag);
  V load(int64_t cell, const ir::Expr *at);
  void store(int64_t cell, V v, double from_price);
  V run(const ir::Function *fn, std::vector<int64_t> ref_bases, std::vector<V> args,
        std::vector<double> arg_prices);
  
  // An integer value of float/exact mode. Through double: a long double to integer
  // conversion switches the x87 control word, which made array indexing the hot spot.
  static long long int_of(long double f) { return static_cast<long long>(static_cast<double>(f)); }
  long long to_raw(long double x, double price) const;
  long long rescale(long long raw, double from, double to) const;
  long long div_round(__int128 num, __int128 den) const;
  double eprice(const ir::Expr *e) const;
  void check_word(long long raw, int bits);
  int64_t alloc(const ir::Var *v);
  int64_t alloc_type(const ir::Type *t, const std::string &root_name, const ir::Var *as);

  const ir::Module &m_;
  const ranges::Result &keys_;
  Mode mode_;
  const scale::Pricing *pricing_;
  int word_bits_;
  long double last_result_ = 0;
  int ebits(const ir::Expr *e) const; // the bits of e's word (a double word's 63, else word_bits_)
  long double read(const ir::Expr *e, int side, const V &v) const; // operand `side` as e reads it
  std::vector<V> mem_;
  std::vector<int> cell_key_;
  std::vector<double> cell_price_; // fixed mode: the key's price (1 for integers)
  std::vector<ir::Scalar> cell_scalar_;
  struct Obj {
    const ir::StructType *st;
    int64_t base;
    std::map<std::string, int64_t> cells; // path -> cell
  };
  std::vector<Obj> objects_;
  std::map<int, int64_t> global_base_;
  std::vector<Observed> obs_;
  std::vector<std::unique_ptr<ir::Var>> object_vars_;
  struct Layout { // per variable: each cell's key, price and scalar type (computed once)
    std::vector<int> key;
    std::vector<double> price;
    std::vector<ir::Scalar> scalar;
  };
  std::map<const ir::Var *, Layout> layouts_;
  const Layout &layout(const ir::Var *v);
  long long assume_viol_ = 0, overflows_ = 0;
  std::map<int, long long> assume_by_expr_;
  unsigned long long ops_ = 0;
  std::vector<unsigned long long> op_counts_ = std::vector<unsigned long long>(32, 0);
  FlowCounts flow_;
  int depth_ = 0;
  // a function's parameters and locals, and the span of their ids (built once per function)
  struct FrameLayout {
    std::vector<const ir::Var *> locals;
    int lo = 0, n = 0;
  };
  std::map<const ir::Function *, FrameLayout> frame_layouts_;
  const FrameLayout &frame_layout(const ir::Function *fn);
  double last_ret_price_ = 1.0; // price of the last returned value (fixed mode)
};

} // namespace fx::exec

#endif // FX_EXEC_EXEC_H
