// Cost.cpp: see Cost.h.
#include "cost/Cost.h"

#include <clang/AST/ASTContext.h>
#include <clang/AST/Expr.h>
#include <clang/AST/Stmt.h>
#include <clang/Basic/SourceManager.h>
#include <clang/Frontend/ASTUnit.h>
#include <clang/Frontend/TextDiagnosticPrinter.h>
#include <clang/Tooling/CompilationDatabase.h>
#include <clang/Tooling/Tooling.h>
#include <llvm/Support/FormatVariadic.h>
#include <llvm/Support/JSON.h>
#include <llvm/Support/Path.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#ifndef FX_CLANG_RESOURCE_DIR
#define FX_CLANG_RESOURCE_DIR ""
#endif

namespace fx::cost {
namespace {
using namespace clang;

// The running count of a piece of code: the most expensive path's operations and runtime
// calls, the bounds of each runtime function's calls over all paths, and the cycles of the
// most and least expensive paths.
struct Acc {
  Counts ops, calls, lo, hi;
  double wc = 0, bc = 0;
  bool branched = false;
};

void add_into(Counts &a, const Counts &b, double times) {
  for (const auto &[k, v] : b)
    a[k] += v * times;
}
void add(Acc &a, const Acc &b, double times = 1) {
  add_into(a.ops, b.ops, times);
  add_into(a.calls, b.calls, times);
  add_into(a.lo, b.lo, times);
  add_into(a.hi, b.hi, times);
  a.wc += b.wc * times;
  a.bc += b.bc * times;
  a.branched = a.branched || b.branched;
}
// Either of two paths.
Acc either(const Acc &x, const Acc &y) {
  Acc r = x.wc >= y.wc ? x : y; // the worst path's operations
  r.lo.clear();
  r.hi.clear();
  std::set<std::string> keys;
  for (const auto &[k, v] : x.lo) keys.insert(k);
  for (const auto &[k, v] : y.lo) keys.insert(k);
  for (const auto &[k, v] : x.hi) keys.insert(k);
  for (const auto &[k, v] : y.hi) keys.insert(k);
  auto get = [](const Counts &c, const std::string &k) {
    auto it = c.find(k);
    return it == c.end() ? 0.0 : it->second;
  };
  for (const std::string &k : keys) {
    r.lo[k] = std::min(get(x.lo, k), get(y.lo, k));
    r.hi[k] = std::max(get(x.hi, k), get(y.hi, k));
  }
  r.wc = std::max(x.wc, y.wc);
  r.bc = std::min(x.bc, y.bc);
  r.branched = true;
  return r;
}

class Coster {
public:
  Coster(const Counts &table, std::map<std::string, std::pair<const FunctionDecl *, ASTContext *>> defs)
      : table_(table), defs_(std::move(defs)) {}

  llvm::Expected<FunctionCost> function(const std::string &name) {
    auto done = costs_.find(name);
    if (done != costs_.end())
      return done->second;
    auto d = defs_.find(name);
    if (d == defs_.end())
      return llvm::createStringError(llvm::inconvertibleErrorCode(), "no definition of " + name);
    if (!active_.insert(name).second)
      return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                     where(d->second.first->getBeginLoc(), *d->second.second) +
                                         "cost: a recursive call of '" + name + "'");
    ASTContext *saved = ctx_;
    ctx_ = d->second.second;
    Acc a = stmt(d->second.first->getBody());
    ctx_ = saved;
    active_.erase(name);
    if (failed_)
      return llvm::createStringError(llvm::inconvertibleErrorCode(), errmsg_);
    FunctionCost fc;
    fc.name = name;
    const SourceManager &sm = d->second.second->getSourceManager();
    const PresumedLoc pl = sm.getPresumedLoc(d->second.first->getBeginLoc());
    fc.file = pl.isValid() ? pl.getFilename() : "";
    fc.line = pl.isValid() ? pl.getLine() : 0;
    fc.ops = a.ops;
    fc.calls = a.calls;
    fc.calls_lo = a.lo;
    fc.calls_hi = a.hi;
    fc.cycles = a.wc;
    fc.cycles_best = a.bc;
    fc.exact = !a.branched;
    costs_[name] = fc;
    return fc;
  }

private:
  const Counts &table_;
  std::map<std::string, std::pair<const FunctionDecl *, ASTContext *>> defs_;
  std::map<std::string, FunctionCost> costs_;
  std::set<std::string> active_;
  ASTContext *ctx_ = nullptr;
  std::string errmsg_; // the first error, FILE:LINE:COL: cost: ...
  bool failed_ = false;

