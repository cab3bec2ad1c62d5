// Lowerer.h: internal to the frontend: the per-translation-unit lowering state.
//
// Split by what it lowers: LowerDecl.cpp (types, structs, annotations, globals, functions),
// LowerExpr.cpp (expressions and places), LowerStmt.cpp (statements and loops).
#ifndef FX_FRONTEND_LOWERER_H
#define FX_FRONTEND_LOWERER_H

#include "frontend/Frontend.h"

#include <clang/AST/ASTContext.h>
#include <clang/AST/Decl.h>
#include <clang/AST/Expr.h>
#include <clang/AST/Stmt.h>
#include <clang/AST/ExprCXX.h>
#include <clang/Basic/SourceManager.h>

#include <map>
#include <optional>
#include <set>
#include <string>

namespace fx::frontend {

// State shared by all translation units of one run.
class Session {
public:
  std::map<std::string, ir::Function *> functions; // by qualified name + signature
  std::map<std::string, ir::Function *> by_c_name;  // by the name the emitted C gives it
  std::map<const ir::Function *, std::string> internal_file; // internal linkage: its file
  std::map<std::string, ir::StructType *> structs;
  std::map<std::string, ir::Var *> globals;
  std::vector<std::pair<const ir::Expr *, ir::Function *>> calls; // for finish()
  std::set<const ir::Function *> broken; // lowering stopped at an unsupported construct
  std::set<const ir::Function *> duplicate_reported; // a second, different definition was reported
};

// Thrown to abandon the current function after an fx-unsupported finding was recorded.
struct Unsupported {};

// The cells of a constant's evaluated value, in the IR's cell order (LowerDecl.cpp).
void flatten_value(const clang::APValue &v, const ir::Type *t, std::vector<double> &out);

class Lowerer {
public:
  Lowerer(clang::ASTContext &ctx, ir::Module &m, DiagList &diags, Session &s)
      : ctx_(ctx), sm_(ctx.getSourceManager()), m_(m), diags_(diags), s_(s) {}

  int lower_kernels();
  // The FX_DRAW functions of this translation unit (checked against `kernels`), into m_.draws.
  void lower_draws(const std::vector<const clang::FunctionDecl *> &kernels);
  // Lower the bodies of functions the session knows but has no definition for; returns
  // how many were found in this translation unit.
  int lower_missing();

  // ---- LowerDecl.cpp ----
  ir::SrcLoc loc(clang::SourceLocation l);
  const ir::Type *lower_type(clang::QualType t, clang::SourceLocation where);
  ir::StructType *lower_struct(const clang::RecordDecl *rd);
  ir::Annot read_annot(const clang::Decl *d);
  std::optional<double> eval_const(const clang::Expr *e);
  ir::Function *function_for(const clang::FunctionDecl *fd);
  void lower_body(const clang::FunctionDecl *fd, ir::Function *f);
  ir::Var *global_for(const clang::VarDecl *vd, clang::SourceLocation use);
  [[noreturn]] void unsupported(clang::SourceLocation l, const std::string &what, const std::string &fix = "");

  // ---- LowerExpr.cpp ----
  const ir::Expr *expr(const clang::Expr *e);
  // `text` of the source an expression spans, quoted and shortened for a message.
  std::string source_text(const clang::Stmt *e) const;
  const ir::Expr *as_real(const ir::Expr *e);
  const ir::Expr *rvalue_of(const clang::Expr *e, ir::Scalar t);
  ir::Place place(const clang::Expr *e);
  const ir::Expr *call(const clang::CallExpr *ce);
  // fx::assume(rel) as a statement: a Relate of its relation (ir/IR.h, non_relation).
  void relation(const clang::CallExpr *ce, std::vector<const ir::Stmt *> &out);

  // ---- LowerStmt.cpp ----
  void stmt(const clang::Stmt *st, std::vector<const ir::Stmt *> &out);
  void for_stmt(const clang::ForStmt *fs, std::vector<const ir::Stmt *> &out);
  void assign(const clang::Expr *lhs, const ir::Expr *value, clang::SourceLocation l,
              std::vector<const ir::Stmt *> &out);

  clang::ASTContext &ctx_;
  const clang::SourceManager &sm_;
  ir::Module &m_;
  DiagList &diags_;
  Session &s_;
  ir::Function *cur_ = nullptr;                         // function being lowered
  std::map<const clang::VarDecl *, ir::Var *> vars_;    // locals and params of cur_
  std::set<const clang::VarDecl *> loop_vars_;          // induction variables in scope
  std::set<const clang::VarDecl *> wide_consts_;        // folded constants with FX_WIDE, reported once
  std::set<const clang::FunctionDecl *> lowering_;      // in progress (recursion guard)
  // The deepest expression nesting lowered (operations and conversions; LowerExpr.cpp).
  static constexpr int kMaxExprDepth = 300;
  int expr_depth_ = 0;
};

ir::Scalar scalar_of(clang::QualType t);
bool is_fx_assume(const clang::FunctionDecl *fd);
// Names of the source the emitted C99 cannot carry (a local named like the emitted code's
// temporaries, a C99 keyword, a function named like the C library's): fx-unsupported at
// each declaration (Names.cpp).
void reserved_names(const ir::Module &m, DiagList &diags);

} // namespace fx::frontend

#endif // FX_FRONTEND_LOWERER_H
