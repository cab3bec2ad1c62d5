// LowerStmt.cpp: statements (frontend).
//
// Compound assignments and ++/-- become Assign of the arithmetic (the operation keeps the
// operator's location, so findings point at `+=`). A for loop must have the form
//   for (int i = A; i OP B; ++i / --i / i += C / i -= C)   with A, B, C constant,
// OP one of < <= > >= != (the left side may be `i + c` or `i - c`), and a body that does
// not assign i: it lowers to a For with a constant trip count. while, do, switch, break,
// continue and goto are fx-unsupported.
#include "frontend/Lowerer.h"
#include <algorithm>

namespace fx::frontend {
using namespace clang;

void Lowerer::assign(const Expr *lhs, const ir::Expr *value, SourceLocation l,
                     std::vector<const ir::Stmt *> &out) {
  ir::Stmt *s = m_.new_stmt(ir::Stmt::Assign, loc(l));
  s->lhs = place(lhs);
  if (s->lhs.type->kind != ir::Type::ScalarT)
    unsupported(l, "assigning a whole array or struct");
  if (s->lhs.root->is_const || (s->lhs.root->kind == ir::Var::Global))
    unsupported(l, "assigning to a constant");
  if (s->lhs.path.empty())
    for (const auto &[vd, v] : vars_)
      if (v == s->lhs.root && loop_vars_.count(vd))
        unsupported(l, "assigning the induction variable of a loop");
  if (s->lhs.type->scalar == ir::Scalar::Real)
    value = as_real(value);
  s->value = value;
  out.push_back(s);
}

namespace {
// `i`, `i + c` or `i - c` on the left of a loop condition: the variable and the offset.
const VarDecl *loop_lhs(const Expr *e, const Lowerer &lw, int64_t &offset) {
  (void)lw;
  e = e->IgnoreParenImpCasts();
  offset = 0;
  if (const auto *bo = dyn_cast<BinaryOperator>(e)) {
    if (bo->getOpcode() != BO_Add && bo->getOpcode() != BO_Sub)
      return nullptr;
    Expr::EvalResult r;
    const Expr *rhs = bo->getRHS();
    if (!rhs->EvaluateAsInt(r, lw.ctx_))
      return nullptr;
    offset = r.Val.getInt().getSExtValue() * (bo->getOpcode() == BO_Add ? 1 : -1);
    e = bo->getLHS()->IgnoreParenImpCasts();
  }
  if (const auto *dr = dyn_cast<DeclRefExpr>(e))
    return dyn_cast<VarDecl>(dr->getDecl());
  return nullptr;
}
} // namespace

void Lowerer::for_stmt(const ForStmt *fs, std::vector<const ir::Stmt *> &out) {
  const auto bad = [&](const char *why) {
    unsupported(fs->getForLoc(), std::string("a for loop whose ") + why +
                                     " (constant trip counts only: for (int i = A; i < B; ++i))");
  };
  const auto *ds = dyn_cast_or_null<DeclStmt>(fs->getInit());
  if (!ds || !ds->isSingleDecl())
    bad("init is not a single `int i = A`");
  const auto *vd = dyn_cast<VarDecl>(ds->getSingleDecl());
  Expr::EvalResult r;
  if (!vd || !vd->getType()->isIntegerType() || !vd->getInit() ||
      !vd->getInit()->EvaluateAsInt(r, ctx_))
    bad("init is not a constant integer");
  const int64_t from = r.Val.getInt().getSExtValue();
  // Step.
  int64_t step = 0;
  const Expr *inc = fs->getInc() ? fs->getInc()->IgnoreParenImpCasts() : nullptr;
  const Expr *inc_var = nullptr;
  if (const auto *uo = dyn_cast_or_null<UnaryOperator>(inc)) {
    if (uo->isIncrementOp())
      step = 1;
    else if (uo->isDecrementOp())
      step = -1;
    inc_var = uo->getSubExpr();
  } else if (const auto *ca = dyn_cast_or_null<CompoundAssignOperator>(inc)) {
    Expr::EvalResult c;
    if (ca->getRHS()->EvaluateAsInt(c, ctx_)) {
      const int64_t v = c.Val.getInt().getSExtValue();
      step = ca->getOpcode() == BO_AddAssign ? v : ca->getOpcode() == BO_SubAssign ? -v : 0;
    }
    inc_var = ca->getLHS();
  }
  const auto *inc_dr = inc_var ? dyn_cast<DeclRefExpr>(inc_var->IgnoreParenImpCasts()) : nullptr;
  if (step == 0 || !inc_dr || inc_dr->getDecl() != vd)
    bad("increment is not ++i, --i, i += C or i -= C");
  // Bound.
  const auto *cond = dyn_cast_or_null<BinaryOperator>(fs->getCond() ? fs->getCond()->IgnoreParenImpCasts() : nullptr);
  int64_t offset = 0;
  if (!cond || loop_lhs(cond->getLHS(), *this, offset) != vd)
    bad("condition is not `i OP B`");
  Expr::EvalResult b;
  if (!cond->getRHS()->EvaluateAsInt(b, ctx_))
    bad("bound is not a constant");
  const int64_t bound = b.Val.getInt().getSExtValue() - offset;
  int64_t to = 0;
  switch (cond->getOpcode()) {
  case BO_LT: to = bound; break;
  case BO_LE: to = bound + 1; break;
  case BO_GT: to = bound; break;
  case BO_GE: to = bound - 1; break;
  case BO_NE: to = bound; break;
  default: bad("comparison is not < <= > >= !=");
  }
  if ((step > 0) != (cond->getOpcode() == BO_LT || cond->getOpcode() == BO_LE ||
                     cond->getOpcode() == BO_NE))
    bad("direction does not match its step");
  if (cond->getOpcode() == BO_NE && (to - from) % step != 0)
    bad("`!=` bound is not reached by its step");
  const int64_t trips = step > 0 ? (to > from ? (to - from + step - 1) / step : 0)
                                 : (from > to ? (from - to - step - 1) / -step : 0);
  if (trips > 1000000)
    bad("trip count exceeds 10^6");
  {
    // The counter's values, its last increment included, must fit its type and the emitted
    // int32_t: `i += C` past INT_MAX is undefined in C++ and would never end in C.
    const int64_t last = from + trips * step;
    const unsigned bits = std::min<unsigned>(32, static_cast<unsigned>(ctx_.getTypeSize(vd->getType())));
    const bool is_signed = vd->getType()->isSignedIntegerType();
    const int64_t lo = is_signed ? -(int64_t(1) << (bits - 1)) : 0;
    const int64_t hi = is_signed ? (int64_t(1) << (bits - 1)) - 1 : std::min<int64_t>((int64_t(1) << bits) - 1, INT32_MAX);
    for (int64_t v : {from, last})
      if (v < lo || v > hi)
        unsupported(fs->getForLoc(), "a for loop whose counter leaves its type's range (its last increment makes it " +
                                         std::to_string(v) + ", beyond [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                         "])");
  }