  static std::string where(SourceLocation l, ASTContext &c) {
    const PresumedLoc pl = c.getSourceManager().getPresumedLoc(l);
    return pl.isValid() ? std::string(pl.getFilename()) + ":" + std::to_string(pl.getLine()) + ":" +
                              std::to_string(pl.getColumn()) + ": "
                        : std::string();
  }
  Acc error(SourceLocation l, const std::string &msg) {
    if (!failed_) {
      failed_ = true;
      errmsg_ = where(l, *ctx_) + "cost: " + msg;
    }
    return {};
  }

  double cyc(const std::string &kind) const {
    auto it = table_.find(kind);
    return it == table_.end() ? 0.0 : it->second;
  }
  Acc op(const std::string &kind, double n = 1) const {
    Acc a;
    a.ops[kind] = n;
    a.wc = a.bc = cyc(kind) * n;
    return a;
  }

  // A memory location (an array element, a struct field, what a pointer points to, a global),
  // as opposed to a local scalar, which lives in a register.
  static bool memory(const Expr *e) {
    e = e->IgnoreParens();
    if (isa<ArraySubscriptExpr>(e) || isa<MemberExpr>(e))
      return true;
    if (const auto *u = dyn_cast<UnaryOperator>(e))
      return u->getOpcode() == UO_Deref;
    if (const auto *d = dyn_cast<DeclRefExpr>(e))
      if (const auto *v = dyn_cast<VarDecl>(d->getDecl()))
        return v->hasGlobalStorage() || v->getType()->isRecordType() || v->getType()->isArrayType();
    return false;
  }
  // Words of a load or store of type t (a struct copy moves each of its words).
  double words(QualType t) const {
    if (t->isRecordType() || t->isArrayType())
      return std::max(1.0, std::ceil(ctx_->getTypeSize(t) / 32.0));
    return 1;
  }
  // The address computation of an lvalue (its indices), without the access itself.
  Acc address(const Expr *e) {
    e = e->IgnoreParens();
    Acc a;
    if (const auto *s = dyn_cast<ArraySubscriptExpr>(e)) {
      add(a, address_or_value(s->getBase()));
      add(a, expr(s->getIdx()));
    } else if (const auto *m = dyn_cast<MemberExpr>(e)) {
      add(a, address_or_value(m->getBase()));
    } else if (const auto *u = dyn_cast<UnaryOperator>(e); u && u->getOpcode() == UO_Deref) {
      add(a, expr(u->getSubExpr()));
    } else if (!isa<DeclRefExpr>(e)) {
      add(a, expr(e));
    }
    return a;
  }
  // The base of an access: an array or struct lvalue (its address), or a pointer value.
  Acc address_or_value(const Expr *e) {
    e = e->IgnoreParenImpCasts();
    if (e->isLValue())
      return address(e);
    return expr(e);
  }

