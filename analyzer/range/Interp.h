// Interp.h: internal to the range stage: the abstract interpreter behind Analysis.h.
//
// Memory is one arena of abstract cells; a frame binds each variable of a function to the
// first cell of its storage (reference parameters to the caller's cells). All locals of a
// function are allocated at its entry, so branches never change the arena's size and two
// memories can be joined cell by cell. A return inside an undecided branch joins the
// memory into the frame's exit memory and marks the path dead.
#ifndef FX_RANGE_INTERP_H
#define FX_RANGE_INTERP_H

#include "range/Affine.h"
#include "range/Analysis.h"
#include "range/ErrorTransfer.h"
#include "range/Sym.h"

#include <map>
#include <optional>
#include <set>

namespace fx::ranges {

// Per-pass configuration and what survives between passes.
struct PassState {
  std::map<int, Interval> entry;   // key -> refined entry range (pass 2)
  std::set<int> entry_assumed;     // keys whose entry range is an assumption (input)
  std::set<int> unproven;          // keys whose annotation a store could not keep (output)
  std::map<int, std::string> unproven_reason;
  std::map<int, Interval> store_hull; // key -> hull of all stores (for the next pass)
  // Keys that some kernel receives from outside: cells of a struct parameter the kernel
  // reads but does not write while it writes another object of the same type (Interp.cpp,
  // run_kernel). Their values come from the caller, so they are never narrowed to the hull
  // of the stores (architecture.md: a struct type's field is the hull over every role it
  // plays).
  std::set<int> input_keys;
  // State cells, by (root struct type, cell offset), that some kernel reads with the value it
  // was called with, and those some kernel initialises: stores on every path without first
  // reading the value it was called with (block 4.0 setting S = I). A key is narrowed to the
  // hull of its stores only where every such cell it reads from outside is initialised by a
  // kernel (Analysis.cpp): otherwise the host's value (a counter's initial 0) reaches the
  // kernels, and a refinement may narrow a range only where no value comes from outside it.
  std::set<std::pair<const ir::Type *, int64_t>> read_entry, initialised;
  std::map<int, std::set<std::pair<const ir::Type *, int64_t>>> key_cells; // key -> its state cells
  // key -> the values a kernel's state cells hold when it returns (Interp::run_kernel)
  struct ExitVal {
    Interval range, fixed; // fixed: its fixed-point values (roundoff pass)
    double err = 0;
    bool assumed = false;
    bool taylor = false; // err is a Taylor form's bound
  };
  std::map<int, std::vector<ExitVal>> exit_vals;
  struct Violation {
    ir::SrcLoc loc;
    Interval value;
    bool is_assume = false;
    bool set = false;
    Interval assumed; // an fx::range: its [lo, hi]
  };
  std::map<std::pair<int, int>, Violation> violations; // (node id, key) -> what failed
  // fx::assume statements (by stmt id): how often each was met, and how often proven or
  // contradicted by Z3 (the ranges-only passes judge them; the roundoff passes use them).
  struct RelationSeen {
    ir::SrcLoc loc;
    int met = 0, proven = 0, contradicted = 0, unusable = 0;
  };
  std::map<int, RelationSeen> relations;
  bool emit = false;               // report findings in this pass
  // The roundoff pass: operations whose fixed-point operands leave their domain where the
  // exact ones do not (ErrorTransfer::op's message), by expr id; reported by with_errors.
  std::map<int, std::pair<ir::SrcLoc, std::string>> fixed_domain;
  // A kernel the analysis cannot finish (it unrolls beyond kMaxOps operations, or nests
  // calls deeper than kMaxCallDepth): where and why; the pass stops there.
  bool fatal = false;
  ir::SrcLoc fatal_loc;
  std::string fatal_msg;
};

// What one pass analyses at most per kernel: abstract operations (every loop is unrolled,
// every call inlined; about 3 s of analysis) and the depth of nested calls (the reference
// interpreter's limit too, exec/Exec.cpp).
constexpr unsigned long long kMaxOps = 3000000;
// At most this many values of an integer truncated from a real are analysed one by one
// (Interp::split_on_int): a table's segments.
constexpr int kMaxIntParts = 64;
constexpr size_t kMaxCallDepth = 64;

class Interp {
public:
  Interp(const ir::Module &m, const Options &opt, DiagList &diags, Result &res, Prover *prover,
         PassState &ps, const ErrorTransfer *tr);
  void run_kernel(const ir::Function *k);
  void fatal(ir::SrcLoc loc, const std::string &msg);
  unsigned long long ops = 0;

private:
  struct Frame {
    const ir::Function *fn = nullptr;
    std::map<int, int64_t> base; // var id -> first cell
    bool dead = false;
    std::optional<std::vector<AVal>> exit_mem;
    std::optional<AVal> ret;
    // Roundoff pass: returns so far, and the exit memories left by a branch the fixed-point
    // code may decide otherwise whose arms return (the two codes may leave the function at
    // different returns): at its end, every cell the later paths change, and the result,
    // carry the spread of all their values (Interp::end_flips).
    int returns = 0;
    bool flip_ret = false;
    std::vector<std::vector<AVal>> flip_exits;
  };

