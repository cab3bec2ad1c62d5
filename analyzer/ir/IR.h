// IR.h: the structured IR fxscale analyses: what the frontend produces, what every later
// stage reads.
//
// A Module holds struct types, constant global tables and functions. A function body is a
// tree of statements (assign, local declaration, constant-trip for, if/else, return, call)
// over expressions (constants, loads of places, arithmetic, comparisons, math intrinsics,
// calls, fx::range assumptions). Every node carries its source location. Places are a root
// variable and a path of field selections and array indices; the IR has no pointers, so
// aliasing comes only from reference parameters, which bind a callee's parameter to the
// caller's place. Nodes are owned by the Module (unique_ptr arenas), referenced by raw
// pointers elsewhere; node ids are dense so later stages keep per-node tables in vectors.
#ifndef FX_IR_IR_H
#define FX_IR_IR_H

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fx::ir {

struct SrcLoc {
  int file = -1; // index into Module::files; -1 = unknown
  unsigned line = 0, col = 0;
  bool valid() const { return file >= 0; }
};

// A range or price annotation as written (bounds already evaluated by the frontend).
struct Annot {
  bool has_range = false;
  double lo = 0, hi = 0;
  bool has_price = false;
  double price = 0;
  bool wide = false; // FX_WIDE: held in a double word
  SrcLoc range_loc, price_loc, wide_loc;
  bool any() const { return has_range || has_price || wide; }
};

enum class Scalar { Real, Int, Bool };

struct StructType;
struct Type {
  enum Kind { ScalarT, ArrayT, StructT } kind = ScalarT;
  Scalar scalar = Scalar::Real;   // ScalarT
  int64_t length = 0;             // ArrayT
  const Type *elem = nullptr;     // ArrayT
  const StructType *st = nullptr; // StructT
  // Number of scalar cells in an object of this type.
  int64_t cells() const;
  // The element type below every array dimension (the type itself if it is no array).
  const Type *innermost() const {
    const Type *t = this;
    while (t->kind == ArrayT)
      t = t->elem;
    return t;
  }
};

struct Field {
  std::string name;
  const Type *type = nullptr;
  Annot annot;
  SrcLoc loc;
  int64_t offset = 0; // first cell of the field inside its struct
};

struct StructType {
  std::string name; // qualified C++ name without namespaces, e.g. "VsState"
  std::vector<Field> fields;
  int64_t cells = 0;
  SrcLoc loc;
};

struct Function;
struct Var {
  enum Kind { Param, Local, Global } kind = Local;
  int id = 0;
  std::string name;
  const Type *type = nullptr;
  bool is_ref = false;   // reference parameter (binds the caller's place)
  bool is_const = false; // const-qualified (a const reference is read-only)
  Annot annot;
  SrcLoc loc;
  const Function *owner = nullptr; // null for globals
  std::vector<double> init;        // Global: the evaluated initialiser, one per cell
};

struct Expr;
// One step of a place path: a field of a struct, or an index into an array.
struct PathStep {
  int field = -1;             // >= 0: field index in the struct
  const Expr *index = nullptr; // array index expression (Int)
};

struct Place {
  const Var *root = nullptr;
  std::vector<PathStep> path;
  const Type *type = nullptr; // the type of the designated object
};

enum class Op {
#define FX_OP(E, name, arity, kind, source, runtime) E,
#include "ir/Ops.def"
};
constexpr int kOpCount = 0
#define FX_OP(E, name, arity, kind, source, runtime) +1
#include "ir/Ops.def"
    ;
enum class OpKind { Leaf, Arith, Math, Compare, Logic, Convert, Special };
// What Ops.def says of an operation.
struct OpInfo {
  const char *name;
  int arity;           // operands (-1: a call's, any number)
  OpKind kind;
  const char *source;  // Math: the C math function it is lowered from ("" otherwise)
  const char *runtime; // Math: the runtime function the emitted code calls ("" if none)
};
const OpInfo &op_info(Op op);
inline const char *op_name(Op op) { return op_info(op).name; }
// Natural order of value names, as people read them: runs of digits compare by value
// ("S::v[2]" before "S::v[10]"), the rest character by character. Reports list values in it.
bool natural_less(const std::string &a, const std::string &b);
// The shortest decimal that reads back as v (1e-09, not 0.000000): numbers in messages.
std::string shortest(double v);

struct Expr {
  int id = 0;
  Op op = Op::Const;
  Scalar type = Scalar::Real;
  SrcLoc loc;
  double value = 0;                  // Const
  Place place;                       // Load
  std::vector<const Expr *> args;    // operands; Call: arguments by value (ref args: refs)
  std::vector<Place> ref_args;       // Call: places bound to reference params (by index)
  const Function *callee = nullptr;  // Call
  double lo = 0, hi = 0;             // Assume: fx::range(args[0], lo, hi)
};

struct Stmt {
  enum Kind { Assign, Copy, Decl, For, If, Return, CallStmt, Block, Relate } kind = Block;
  int id = 0;
  SrcLoc loc;
  Place lhs;                       // Assign, Copy (destination)
  Place src;                       // Copy: a whole struct or array, same type as lhs
  const Var *var = nullptr;        // Decl (the local), For (the induction variable)
  const Expr *value = nullptr;     // Assign rhs, Decl init (may be null), Return value, CallStmt
  int64_t from = 0, to = 0, step = 1; // For: var = from; var < to (step > 0) or > to (step < 0)
  const Expr *cond = nullptr;      // If
  // Relate: fx::assume(relation), a fact among the values in scope the range analysis may use
  // (proven by it, or assumed and checked at run time). Only is_relation forms; its nodes
  // are never computed by the emitted code.
  const Expr *relation = nullptr;
  std::vector<const Stmt *> body;  // For, If-then, Block
  std::vector<const Stmt *> other; // If-else
};

struct Function {
  std::string name; // unqualified
  std::string qual_name; // as C++ names it from the global namespace ("nav::step")
  std::vector<const Var *> params;
  const Type *ret = nullptr; // null for void
  Annot ret_annot;
  bool is_kernel = false;
  SrcLoc loc;
  std::vector<const Stmt *> body;
  bool defined = false;
};

// A function FX_DRAW(kernel) names: verify passes every drawn set of the kernel's inputs
// through it (in the compiled original) before quantising. Not lowered.
struct DrawHook {
  std::string kernel;    // the kernel's unqualified name
  std::string qual_name; // the draw function, as C++ names it from the global namespace
  SrcLoc loc;
};

class Values; // Values.h

class Module {
public:
  Module();
  ~Module();
  std::vector<std::string> files;
  std::vector<DrawHook> draws;
  std::vector<std::unique_ptr<StructType>> structs;
  std::vector<std::unique_ptr<Function>> functions;
  std::vector<const Var *> globals;
  // The source computes in single precision somewhere (float): the compiled original rounds
  // to 24 bits where the IR, a real computation, does not (verify's original-vs-IR check).
  bool single_precision = false;

  const Type *scalar(Scalar s);
  const Type *array_of(const Type *elem, int64_t n);
  const Type *struct_type(const StructType *st);
  Var *new_var();
  Expr *new_expr(Op op, Scalar type, SrcLoc loc);
  Stmt *new_stmt(Stmt::Kind kind, SrcLoc loc);
  int expr_count() const { return static_cast<int>(exprs_.size()); }
  int stmt_count() const { return static_cast<int>(stmts_.size()); }
  int var_count() const { return static_cast<int>(vars_.size()); }
  const Expr *expr(int id) const { return exprs_[id].get(); }
  const Var *var(int id) const { return vars_[id].get(); }
  std::vector<const Function *> kernels() const;
  std::string loc_str(SrcLoc l) const;
  // Value identity (Values.h), computed on first use, once the module is complete.
  const Values &values() const;

private:
  mutable std::unique_ptr<Values> values_;
  std::vector<std::unique_ptr<Type>> types_;
  std::vector<std::unique_ptr<Var>> vars_;
  std::vector<std::unique_ptr<Expr>> exprs_;
  std::vector<std::unique_ptr<Stmt>> stmts_;
};

// The textual form (Printer.cpp): deterministic, one statement per line. Plain: statement
// lines in trailing comments (`fxscale analyze --dump-ir`); located: every node's location
// after it (`--dump-ir=located`), which ir/Parser.h reads back into the same module.
struct PrintOptions {
  bool locations = false;
};
std::string print(const Module &m, const PrintOptions &opt = {});

// What one scalar cell of a variable is, for reports and for the price table: its name in
// the contract's forms (`function::var[i]` for locals and parameters, `Struct::field[i][j]`
// for a field of the innermost struct holding the cell, `table[i]` for globals), the
// annotation that governs it (the field's or the variable's) and its scalar type.
struct CellInfo {
  std::string name;
  const Annot *annot = nullptr;
  Scalar scalar = Scalar::Real;
  SrcLoc decl_loc;
};
CellInfo describe_cell(const Var *root, int64_t cell);

// What fx::assume accepts: comparisons (<, <=, >, >=) of polynomials (+, -, *, negation,
// constants, loads, int-to-real) joined by &&. Returns null if e is one, else the first node
// that is not (for the diagnostic's location).
const Expr *non_relation(const Expr *e);

// Every local and loop variable a function body declares, at any depth (interpreters
// allocate them all at the function's entry).
void collect_locals(const std::vector<const Stmt *> &body, std::vector<const Var *> &out);

// Every statement of a body, or of every function of a module, at any depth.
void each_stmt(const std::vector<const Stmt *> &body, const std::function<void(const Stmt *)> &fn);
void each_stmt(const Module &m, const std::function<void(const Stmt *)> &fn);
// The value expression of every assignment and initialised declaration, by statement id.
std::map<int, const Expr *> assigned_values(const Module &m);

} // namespace fx::ir

#endif // FX_IR_IR_H