  // Statements. A statement's paths either fall through (cont) or have returned (ret);
  // what follows a statement runs on its falling-through paths only.
  struct Flow {
    Acc cont, ret;
    bool has_cont = true, has_ret = false;
  };
  static Flow plain(Acc a) {
    Flow f;
    f.cont = std::move(a);
    return f;
  }
  static Flow seq(const Flow &x, const Flow &y) {
    if (!x.has_cont)
      return x;
    Flow r;
    r.has_cont = y.has_cont;
    if (y.has_cont) {
      r.cont = x.cont;
      add(r.cont, y.cont);
    }
    Acc yret = x.cont;
    add(yret, y.ret);
    r.has_ret = x.has_ret || y.has_ret;
    r.ret = x.has_ret && y.has_ret ? either(x.ret, yret) : x.has_ret ? x.ret : yret;
    return r;
  }
  static Flow branch(const Acc &pre, const Flow &t, const Flow &e) {
    Flow r;
    r.has_cont = t.has_cont || e.has_cont;
    r.has_ret = t.has_ret || e.has_ret;
    Acc c = t.has_cont && e.has_cont ? either(t.cont, e.cont) : t.has_cont ? t.cont : e.cont;
    Acc x = t.has_ret && e.has_ret ? either(t.ret, e.ret) : t.has_ret ? t.ret : e.ret;
    if (t.has_cont != e.has_cont || t.has_ret != e.has_ret) // one side's paths end elsewhere
      c.branched = x.branched = true;
    r.cont = pre;
    add(r.cont, c);
    r.ret = pre;
    add(r.ret, x);
    return r;
  }
  // The cost of a whole body: all its paths, returned or not.
  static Acc total(const Flow &f) {
    if (f.has_cont && f.has_ret)
      return either(f.cont, f.ret);
    return f.has_ret ? f.ret : f.cont;
  }
  Acc stmt(const Stmt *s) { return total(flow(s)); }
  Flow flow(const Stmt *s) {
    if (failed_ || !s)
      return {};
    if (const auto *e = dyn_cast<Expr>(s))
      return plain(expr(e));
    if (isa<CompoundStmt>(s)) {
      Flow f;
      for (const Stmt *c : s->children())
        if (c)
          f = seq(f, flow(c));
      return f;
    }
    if (isa<NullStmt>(s))
      return {};
    if (const auto *d = dyn_cast<DeclStmt>(s)) {
      Acc a;
      for (const Decl *x : d->decls())
        if (const auto *v = dyn_cast<VarDecl>(x); v && v->hasInit() && !v->isStaticLocal()) {
          add(a, expr(v->getInit()));
          if (v->getType()->isRecordType() || v->getType()->isArrayType())
            add(a, op("store", words(v->getType())));
        }
      return plain(a);
    }
    if (const auto *r = dyn_cast<ReturnStmt>(s)) {
      Flow f;
      f.has_cont = false;
      f.has_ret = true;
      f.ret = r->getRetValue() ? expr(r->getRetValue()) : Acc{};
      return f;
    }
    if (const auto *i = dyn_cast<IfStmt>(s)) {
      Acc a = expr(i->getCond());
      add(a, op("branch"));
      return branch(a, flow(i->getThen()), i->getElse() ? flow(i->getElse()) : Flow{});
    }
    if (const auto *f = dyn_cast<ForStmt>(s))
      return plain(loop(f));
    error(s->getBeginLoc(), std::string("a ") + s->getStmtClassName() +
                                " (emitted code has none; its cost is not modelled)");
    return {};
  }