  ir::Var *v = m_.new_var();
  v->kind = ir::Var::Local;
  v->owner = cur_;
  v->name = vd->getName().str();
  v->type = m_.scalar(ir::Scalar::Int);
  v->loc = loc(vd->getLocation());
  {
    // a loop counter's range is its loop's: FX_RANGE and FX_PRICE on it are not read, and
    // FX_WIDE on it (an integer) is checked with every other FX_WIDE
    const ir::Annot a = read_annot(vd);
    if (a.has_range || a.has_price)
      diags_.add(FindingId::Annotation, a.has_range ? a.range_loc : a.price_loc,
                 "an annotation on the loop counter '" + v->name + "' is not read: its range is the loop's");
    v->annot.wide = a.wide;
    v->annot.wide_loc = a.wide_loc;
  }
  vars_[vd] = v;
  loop_vars_.insert(vd);
  ir::Stmt *s = m_.new_stmt(ir::Stmt::For, loc(fs->getForLoc()));
  s->var = v;
  s->from = from;
  s->to = to;
  s->step = step;
  stmt(fs->getBody(), s->body);
  loop_vars_.erase(vd);
  out.push_back(s);
}

void Lowerer::stmt(const Stmt *st, std::vector<const ir::Stmt *> &out) {
  if (!st || isa<NullStmt>(st))
    return;
  if (const auto *cs = dyn_cast<CompoundStmt>(st)) {
    for (const Stmt *c : cs->body()) {
      if (const auto *inner = dyn_cast<CompoundStmt>(c)) {
        // a scope of its own, kept as a block: the emitted C scopes its locals as C++ does
        // (flattened, a local shadowing an outer one was declared twice in one C scope)
        ir::Stmt *b = m_.new_stmt(ir::Stmt::Block, loc(inner->getLBracLoc()));
        stmt(inner, b->body);
        out.push_back(b);
        continue;
      }
      stmt(c, out);
    }
    return;
  }
  if (const auto *ds = dyn_cast<DeclStmt>(st)) {
    for (const Decl *d : ds->decls()) {
      const auto *vd = dyn_cast<VarDecl>(d);
      if (!vd)
        continue; // a local type or using-declaration: nothing to run
      if (vd->isStaticLocal())
        unsupported(vd->getLocation(), "a static local variable");
      ir::Var *v = m_.new_var();
      v->kind = ir::Var::Local;
      v->owner = cur_;
      v->name = vd->getName().str();
      v->type = lower_type(vd->getType(), vd->getLocation());
      v->is_const = vd->getType().isConstQualified();
      v->annot = read_annot(vd);
      v->loc = loc(vd->getLocation());
      if (vd->getType()->isReferenceType())
        unsupported(vd->getLocation(), "a local reference");
      if (v->type->kind == ir::Type::ArrayT && v->is_const && vd->getInit()) {
        // `const double h[5] = {...}` (FIR taps): a constant table, as a global one is
        if (const APValue *cv = vd->evaluateValue()) {
          std::vector<double> cells;
          flatten_value(*cv, v->type, cells);
          bool ok = static_cast<int64_t>(cells.size()) == v->type->cells();
          for (double c : cells)
            ok = ok && std::isfinite(c);
          if (ok) {
            v->kind = ir::Var::Global;
            v->owner = nullptr;
            v->name = cur_->name + "_" + vd->getName().str();
            v->init = cells;
            m_.globals.push_back(v);
            vars_[vd] = v;
            continue;
          }
        }
      }
      ir::Stmt *s = m_.new_stmt(ir::Stmt::Decl, loc(vd->getLocation()));
      s->var = v;
      const Expr *init = vd->getInit();
      if (const auto *cce = dyn_cast_or_null<CXXConstructExpr>(init))
        if (cce->getNumArgs() == 0 && cce->getConstructor()->isTrivial())
          init = nullptr; // `VsParams dx;`: default construction of a plain struct
      if (init) {
        if (v->type->kind != ir::Type::ScalarT)
          unsupported(vd->getLocation(), "an initialised local array or struct");
        const ir::Expr *val = expr(init);
        s->value = v->type->scalar == ir::Scalar::Real ? as_real(val) : val;
      }
      vars_[vd] = v;
      out.push_back(s);
    }
    return;
  }
  if (const auto *fs = dyn_cast<ForStmt>(st))
    return for_stmt(fs, out);
  if (const auto *is = dyn_cast<IfStmt>(st)) {
    if (is->getInit() || is->getConditionVariable() || is->isConstexpr())
      unsupported(is->getIfLoc(), "an if with an init-statement, declaration or constexpr");
    ir::Stmt *s = m_.new_stmt(ir::Stmt::If, loc(is->getIfLoc()));
    s->cond = expr(is->getCond());
    stmt(is->getThen(), s->body);
    stmt(is->getElse(), s->other);
    out.push_back(s);
    return;
  }
  if (const auto *rs = dyn_cast<ReturnStmt>(st)) {
    ir::Stmt *s = m_.new_stmt(ir::Stmt::Return, loc(rs->getReturnLoc()));
    if (rs->getRetValue()) {
      const ir::Expr *v = expr(rs->getRetValue());
      s->value = cur_->ret && cur_->ret->scalar == ir::Scalar::Real ? as_real(v) : v;
    }
    out.push_back(s);
    return;
  }
  if (const auto *e = dyn_cast<Expr>(st)) {
    const Expr *x = e->IgnoreParens();
    if (const auto *ew = dyn_cast<ExprWithCleanups>(x))
      x = ew->getSubExpr()->IgnoreParens();
    if (const auto *ca = dyn_cast<CompoundAssignOperator>(x)) {
      ir::Op op;
      switch (ca->getOpcode()) {
      case BO_AddAssign: op = ir::Op::Add; break;
      case BO_SubAssign:
        if (ca->getComputationResultType().getCanonicalType()->isUnsignedIntegerType())
          unsupported(ca->getOperatorLoc(),
                      "unsigned subtraction or negation (it wraps modulo 2^N in C++; the emitted C computes in signed words)",
                      "compute in int");
        op = ir::Op::Sub;
        break;
      case BO_MulAssign: op = ir::Op::Mul; break;
      case BO_DivAssign: op = ir::Op::Div; break;
      default: unsupported(ca->getOperatorLoc(), "the operator '" + ca->getOpcodeStr().str() + "'");
      }
      const ir::Place p = place(ca->getLHS());
      ir::Expr *ld = m_.new_expr(ir::Op::Load, p.type->kind == ir::Type::ScalarT ? p.type->scalar : ir::Scalar::Real,
                                 loc(ca->getLHS()->getExprLoc()));
      ld->place = p;
      const ir::Expr *rhs = expr(ca->getRHS());
      // C++ computes `m op= x` in the operands' common type, then converts to m's: an int
      // with a real operand (m *= 2.5) is m = (int)(m * 2.5), a real product truncated
      if (ld->type == ir::Scalar::Int && ca->getComputationResultType()->isRealFloatingType()) {
        ir::Expr *bin = m_.new_expr(op, ir::Scalar::Real, loc(ca->getOperatorLoc()));
        bin->args = {as_real(ld), as_real(rhs)};
        ir::Expr *trunc = m_.new_expr(ir::Op::ToInt, ir::Scalar::Int, loc(ca->getOperatorLoc()));
        trunc->args = {bin};
        return assign(ca->getLHS(), trunc, ca->getOperatorLoc(), out);
      }
      ir::Expr *bin = m_.new_expr(op, ld->type, loc(ca->getOperatorLoc()));
      bin->args = {ld, ld->type == ir::Scalar::Real ? as_real(rhs) : rhs};
      return assign(ca->getLHS(), bin, ca->getOperatorLoc(), out);
    }
    if (const auto *bo = dyn_cast<BinaryOperator>(x)) {
      if (bo->getOpcode() == BO_Assign)
        return assign(bo->getLHS(), expr(bo->getRHS()), bo->getOperatorLoc(), out);
    }
    if (const auto *uo = dyn_cast<UnaryOperator>(x)) {
      if (uo->isIncrementDecrementOp()) {
        const ir::Place p = place(uo->getSubExpr());
        ir::Expr *ld = m_.new_expr(ir::Op::Load, p.type->scalar, loc(uo->getExprLoc()));
        ld->place = p;
        ir::Expr *one = m_.new_expr(ir::Op::Const, p.type->scalar, loc(uo->getOperatorLoc()));
        one->value = 1;
        ir::Expr *bin = m_.new_expr(uo->isIncrementOp() ? ir::Op::Add : ir::Op::Sub, p.type->scalar,
                                    loc(uo->getOperatorLoc()));
        bin->args = {ld, one};
        return assign(uo->getSubExpr(), bin, uo->getOperatorLoc(), out);
      }
    }
    if (const auto *oc = dyn_cast<CXXOperatorCallExpr>(x)) {
      // `a = b` for a plain struct: the implicit trivial copy assignment.
      const auto *md = dyn_cast_or_null<CXXMethodDecl>(oc->getDirectCallee());
      if (oc->getOperator() == OO_Equal && md && md->isTrivial() && oc->getNumArgs() == 2) {
        ir::Stmt *s = m_.new_stmt(ir::Stmt::Copy, loc(oc->getOperatorLoc()));
        s->lhs = place(oc->getArg(0));
        const Expr *src = oc->getArg(1)->IgnoreParenImpCasts();
        s->src = place(src);
        if (s->lhs.root->is_const)
          unsupported(oc->getOperatorLoc(), "assigning to a constant");
        out.push_back(s);
        return;
      }
    }
    if (const auto *ce = dyn_cast<CallExpr>(x)) {
      if (is_fx_assume(ce->getDirectCallee())) {
        relation(ce, out);
        return;
      }
      ir::Stmt *s = m_.new_stmt(ir::Stmt::CallStmt, loc(ce->getExprLoc()));
      s->value = call(ce);
      out.push_back(s);
      return;
    }
    if (const auto *cast = dyn_cast<CStyleCastExpr>(x))
      if (cast->getType()->isVoidType())
        return; // (void)x: nothing to run
    unsupported(x->getExprLoc(), "the statement " + source_text(x) + " (" + x->getStmtClassName() + ")");
  }
  // In the words of the language, with the fix the subset offers.
  struct Named {
    Stmt::StmtClass cls;
    const char *what, *fix;
  };
  static const Named kNamed[] = {
      {Stmt::WhileStmtClass, "a while loop", "a for loop with a constant trip count and an early if"},
      {Stmt::DoStmtClass, "a do-while loop", "a for loop with a constant trip count and an early if"},
      {Stmt::BreakStmtClass, "break", "a flag tested by the loop's remaining iterations"},
      {Stmt::ContinueStmtClass, "continue", "an if around the rest of the loop's body"},
      {Stmt::SwitchStmtClass, "a switch statement", "if/else"},
      {Stmt::GotoStmtClass, "goto", "structured if/else and loops"},
      {Stmt::CXXTryStmtClass, "try/catch", ""},
      {Stmt::CXXForRangeStmtClass, "a range-based for loop", "a for loop over the array's indices"},
  };
  for (const Named &n : kNamed)
    if (st->getStmtClass() == n.cls)
      unsupported(st->getBeginLoc(), std::string(n.what) + " (" + st->getStmtClassName() + ")", n.fix);
  unsupported(st->getBeginLoc(), std::string("the statement '") + st->getStmtClassName() + "'");
}

} // namespace fx::frontend
