// Emitter.h: internal to emit/: the state of one emission (see Emit.h).
#ifndef FX_EMIT_EMITTER_H
#define FX_EMIT_EMITTER_H

#include "emit/Emit.h"

#include <map>
#include <set>
#include <sstream>

namespace fx::emit {

class Emitter {
public:
  Emitter(const ir::Module &m, const ranges::Result &r, const scale::Plan &plan, const Options &opt,
          DiagList &diags)
      : m_(m), r_(r), plan_(plan), opt_(opt), diags_(diags) {}
  std::vector<File> run();

  // ---- prices (Emit.cpp) ----
  // Keys by value identity (ir::Values): a variable's cell, a struct field's element, a
  // function's result (-1: no analysed kernel reaches it).
  int key_of_cell(const ir::Var *root, int64_t cell) const;
  int key_of_field(const ir::StructType *st, int field, int64_t elem) const;
  int key_of_result(const ir::Function *fn) const;
  // The header's interface constants of a value (FX_PRICE_id, FX_EXP_id, id_to_raw,
  // id_from_raw) from its cells' keys.
  // `annot`: the value's annotation, when a narrower range than it was priced (state refined
  // to the hull of the kernels' stores: the header says so).
  std::string interface(const std::string &id, const std::string &what, const std::vector<int> &keys,
                        const ir::Annot *annot = nullptr) const;
  std::vector<int> cells_of(const ir::Var *v) const;                           // every cell's key
  std::vector<int> cells_of(const ir::StructType *st, int field) const;        // every element's
  int exp_of_key(int key) const;               // the key's price as 2^exp (pow2 keys)
  bool pow2_key(int key) const;
  int expr_exp(const ir::Expr *e) const;       // the node's price as 2^exp
  bool expr_pow2(const ir::Expr *e) const;
  // C expression for the exponent of the cell a place designates ("-33" or a table lookup).
  std::string place_exp(const ir::Place &p, const std::vector<int> &keys);
  // The name of the value a place's cells belong to (for C names and comments), the index
  // steps below it, and its identity: the innermost struct field (st, field) or the root.
  struct PlaceBase {
    const ir::StructType *st = nullptr;
    int field = -1;
  };
  std::string cell_name(const ir::Place &p, std::vector<const ir::PathStep *> &tail, PlaceBase *base = nullptr);
  int key_below(const ir::Place &p, const PlaceBase &b, int64_t flat) const; // element `flat` below the base
  // Each real reference parameter of f is bound to cells of one price per element (the plan
  // unifies those it chose, scale::unify_bound); else an fx-unsupported finding (failed_).
  void ref_params_agree(const ir::Function *f);

  // ---- expressions and statements (EmitCode.cpp) ----
  std::string lvalue(const ir::Place &p);     // the place's C lvalue (a promoted local where one holds it)
  std::string place_text(const ir::Place &p); // the place's own text
  std::string expr(const ir::Expr *e);          // int32_t at the node's price (a reused temp where one holds it)
  std::string expr_node(const ir::Expr *e);     // the node's own text
  // The text of each operation (EmitCode.cpp), dispatched through a table built from
  // ir/Ops.def: the node, its alignment plan, whether it is real, and its exponent as text.
  struct Node {
    const ir::Expr *e;
    const scale::Align &al;
    bool real;
    std::string E;
    bool wide; // held in a double word (int64_t): every operand is read into 64 bits
  };
#define FX_OP(E, name, arity, kind, source, runtime) std::string op_##E(const Node &n);
#include "ir/Ops.def"
  std::string operand(const Node &n, const ir::Expr *a, int side);
  std::string exp_of(const Node &n, int side) const;
  std::string by_pow2(const Node &n, const std::string &a, const std::string &note);
  std::string add_sub(const Node &n, bool add);
  std::string runtime_call(const Node &n);
  std::string min_max(const Node &n, bool min);
  std::string compare(const Node &n, const char *op);
  std::string and_or(const Node &n, bool is_and);
  // v at 2^from brought to 2^to (exponents as C text: literals, or table lookups), folded
  // where that is exact: a constant word moved without losing a bit, a move into a finer
  // price and straight out again.
  std::string shift(const std::string &v, const std::string &from, const std::string &to);
  // v (the C text of expression `from`) brought to 2^to_exp in a double word (to_wide) or a word
  std::string rescale(const std::string &v, const ir::Expr *from, const std::string &to_exp, bool to_wide);
  // v at 2^from in a double word or a word (from_wide) brought to 2^to in the other or the same
  std::string wshift(const std::string &v, const std::string &from, const std::string &to, bool from_wide, bool to_wide);
  bool wide(const ir::Expr *e) const { return e->type == ir::Scalar::Real && plan_.exprs[e->id].wide; }
  bool wide_key(int key) const { return key >= 0 && plan_.keys[key].wide; }
  bool place_wide(const ir::Place &p) const; // the place's declaration is FX_WIDE
  std::string convert(const std::string &v, double from_price, double to_price);
  // A value at 2^from_exp brought to a key's price (a power of two or a dictated price), and
  // a key's raw value brought to 2^to_exp.
  std::string to_key(const std::string &v, int from_exp, int key, bool from_wide);
  std::string from_key(const std::string &v, int key, int to_exp, bool to_wide);
  void stmt(const ir::Stmt *s, int depth, std::ostringstream &o);      // with the temps before and after it
  void stmt_text(const ir::Stmt *s, int depth, std::ostringstream &o); // the statement itself
  void function(const ir::Function *f, std::ostringstream &c, std::ostringstream &h);
  std::string type_decl(const ir::Type *t, const std::string &name, bool wide);
  std::string loc_comment(ir::SrcLoc l) const;