  // A loop with constant bounds: for (int32_t i = A; i < B; i += S), or with >, S < 0.
  Acc loop(const ForStmt *f) {
    auto constant = [&](const Expr *e, long long &v) {
      Expr::EvalResult r;
      if (!e || !e->EvaluateAsInt(r, *ctx_))
        return false;
      v = r.Val.getInt().getExtValue();
      return true;
    };
    long long from = 0, to = 0, step = 0;
    const VarDecl *iv = nullptr;
    if (const auto *d = dyn_cast_or_null<DeclStmt>(f->getInit()); d && d->isSingleDecl())
      if (const auto *v = dyn_cast<VarDecl>(d->getSingleDecl()); v && v->hasInit() && constant(v->getInit(), from))
        iv = v;
    const auto *cond = dyn_cast_or_null<BinaryOperator>(f->getCond() ? f->getCond()->IgnoreParenImpCasts() : nullptr);
    const auto *inc = dyn_cast_or_null<CompoundAssignOperator>(f->getInc() ? f->getInc()->IgnoreParens() : nullptr);
    auto is_iv = [&](const Expr *e) {
      const auto *r = dyn_cast<DeclRefExpr>(e->IgnoreParenImpCasts());
      return r && r->getDecl() == iv;
    };
    bool ok = iv && cond && inc && is_iv(cond->getLHS()) && constant(cond->getRHS(), to) && is_iv(inc->getLHS()) &&
              constant(inc->getRHS(), step) && step != 0;
    long long n = 0;
    if (ok && inc->getOpcode() == BO_AddAssign && step > 0 && cond->getOpcode() == BO_LT)
      n = to > from ? (to - from + step - 1) / step : 0;
    else if (ok && inc->getOpcode() == BO_AddAssign && step < 0 && cond->getOpcode() == BO_GT)
      n = from > to ? (from - to + (-step) - 1) / (-step) : 0;
    else
      ok = false;
    if (!ok)
      return error(f->getBeginLoc(), "a loop not in the form emitted code has, `for (int32_t i = A; i < B; i += S)` "
                                     "with constant A, B, S (so its trip count is not known here)");
    const Flow body = flow(f->getBody());
    if (body.has_ret)
      return error(f->getBeginLoc(), "a return inside a loop (the trip count is then not constant; not costed)");
    Acc per = body.cont;
    add(per, op("add"));     // the increment
    add(per, op("compare")); // the test
    add(per, op("branch"));
    Acc a;
    add(a, per, static_cast<double>(n));
    add(a, op("compare")); // the last test
    add(a, op("branch"));
    return a;
  }