  // ---- memory (Interp.cpp) ----
  int key_for(const ir::Var *root, int64_t cell);
  int value_key(int value);
  int64_t alloc(const ir::Var *v);
  void init_entry(const ir::Var *v, int64_t base, bool input);
  std::vector<int64_t> resolve(const ir::Place &p, Frame &f, ir::SrcLoc loc);
  AVal load(int64_t cell, const ir::Expr *at);
  void store(int64_t cell, AVal v, const ir::Stmt *at, bool weak);
  AVal join(const AVal &a, const AVal &b);
  void join_into(std::vector<AVal> &into, const std::vector<AVal> &other);

  // ---- statements (Interp.cpp; fx::assume in Relate.cpp) ----
  void exec(const std::vector<const ir::Stmt *> &body, Frame &f);
  void exec(const ir::Stmt *s, Frame &f);
  void exec_if(const ir::Stmt *s, Frame &f);
  // an if whose condition the fixed-point code may decide otherwise (Flips.cpp)
  void exec_flip(const ir::Stmt *s, Frame &f, size_t facts_before);
  void select_arms(const ir::Expr *e, Frame &f, bool relax, AVal &a, AVal &b); // (InterpExpr.cpp)
  void end_flips(Frame &f, std::vector<AVal> &exit);
  // the roundoff pass' jumps between two memories, per cell, and their carrying into a memory
  std::vector<double> flip_spreads(const std::vector<AVal> &a, const std::vector<AVal> &b) const;
  void carry_spreads(std::vector<AVal> &mem, const std::vector<double> &spread);
  void carry_spread(std::vector<AVal> &mem, size_t cell, double spread);
  // An integer truncated from one real cell (`int i = (int)s;`), with at most kMaxIntParts
  // values: the statements after it analysed once per value (Parts.cpp). false: not such a
  // statement, or the parts could not be used (the caller goes on as usual).
  // body[at] is the statement, the rest of body what is analysed per value.
  bool split_on_int(const std::vector<const ir::Stmt *> &body, size_t at, Frame &f);
  struct PartRun;
  PartRun run_part(const std::vector<const ir::Stmt *> &rest, const std::vector<AVal> &at, int64_t icell,
                   int64_t scell, double v, const Interval &exact_s, const Interval &fixed_s, Frame &f);
  int parts_depth_ = 0;
  std::optional<AVal> call(const ir::Expr *e, Frame &f);
  AVal returned(const ir::Function *fn, AVal r);
  // relax (a branch the fixed-point code may decide otherwise): each bound widened by the
  // compared values' error bounds. Each cell narrowed is listed in `touched` (the cell, its
  // new vid), so that the caller can give back the cells the arm did not store into.
  using Touched = std::vector<std::pair<int64_t, long long>>;
  void refine(const ir::Expr *cond, bool truth, Frame &f, bool relax = false, Touched *touched = nullptr);
  // a cell refined for an arm and not stored into since holds its value from before the arm
  static void untouch(std::vector<AVal> &mem, const std::vector<AVal> &before, const Touched &t);
  // fx::assume: judged (ranges-only passes) and, unless contradicted, a fact for later
  // queries of this kernel's path (facts_; a branch's own facts end with it).
  void relate(const ir::Stmt *s, Frame &f);
  bool relation_atoms(const ir::Expr *e, Frame &f, std::vector<SymRelation> &out,
                      std::vector<const ir::Expr *> &atoms);
  bool relation_bound(const ir::Expr *atom, const SymRelation &r, Frame &f, int assumed_by);
  int relation_node(const ir::Expr *e, Frame &f); // -1: not one cell's value
  std::vector<SymRelation> known_facts() const;
  // Z3 on an fx::range or annotation, with the facts in the reported pass; assumed_by: the
  // expr id of an assumed relation the proof used (-1: none).
  bool prove_within(int sym, double lo, double hi, int site, int &assumed_by);
  std::string resting_on(int why) const; // an assumed value's origin: its fx::range or relation