  const ir::Module &m_;
  const ranges::Result &r_;
  const scale::Plan &plan_;
  const Options &opt_;
  DiagList &diags_;
  const ir::Function *cur_ = nullptr;
  std::set<const ir::Var *> read_vars_; // locals of cur_ some expression reads (Decl of others: folded)
  std::map<std::string, std::string> exp_tables_; // table name -> definition
  std::set<std::string> used_tables_;
  std::set<const ir::Var *> used_globals_;
  std::string global_def(const ir::Var *g);
  std::string eva_driver(const std::string &unit, const std::vector<const ir::Function *> &kernels);
  std::string cell_assignments(const std::string &lv, const ir::Type *t, const ir::Var *root, int64_t &cell);
  bool failed_ = false;
  // Loops being unrolled (second pass): induction variable -> its value in this copy.
  std::map<const ir::Var *, long long> bound_;
  bool int_value(const ir::Expr *e, long long &v) const;
  bool unrolled(const ir::Stmt *s) const;

  // ---- reuse (Reuse.cpp): common subexpressions and loop-invariant values ----
  // A function is emitted twice. The first pass records each node's text and, per simple
  // statement, the nodes it evaluates unconditionally; plan_reuse then picks the texts to
  // compute once (before the first of several statements that evaluate them with no write
  // to what they read in between, or before a loop that writes nothing they read), and the
  // second pass declares those temps and uses them. A temp holds exactly the integer the
  // text computes, so the emitted code's results do not change.
  struct Temp {
    std::string name, text;
    const ir::Expr *rep = nullptr; // a node with that text
    std::string note;              // the comment on its declaration
    // a sine and a cosine of one angle (rep the fx_sin node, cos_rep the fx_cos node): both
    // from one fx_sincos call
    const ir::Expr *cos_rep = nullptr;
    std::string cos_text;
  };
  void plan_reuse(const ir::Function *f);
  std::string reuse_key(const ir::Expr *e, const std::string &text) const;
  void plan_block(const std::vector<const ir::Stmt *> &blk, std::set<std::string> active);
  void reuse_before(const ir::Stmt *s, const std::string &ind, std::ostringstream &o);
  void reuse_after(const ir::Stmt *s);
  // A cell a loop reads and writes at one place (an accumulator phi[j] += ... over i): held in
  // a local across the loop, loaded before it and stored after it.
  struct Promotion {
    const ir::Place *rep = nullptr;
    std::string text; // the place's first-pass text
    bool load = true; // its first access in the loop reads it (else: written first)
    std::string name;
  };
  void plan_promotions(const ir::Stmt *loop);
  void promote_before(const ir::Stmt *s, const std::string &ind, std::ostringstream &o);
  void promote_after(const ir::Stmt *s, const std::string &ind, std::ostringstream &o);
  std::map<const ir::Place *, std::string> place_text_;   // first pass: each place's text
  std::map<int, std::vector<Promotion>> promotions_;      // loop statement id -> its promoted cells
  std::map<std::string, std::string> promoted_;          // place text -> local (second pass)
  std::set<std::string> promoting_;                      // planning: cells enclosing loops hold
  bool recording_ = false;
  bool quiet_ = false;                                  // first pass: no diagnostics
  int cond_depth_ = 0;                                  // inside a ?: arm or the right of && ||
  std::vector<const ir::Expr *> *rec_ = nullptr;        // the statement being recorded
  std::vector<int> expr_stack_;
  std::map<int, std::string> text_;                     // node id -> its own text (first pass)
  std::map<int, std::string> key_;                      // node id -> text and the variables it reads
  std::map<int, int> parent_;                           // node id -> enclosing node id, -1 at the top
  std::map<int, std::vector<const ir::Expr *>> recs_;   // statement id -> nodes it evaluates always
  std::map<int, std::vector<Temp>> temps_before_;       // statement id -> temps declared before it
  std::map<int, std::vector<std::string>> temps_after_; // statement id -> texts whose temp ends with it
  std::map<std::string, std::string> active_;           // text -> temp name (second pass)
  int temp_count_ = 0;
};

// The variables an expression or a place's indices read (loads, indices, reference bindings).
void reads(const ir::Expr *e, std::set<const ir::Var *> &out);
void reads(const ir::Place &p, std::set<const ir::Var *> &out);
bool writes_by_calls(const ir::Stmt *s); // a call in the statement (not its body) writes through a reference
std::string c_name(const std::string &s); // "VsState::W" -> "VsState_W"
std::string short_num(double v);          // shortest decimal that reads back as v

} // namespace fx::emit

#endif