  // Expressions.
  Acc children(const Expr *e) {
    Acc a;
    for (const Stmt *c : e->children())
      if (c)
        add(a, stmt(c));
    return a;
  }
  static const char *kind_of(BinaryOperatorKind k) {
    switch (k) {
    case BO_Add: return "add";
    case BO_Sub: return "sub";
    case BO_Mul: return "mul";
    case BO_Div:
    case BO_Rem: return "div";
    case BO_Shl:
    case BO_Shr: return "shift";
    case BO_LT:
    case BO_GT:
    case BO_LE:
    case BO_GE:
    case BO_EQ:
    case BO_NE: return "compare";
    case BO_And:
    case BO_Or:
    case BO_Xor: return "add";
    default: return nullptr;
    }
  }
  Acc runtime_call(const CallExpr *c, const std::string &name) {
    Acc a;
    for (const Expr *x : c->arguments())
      add(a, expr(x));
    a.calls[name] += 1;
    a.lo[name] += 1;
    a.hi[name] += 1;
    auto it = runtime_kinds().find(name);
    Counts kinds = it->second;
    // a re-pricing between equal exponents, or a shift by 0, moves no bits
    auto constant = [&](unsigned i, long long &v) {
      Expr::EvalResult r;
      if (i >= c->getNumArgs() || !c->getArg(i)->EvaluateAsInt(r, *ctx_))
        return false;
      v = r.Val.getInt().getExtValue();
      return true;
    };
    long long x = 0, y = 0;
    if ((name == "fx_rescale" && constant(1, x) && constant(2, y) && x == y) ||
        (name == "fx_scale64" && constant(1, x) && x == 0))
      kinds.erase("shift");
    // fx_min_at / fx_max_at (a, ea, b, eb, e): a shift to compare when ea != eb, one to bring
    // the winner to e when either operand is not at e already
    long long e = 0;
    if ((name == "fx_min_at" || name == "fx_max_at") && constant(1, x) && constant(3, y) && constant(4, e)) {
      const double n = (x != y ? 1 : 0) + (x != e || y != e ? 1 : 0);
      if (n == 0)
        kinds.erase("shift");
      else
        kinds["shift"] = n;
    }
    for (const auto &[k, v] : kinds)
      add(a, op(k, v));
    return a;
  }
  Acc expr(const Expr *e) {
    if (failed_ || !e)
      return {};
    e = e->IgnoreParens();
    if (e->isIntegerConstantExpr(*ctx_)) // INT32_C(-5), (3 * 4): folded by any C compiler
      return {};
    if (isa<IntegerLiteral>(e) || isa<FloatingLiteral>(e) || isa<CharacterLiteral>(e) || isa<StringLiteral>(e) ||
        isa<UnaryExprOrTypeTraitExpr>(e))
      return {};
    if (isa<DeclRefExpr>(e))
      return {}; // a register, or an lvalue whose access the enclosing cast or assignment counts
    if (const auto *ic = dyn_cast<ImplicitCastExpr>(e)) {
      if (ic->getCastKind() == CK_LValueToRValue) {
        const Expr *sub = ic->getSubExpr();
        Acc a = address(sub);
        if (memory(sub))
          add(a, op("load", words(sub->getType())));
        return a;
      }
      if (ic->getCastKind() == CK_ArrayToPointerDecay)
        return address(ic->getSubExpr());
      return expr(ic->getSubExpr());
    }
    if (const auto *cc = dyn_cast<CastExpr>(e))
      return expr(cc->getSubExpr());
    if (isa<ArraySubscriptExpr>(e) || isa<MemberExpr>(e))
      return address(e); // an lvalue in a context that does not read it (e.g. &a[i])
    if (const auto *u = dyn_cast<UnaryOperator>(e)) {
      const Expr *x = u->getSubExpr();
      switch (u->getOpcode()) {
      case UO_AddrOf: return address(x);
      case UO_Deref: return expr(x);
      case UO_Plus: return expr(x);
      case UO_Minus: {
        Acc a = expr(x);
        add(a, op("sub"));
        return a;
      }
      case UO_LNot:
      case UO_Not: {
        Acc a = expr(x);
        add(a, op(u->getOpcode() == UO_LNot ? "compare" : "add"));
        return a;
      }
      case UO_PreInc:
      case UO_PreDec:
      case UO_PostInc:
      case UO_PostDec: {
        Acc a = address(x);
        add(a, op("add"));
        if (memory(x)) {
          add(a, op("load"));
          add(a, op("store"));
        }
        return a;
      }
      default: return children(e);
      }
    }
    if (const auto *b = dyn_cast<BinaryOperator>(e)) {
      const BinaryOperatorKind k = b->getOpcode();
      if (k == BO_Assign || b->isCompoundAssignmentOp()) {
        const Expr *l = b->getLHS();
        Acc a = expr(b->getRHS());
        add(a, address(l));
        if (b->isCompoundAssignmentOp()) {
          if (const char *kind = kind_of(BinaryOperator::getOpForCompoundAssignment(k)))
            add(a, op(kind));
          if (memory(l))
            add(a, op("load", words(l->getType())));
        }
        if (memory(l))
          add(a, op("store", words(l->getType())));
        return a;
      }
      if (k == BO_LAnd || k == BO_LOr) { // the right operand runs on one outcome only
        Acc a = expr(b->getLHS());
        add(a, op("branch"));
        add(a, either(expr(b->getRHS()), Acc{}));
        return a;
      }
      if (k == BO_Comma) {
        Acc a = expr(b->getLHS());
        add(a, expr(b->getRHS()));
        return a;
      }
      Acc a = expr(b->getLHS());
      add(a, expr(b->getRHS()));
      if (const char *kind = kind_of(k))
        add(a, op(kind));
      return a;
    }
    if (const auto *c = dyn_cast<ConditionalOperator>(e)) {
      Acc a = expr(c->getCond());
      add(a, op("branch"));
      add(a, either(expr(c->getTrueExpr()), expr(c->getFalseExpr())));
      return a;
    }
    if (const auto *c = dyn_cast<CallExpr>(e)) {
      const FunctionDecl *fd = c->getDirectCallee();
      if (!fd)
        return error(e->getBeginLoc(), "a call through a pointer");
      const std::string name = fd->getNameAsString();
      if (runtime_kinds().count(name))
        return runtime_call(c, name);
      if (!defs_.count(name))
        return error(e->getBeginLoc(), "a call of '" + name + "', which none of the files defines");
      Acc a;
      for (const Expr *x : c->arguments())
        add(a, expr(x));
      add(a, op("call"));
      llvm::Expected<FunctionCost> callee = function(name);
      if (!callee) {
        const std::string m = llvm::toString(callee.takeError());
        if (!failed_) {
          failed_ = true;
          errmsg_ = m;
        }
        return {};
      }
      Acc b;
      b.ops = callee->ops;
      b.calls = callee->calls;
      b.lo = callee->calls_lo;
      b.hi = callee->calls_hi;
      b.wc = callee->cycles;
      b.bc = callee->cycles_best;
      b.branched = !callee->exact;
      add(a, b);
      return a;
    }
    if (const auto *il = dyn_cast<InitListExpr>(e)) {
      Acc a = children(e);
      add(a, op("store", il->getNumInits()));
      return a;
    }
    return error(e->getBeginLoc(), std::string("a ") + e->getStmtClassName() +
                                       " (emitted code has none; its cost is not modelled)");
  }
};

std::string fmt(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15)
    return std::to_string(static_cast<long long>(v));
  return llvm::formatv("{0:g}", v).str();
}
} // namespace

