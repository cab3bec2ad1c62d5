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
  int key_of(const std::string &name) const;
  // The header's interface constants of a value (FX_PRICE_id, FX_EXP_id, id_to_raw,
  // id_from_raw) from its cells' keys; cells_of lists the keys of `base` of type t.
  std::string interface(const std::string &id, const std::string &what, const std::vector<int> &keys) const;
  std::vector<int> cells_of(const std::string &base, const ir::Type *t) const;
  bool pow2_const(const ir::Expr *e, int &k) const; // a positive constant 2^k, raw a power of two
  int exp_of_key(int key) const;               // the key's price as 2^exp (pow2 keys)
  bool pow2_key(int key) const;
  int expr_exp(const ir::Expr *e) const;       // the node's price as 2^exp
  bool expr_pow2(const ir::Expr *e) const;
  // C expression for the exponent of the cell a place designates ("-33" or a table lookup).
  std::string place_exp(const ir::Place &p, const std::vector<int> &keys);
  std::string cell_name(const ir::Place &p, std::vector<const ir::PathStep *> &tail);

  // ---- expressions and statements (EmitCode.cpp) ----
  std::string lvalue(const ir::Place &p);
  std::string expr(const ir::Expr *e);          // int32_t at the node's price
  std::string rescale(const std::string &v, const ir::Expr *from, const std::string &to_exp);
  std::string convert(const std::string &v, double from_price, bool from_pow2, int from_exp, double to_price);
  // A value at 2^from_exp brought to a key's price (a power of two or a dictated price), and
  // a key's raw value brought to 2^to_exp.
  std::string to_key(const std::string &v, int from_exp, int key);
  std::string from_key(const std::string &v, int key, int to_exp);
  void stmt(const ir::Stmt *s, int depth, std::ostringstream &o);
  void function(const ir::Function *f, std::ostringstream &c, std::ostringstream &h);
  std::string type_decl(const ir::Type *t, const std::string &name);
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
  std::string cell_assignments(const std::string &lv, const ir::Type *t, const std::string &struct_name,
                               const std::string &path, const ir::Var *root);
  bool failed_ = false;
};

std::string c_name(const std::string &s); // "VsState::W" -> "VsState_W"
std::string short_num(double v);          // shortest decimal that reads back as v

} // namespace fx::emit

#endif