  // ---- expressions (InterpExpr.cpp) ----
  AVal eval(const ir::Expr *e, Frame &f);
  AVal eval_op(const ir::Expr *e, Frame &f);
  AVal make(const Interval &iv, bool assumed);               // a fresh leaf
  AVal arith(const ir::Expr *e, const AVal &a, const AVal *b); // + - * / neg
  // the transfer function of each operation (InterpExpr.cpp), and what they share
#define FX_OP(E, name, arity, kind, source, runtime) AVal op_##E(const ir::Expr *e, Frame &f);
#include "ir/Ops.def"
  AVal arith_op(const ir::Expr *e, Frame &f);   // neg + - * /: the operands, then arith
  AVal comparison(const ir::Expr *e, Frame &f); // < <= > >= == !=
  AVal logic(const ir::Expr *e, Frame &f);      // and, or
  static bool has_call(const ir::Expr *e);      // a call anywhere in e (it may store)
  AVal sin_cos(const ir::Expr *e, const AVal &a, const AVal *b);
  AVal asin_acos(const ir::Expr *e, const AVal &a, const AVal *b);
  AVal exp_of_arg(const ir::Expr *e, const AVal &a, const AVal *b);
  AVal log_of_arg(const ir::Expr *e, const AVal &a, const AVal *b);
  AVal atan2_of(const ir::Expr *e, const AVal &a, const AVal *b);
  AVal sqrt_of(const ir::Expr *e, const AVal &a, const AVal *b);
  AVal fabs_of(const ir::Expr *e, const AVal &a, const AVal *b);
  AVal min_max(const ir::Expr *e, const AVal &a, const AVal *b);
  AVal fresh_math(const ir::Expr *e, const AVal &a, const AVal *b, const Interval &iv);
  AVal with_error(const ir::Expr *e, const AVal &a, const AVal *b, AVal r); // roundoff pass: tr_->op
  void record(const ir::Expr *e, const AVal &v);
  void domain(const ir::Expr *e, const std::string &msg);

  const ir::Module &m_;
  const Options &opt_;
  DiagList &diags_;
  Result &res_;
  Prover *prover_;
  PassState &ps_;
  const ErrorTransfer *tr_; // the roundoff pass: the error transfer (null: ranges only)
  SymGraph syms_;
  struct Fact {
    SymRelation rel;
    int assumed_by = -1; // the relation's expr id where it is an assumption
  };
  std::vector<Fact> facts_;
  std::vector<AVal> mem_;
  std::vector<int> cell_key_;
  std::vector<bool> stored_; // per cell of the kernel's parameters: stored to in this call
  // per cell of the kernel's state parameters: (root struct type, offset) and whether this
  // call read the value it was called with (PassState::read_entry)
  std::vector<std::pair<const ir::Type *, int64_t>> state_cell_;
  std::vector<bool> read_entry_;
  std::map<std::pair<int, int64_t>, int> key_cache_;
  std::map<int, int64_t> global_base_;
  std::vector<const ir::Function *> stack_;
  int next_symbol_ = 1;
  long long next_vid_ = 1;
  bool abort_ = false; // an unrecoverable finding in this kernel (recursion, bad index)
  int flipping_ = 0;    // roundoff pass: inside the arms of this many flipping branches
  std::set<std::pair<int, int>> reported_; // (finding kind, node id) already reported
};

// After every kernel of a pass: the values state cells hold on return join their ranges
// (and, with prices, their error bounds and fixed-point hulls).
void hull_exit_values(PassState &ps, Result &res, bool priced);

// A comparison's operator with its operands swapped, and the bound `x OP y` puts on x
// (an integer x strictly: x < y is x <= y - 1). Branch refinement and fx::assume share them.
ir::Op mirrored(ir::Op o);
Interval bound_of(ir::Op o, const Interval &y, ir::Scalar x_type);

} // namespace fx::ranges

#endif // FX_RANGE_INTERP_H