const std::map<std::string, Counts> &runtime_kinds() {
  // One call of each runtime function on the target: the operation the emitted code asks
  // for. A product's or quotient's shift to the result's price is part of the target's
  // fixed-point multiply and divide (the 64-bit product is taken at a position); a narrowing
  // and an fx::range check cost nothing in the flight build (the narrowing saturates only
  // in the checked build; the check is the identity without FX_CHECKED).
  static const std::map<std::string, Counts> k = {
      {"fx_narrow", {}},
      {"fx_scale64", {{"shift", 1}}},
      {"fx_floor_shr64", {{"shift", 1}}},
      {"fx_rescale", {{"shift", 1}}},
      {"fx_rescale_const", {{"mul", 1}}},
      {"fx_mul", {{"mul", 1}}},
      {"fx_sqr", {{"mul", 1}}},
      {"fx_mul_wide", {{"mul", 1}}},
      {"fx_div64", {{"div", 1}}},
      {"fx_div_long", {{"div", 1}}},
      {"fx_div", {{"div", 1}}},
      {"fx_div_wide", {{"div", 1}}},
      {"fx_abs", {{"compare", 1}, {"sub", 1}}},
      {"fx_min", {{"compare", 1}, {"branch", 1}}},
      {"fx_max", {{"compare", 1}, {"branch", 1}}},
      {"fx_add", {{"add", 1}}},
      {"fx_sub", {{"sub", 1}}},
      {"fx_add64", {{"add", 1}}},
      {"fx_align_at", {}},
      {"fx_add_at", {{"add", 1}, {"shift", 2}}},
      {"fx_sub_at", {{"sub", 1}, {"shift", 2}}},
      {"fx_neg", {{"sub", 1}}},
      {"fx_trunc_int", {{"shift", 1}}},
      {"fx_assume64", {}},
      {"fx_assume", {}},
      {"fx_cmp_at", {{"compare", 1}, {"shift", 1}}},
      {"fx_min_at", {{"compare", 1}, {"branch", 1}, {"shift", 2}}},
      {"fx_max_at", {{"compare", 1}, {"branch", 1}, {"shift", 2}}},
      {"fx_sqrt", {{"sqrt", 1}}},
      {"fx_sin", {{"sin", 1}}},
      {"fx_sincos", {{"sin", 1}, {"mul", 6}, {"add", 6}}},
      {"fx_cos", {{"cos", 1}}},
      {"fx_atan2", {{"atan2", 1}}},
      {"fx_asin", {{"asin", 1}}},
      {"fx_acos", {{"acos", 1}}},
      {"fx_exp", {{"exp", 1}}},
      {"fx_log", {{"log", 1}}},
      // double words (FX_WIDE) on a 32-bit target: counted as the word operations they take
      // (two words with a carry; a 64 x 64 product from four 32-bit products; a quotient
      // from two quotient digits, each a division estimate and a multiply-subtract)
      {"fx_wsat", {{"compare", 2}}},
      {"fx_wscale", {{"shift", 2}, {"compare", 2}}},
      {"fx_wnarrow", {{"shift", 2}, {"compare", 1}}},
      {"fx_wadd", {{"add", 2}, {"compare", 2}}},
      {"fx_wsub", {{"sub", 2}, {"compare", 2}}},
      {"fx_wneg", {{"sub", 2}}},
      {"fx_wabs", {{"compare", 1}, {"sub", 2}}},
      {"fx_wmul", {{"mul", 4}, {"add", 6}, {"shift", 2}, {"compare", 2}}},
      {"fx_wdiv", {{"div", 2}, {"mul", 4}, {"sub", 4}, {"shift", 2}, {"compare", 2}}},
      {"fx_wcmp_at", {{"compare", 2}, {"shift", 2}}},
      {"fx_wadd_at", {{"add", 4}, {"shift", 4}, {"compare", 2}}},
      {"fx_wsub_at", {{"sub", 4}, {"shift", 4}, {"compare", 2}}},
      {"fx_wmin_at", {{"compare", 4}, {"branch", 1}, {"shift", 4}}},
      {"fx_wmax_at", {{"compare", 4}, {"branch", 1}, {"shift", 4}}},
  };
  return k;
}

const FunctionCost *Result::find(const std::string &name) const {
  for (const FunctionCost &f : functions)
    if (f.name == name)
      return &f;
  return nullptr;
}

std::string check_calls(const FunctionCost &f, const unsigned long long *calls, const char *const *names, int n) {
  auto get = [](const Counts &c, const char *k) {
    auto it = c.find(k);
    return it == c.end() ? 0.0 : it->second;
  };
  for (int i = 0; i < n; ++i) {
    const double lo = get(f.calls_lo, names[i]), hi = get(f.calls_hi, names[i]), got = static_cast<double>(calls[i]);
    if (got < lo || got > hi)
      return std::string(names[i]) + " called " + std::to_string(calls[i]) + " times, fxscale cost says " +
             (lo == hi ? fmt(lo) : fmt(lo) + " to " + fmt(hi));
  }
  return {};
}

double cycles_of(const Counts &ops, const Counts &table, std::vector<std::string> *missing) {
  double c = 0;
  for (const auto &[k, n] : ops) {
    auto it = table.find(k);
    if (it != table.end())
      c += n * it->second;
    else if (missing && n > 0 && std::find(missing->begin(), missing->end(), k) == missing->end())
      missing->push_back(k);
  }
  return c;
}

llvm::Expected<Result> analyse(const std::vector<std::string> &files, const std::vector<std::string> &include_dirs,
                               const Counts &table) {
  std::vector<std::string> args = {"-xc", "-std=c99", "-w", "-resource-dir", FX_CLANG_RESOURCE_DIR};
  for (const std::string &d : include_dirs)
    args.push_back("-I" + d);
  namespace ct = clang::tooling;
  ct::FixedCompilationDatabase db(".", args);
  ct::ClangTool tool(db, files);
  llvm::IntrusiveRefCntPtr<DiagnosticOptions> opts(new DiagnosticOptions());
  TextDiagnosticPrinter printer(llvm::errs(), opts.get());
  tool.setDiagnosticConsumer(&printer);
  std::vector<std::unique_ptr<ASTUnit>> asts;
  const int rc = tool.buildASTs(asts);
  bool bad = rc != 0 || asts.size() != files.size();
  for (auto &ast : asts)
    bad = bad || ast->getDiagnostics().hasErrorOccurred();
  if (bad)
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "cost: the files do not parse as C99 (Clang's errors above); nothing was costed");
  // Every function the files define, by name (emitted units call each other's functions).
  std::map<std::string, std::pair<const FunctionDecl *, ASTContext *>> defs;
  std::vector<std::string> order;
  for (auto &ast : asts) {
    ASTContext &c = ast->getASTContext();
    const SourceManager &sm = c.getSourceManager();
    for (const Decl *d : c.getTranslationUnitDecl()->decls()) {
      const auto *f = dyn_cast<FunctionDecl>(d);
      if (!f || !f->doesThisDeclarationHaveABody() || !sm.isInMainFile(f->getLocation()))
        continue;
      const std::string name = f->getNameAsString();
      if (defs.count(name)) {
        const PresumedLoc pl = sm.getPresumedLoc(f->getLocation());
        return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                       std::string(pl.getFilename()) + ":" + std::to_string(pl.getLine()) +
                                           ": cost: a second definition of '" + name + "'");
      }
      defs[name] = {f, &c};
      order.push_back(name);
    }
  }
  // ClangTool names the files by absolute path; report them as the caller named them.
  std::map<std::string, std::string> given;
  for (const std::string &f : files)
    given[ct::getAbsolutePath(f)] = f;
  Coster coster(table, defs);
  Result r;
  for (const std::string &name : order) {
    llvm::Expected<FunctionCost> fc = coster.function(name);
    if (!fc)
      return fc.takeError();
    auto g = given.find(fc->file);
    if (g != given.end())
      fc->file = g->second;
    r.functions.push_back(*fc);
  }
  return r;
}

std::string text(const Result &r, const Counts &table, double clock_hz, const std::string &target_name) {
  std::ostringstream o;
  o << "machine time per call under target " << target_name << " (cycles: the most expensive path"
    << (clock_hz > 0 ? "; time at " + fmt(clock_hz) + " Hz" : std::string()) << ")\n";
  std::vector<std::string> kinds;
  for (const FunctionCost &f : r.functions)
    for (const auto &[k, v] : f.ops)
      if (v > 0 && std::find(kinds.begin(), kinds.end(), k) == kinds.end())
        kinds.push_back(k);
  std::sort(kinds.begin(), kinds.end());
  o << "function | cycles | best path |" << (clock_hz > 0 ? " time (ms) |" : "");
  for (const std::string &k : kinds)
    o << " " << k << " |";
  o << " location\n";
  std::vector<std::string> missing;
  for (const FunctionCost &f : r.functions) {
    cycles_of(f.ops, table, &missing);
    o << f.name << " | " << fmt(f.cycles) << " | " << (f.exact ? std::string("=") : fmt(f.cycles_best)) << " |";
    if (clock_hz > 0)
      o << " " << llvm::formatv("{0:f3}", 1e3 * f.cycles / clock_hz).str() << " |";
    for (const std::string &k : kinds) {
      auto it = f.ops.find(k);
      o << " " << fmt(it == f.ops.end() ? 0 : it->second) << " |";
    }
    o << " " << f.file << ":" << f.line << "\n";
  }
  if (!missing.empty()) {
    std::sort(missing.begin(), missing.end());
    o << "note: the target gives no cost for";
    for (const std::string &k : missing)
      o << " " << k;
    o << ": counted as 0 cycles\n";
  }
  return o.str();
}

std::string json(const Result &r, const Counts &table, double clock_hz, const std::string &target_name) {
  llvm::json::Array fns;
  auto obj = [](const Counts &c) {
    llvm::json::Object o;
    for (const auto &[k, v] : c)
      o[k] = v;
    return o;
  };
  for (const FunctionCost &f : r.functions) {
    llvm::json::Object o{{"name", f.name},         {"file", f.file},
                         {"line", f.line},         {"cycles", f.cycles},
                         {"cycles_best", f.cycles_best}, {"exact", f.exact},
                         {"ops", obj(f.ops)},      {"calls", obj(f.calls)},
                         {"calls_lo", obj(f.calls_lo)}, {"calls_hi", obj(f.calls_hi)}};
    if (clock_hz > 0)
      o["seconds"] = f.cycles / clock_hz;
    fns.push_back(std::move(o));
  }
  llvm::json::Object top{{"tool", "fxscale"},
                         {"version", FX_VERSION},
                         {"target", target_name},
                         {"cycles_per_op", obj(table)},
                         {"functions", std::move(fns)}};
  if (clock_hz > 0)
    top["clock_hz"] = clock_hz;
  std::string s;
  llvm::raw_string_ostream os(s);
  os << llvm::formatv("{0:2}", llvm::json::Value(std::move(top))) << "\n";
  return os.str();
}

} // namespace fx::cost
