// LowerExpr.cpp: expressions and places (frontend).
//
// Constant subexpressions are folded by Clang's evaluator (so constexpr configuration
// becomes IR constants); reads become Load of a place; sin/cos/sqrt/fabs/fmin/fmax and
// std::min/max become intrinsics; fx::range(e, lo, hi) becomes Assume; other calls must
// name a function with a body in the analysed files.
#include "frontend/Lowerer.h"

#include <clang/Lex/Lexer.h>

#include <clang/AST/Attr.h>
#include <clang/AST/ExprCXX.h>

#include <cmath>

namespace fx::frontend {
using namespace clang;

namespace {
ir::Op intrinsic(const FunctionDecl *fd, unsigned nargs) {
  const std::string q = fd->getQualifiedNameAsString();
  std::string n = fd->getName().str();
  const bool in_std = q == n || q == "std::" + n || q == "__builtin_" + n;
  if (n.rfind("__builtin_", 0) == 0)
    n = n.substr(10);
  if (!in_std && q.rfind("__builtin_", 0) != 0)
    return ir::Op::Const;
  // the math functions of Ops.def, in their double, float and long double forms
  for (int i = 0; i < ir::kOpCount; ++i) {
    const ir::OpInfo &oi = ir::op_info(static_cast<ir::Op>(i));
    const std::string src = oi.source;
    if (oi.kind == ir::OpKind::Math && oi.arity == static_cast<int>(nargs) &&
        (n == src || n == src + "f" || n == src + "l"))
      return static_cast<ir::Op>(i);
  }
  // and the C++ forms of three of them
  if (nargs == 1 && n == "abs") return ir::Op::Fabs;
  if (nargs == 2 && n == "min") return ir::Op::Min;
  if (nargs == 2 && n == "max") return ir::Op::Max;
  return ir::Op::Const; // not an intrinsic
}

bool is_fx_range(const FunctionDecl *fd) { return fd->getQualifiedNameAsString() == "fx::range"; }
} // namespace

bool is_fx_assume(const FunctionDecl *fd) { return fd && fd->getQualifiedNameAsString() == "fx::assume"; }

void Lowerer::relation(const CallExpr *ce, std::vector<const ir::Stmt *> &out) {
  const ir::SrcLoc l = loc(ce->getExprLoc());
  if (ce->getNumArgs() != 1) {
    diags_.add(FindingId::Annotation, l, "fx::assume takes one relation");
    return;
  }
  const Expr *arg = ce->getArg(0)->IgnoreParens();
  const ir::Expr *rel = expr(arg);
  const ir::Expr *bad = rel->type == ir::Scalar::Bool ? ir::non_relation(rel) : rel;
  if (rel->op == ir::Op::Const) {
    diags_.add(FindingId::Annotation, loc(arg->getExprLoc()),
               "fx::assume of " + source_text(arg) + ", a constant: " +
                   (rel->value != 0 ? std::string("it relates no values (remove it)")
                                    : std::string("it is always false, so no values satisfy it")));
    return;
  }
  if (bad) {
    diags_
        .add(FindingId::Annotation, bad == rel ? loc(arg->getExprLoc()) : bad->loc,
             "fx::assume takes comparisons (<, <=, >, >=) of polynomials (+, -, *) in the values in scope, "
             "joined by &&; " +
                 source_text(arg) + " is not one")
        .fix = "state the relation as, e.g., fx::assume(x * x + y * y <= 1.0)";
    return;
  }
  // a constant that is not finite (1e308 * 10 folds to inf) makes the comparison trivially
  // true or false in C++, and Z3's reals have no infinity: an error, not a verdict
  const ir::Expr *inf = nullptr;
  std::vector<const ir::Expr *> todo{rel};
  while (!todo.empty() && !inf) {
    const ir::Expr *e = todo.back();
    todo.pop_back();
    if (e->op == ir::Op::Const && !std::isfinite(e->value))
      inf = e;
    for (const ir::Expr *a : e->args)
      todo.push_back(a);
  }
  if (inf) {
    diags_.add(FindingId::Annotation, inf->loc,
               "fx::assume of " + source_text(arg) + ": a constant in it is not finite (" + ir::shortest(inf->value) +
                   ")")
        .fix = "state the bound as a finite number";
    return;
  }
  ir::Stmt *s = m_.new_stmt(ir::Stmt::Relate, l);
  s->relation = rel;
  out.push_back(s);
}

const ir::Expr *Lowerer::as_real(const ir::Expr *e) {
  if (e->type == ir::Scalar::Real)
    return e;
  ir::Expr *c = m_.new_expr(ir::Op::ToReal, ir::Scalar::Real, e->loc);
  c->args = {e};
  return c;
}

ir::Place Lowerer::place(const Expr *e) {
  e = e->IgnoreParens();
  if (const auto *ic = dyn_cast<ImplicitCastExpr>(e))
    if (ic->getCastKind() == CK_NoOp || ic->getCastKind() == CK_ArrayToPointerDecay ||
        ic->getCastKind() == CK_UncheckedDerivedToBase)
      return place(ic->getSubExpr());
  if (const auto *dr = dyn_cast<DeclRefExpr>(e)) {
    const auto *vd = dyn_cast<VarDecl>(dr->getDecl());
    if (!vd)
      unsupported(dr->getLocation(), "a reference to '" + dr->getDecl()->getNameAsString() + "'");
    ir::Place p;
    auto it = vars_.find(vd);
    if (it != vars_.end())
      p.root = it->second;
    else if (vd->hasGlobalStorage() && !vd->isStaticLocal())
      p.root = global_for(vd, dr->getLocation());
    else
      unsupported(dr->getLocation(), "the variable '" + vd->getNameAsString() + "'");
    p.type = p.root->type;
    return p;
  }
  if (const auto *me = dyn_cast<MemberExpr>(e)) {
    if (me->isArrow())
      unsupported(me->getOperatorLoc().isValid() ? me->getOperatorLoc() : me->getMemberLoc(),
                  me->isImplicitAccess() ? "a member read through the implicit 'this' pointer" : "'->' (a pointer)");
    ir::Place p = place(me->getBase());
    const auto *fd = dyn_cast<FieldDecl>(me->getMemberDecl());
    if (!fd || p.type->kind != ir::Type::StructT)
      unsupported(me->getMemberLoc(), "the member '" + me->getMemberDecl()->getNameAsString() + "'");
    ir::PathStep st;
    st.field = static_cast<int>(fd->getFieldIndex());
    p.path.push_back(st);
    p.type = p.type->st->fields[st.field].type;
    return p;
  }
  if (const auto *as = dyn_cast<ArraySubscriptExpr>(e)) {
    ir::Place p = place(as->getBase());
    if (p.type->kind != ir::Type::ArrayT)
      unsupported(as->getExprLoc(), "indexing something that is not a fixed-size array");
    ir::PathStep st;
    st.index = expr(as->getIdx());
    if (st.index->type == ir::Scalar::Real)
      unsupported(as->getIdx()->getExprLoc(), "a floating-point array index");
    p.path.push_back(st);
    p.type = p.type->elem;
    return p;
  }
  // A call whose result is a reference (std::min, std::max, std::clamp, a helper returning
  // a reference): say which, and what the subset has instead.
  if (const auto *ce = dyn_cast<CallExpr>(e))
    if (const FunctionDecl *fd = ce->getDirectCallee()) {
      const std::string name = fd->getQualifiedNameAsString();
      const std::string value_form = name == "std::min" ? "fmin" : "fmax";
      if (name == "std::min" || name == "std::max" || name == "std::clamp")
        unsupported(e->getExprLoc(), "'" + name + "' (it returns a reference)",
                    name == "std::clamp" ? "write fmin(fmax(x, lo), hi)"
                                         : "use " + value_form + " (std::" + value_form + ")");
      unsupported(e->getExprLoc(), "a call of '" + name + "', which returns a reference",
                  "return the value instead");
    }
  unsupported(e->getExprLoc(), "the place " + source_text(e) + " (" + e->getStmtClassName() + ")");
}

const ir::Expr *Lowerer::call(const CallExpr *ce) {
  const FunctionDecl *fd = ce->getDirectCallee();
  if (!fd || isa<CXXMemberCallExpr>(ce) || isa<CXXOperatorCallExpr>(ce))
    unsupported(ce->getExprLoc(), "an indirect, member or operator call");
  const ir::SrcLoc l = loc(ce->getExprLoc());
  auto arg_value = [&](const Expr *a) -> const ir::Expr * {
    a = a->IgnoreParens();
    if (const auto *mt = dyn_cast<MaterializeTemporaryExpr>(a))
      return expr(mt->getSubExpr());
    if (a->isGLValue()) {
      ir::Expr *ld = m_.new_expr(ir::Op::Load, scalar_of(a->getType()), loc(a->getExprLoc()));
      ld->place = place(a);
      if (ld->place.type->kind != ir::Type::ScalarT)
        unsupported(a->getExprLoc(), "a non-scalar argument to a math function");
      return ld;
    }
    return expr(a);
  };
  if (is_fx_assume(fd)) {
    diags_.add(FindingId::Annotation, l, "fx::assume is a statement, not a value: it states a relation where it stands");
    return m_.new_expr(ir::Op::Const, ir::Scalar::Int, l);
  }
  if (is_fx_range(fd)) {
    if (ce->getNumArgs() != 3)
      unsupported(ce->getExprLoc(), "fx::range with other than 3 arguments");
    auto lo = eval_const(ce->getArg(1)), hi = eval_const(ce->getArg(2));
    ir::Expr *a = m_.new_expr(ir::Op::Assume, ir::Scalar::Real, l);
    a->args = {as_real(arg_value(ce->getArg(0)))};
    if (!lo || !hi || !std::isfinite(*lo) || !std::isfinite(*hi) || *lo > *hi) {
      diags_.add(FindingId::Annotation, l,
                 !lo || !hi ? "fx::range bounds must be constant expressions"
                            : "fx::range bounds must be finite with lo <= hi");
      return a->args[0];
    }
    a->lo = *lo;
    a->hi = *hi;
    return a;
  }
  const ir::Op op = intrinsic(fd, ce->getNumArgs());
  if (op != ir::Op::Const) {
    ir::Expr *x = m_.new_expr(op, ir::Scalar::Real, l);
    for (const Expr *a : ce->arguments())
      x->args.push_back(as_real(arg_value(a)));
    return x;
  }
  if (fd->getBuiltinID() != 0 || sm_.isInSystemHeader(fd->getLocation()))
    unsupported(ce->getExprLoc(), "the library function '" + fd->getQualifiedNameAsString() + "'");
  ir::Function *f = function_for(fd);
  if (const FunctionDecl *def = fd->getDefinition())
    lower_body(def, f);
  ir::Expr *x = m_.new_expr(ir::Op::Call, f->ret ? f->ret->scalar : ir::Scalar::Int, l);
  x->callee = f;
  for (unsigned i = 0; i < ce->getNumArgs() && i < f->params.size(); ++i) {
    const Expr *a = ce->getArg(i);
    if (f->params[i]->is_ref) {
      const Expr *b = a->IgnoreParens();
      if (isa<MaterializeTemporaryExpr>(b))
        unsupported(a->getExprLoc(), "binding a temporary to a reference parameter");
      x->ref_args.push_back(place(b));
    } else {
      x->args.push_back(expr(a));
    }
  }
  s_.calls.push_back({x, f});
  return x;
}

std::string Lowerer::source_text(const Stmt *e) const {
  const CharSourceRange r = CharSourceRange::getTokenRange(e->getSourceRange());
  std::string t = Lexer::getSourceText(r, sm_, ctx_.getLangOpts()).str();
  for (char &c : t)
    if (c == '\n' || c == '\t')
      c = ' ';
  if (t.size() > 60)
    t = t.substr(0, 57) + "...";
  return t.empty() ? std::string("here") : "`" + t + "`";
}

// An lvalue operand of an lvalue conditional, read as a value of scalar type `t`.
const ir::Expr *Lowerer::rvalue_of(const Expr *e, ir::Scalar t) {
  e = e->IgnoreParens();
  if (const auto *co = dyn_cast<ConditionalOperator>(e)) {
    ir::Expr *x = m_.new_expr(ir::Op::Select, t, loc(co->getQuestionLoc()));
    x->args = {expr(co->getCond()), rvalue_of(co->getTrueExpr(), t), rvalue_of(co->getFalseExpr(), t)};
    return x;
  }
  ir::Expr *x = m_.new_expr(ir::Op::Load, t, loc(e->getExprLoc()));
  x->place = place(e);
  if (x->place.type->kind != ir::Type::ScalarT)
    unsupported(e->getExprLoc(), "copying a whole array or struct");
  return x;
}

const ir::Expr *Lowerer::expr(const Expr *e) {
  e = e->IgnoreParens();
  // Every later stage walks expressions recursively, and the emitted C nests each operation
  // in a call: an expression nested deeper than this is a statement list's job.
  struct Depth {
    int &d;
    explicit Depth(int &x) : d(++x) {}
    ~Depth() { --d; }
  } depth(expr_depth_);
  if (expr_depth_ > kMaxExprDepth)
    unsupported(e->getExprLoc(), "an expression nested more than " + std::to_string(kMaxExprDepth) + " levels deep",
                "split the long sum or product into statements");
  // A long double value (a cast, an L literal, arithmetic on them) would silently become one
  // word like a double: an error, as a declaration of that type is (lower_type).
  if (e->getType().getCanonicalType()->isSpecificBuiltinType(BuiltinType::LongDouble))
    unsupported(e->getExprLoc(), "'long double' arithmetic (a double word is FX_WIDE on a double)",
                "use double, with FX_WIDE where one word cannot hold the value");
  const ir::SrcLoc l = loc(e->getExprLoc());
  if (e->getType()->isArithmeticType() && !isa<CallExpr>(e))
    if (auto c = eval_const(e)) {
      // a named constant is folded into its uses: FX_WIDE on it would not be kept
      if (const auto *dr = dyn_cast<DeclRefExpr>(e->IgnoreParenImpCasts()))
        if (const auto *vd = dyn_cast<VarDecl>(dr->getDecl()))
          for (const AnnotateAttr *at : vd->specific_attrs<AnnotateAttr>())
            if (at->getAnnotation() == "fx.wide" && wide_consts_.insert(vd).second)
              diags_.add(FindingId::Annotation, loc(at->getLocation()),
                         "FX_WIDE on '" + vd->getName().str() + "', a constant: constants are folded into the "
                         "expressions that use them; a double word holds a value computed at run time")
                  .fix = "remove FX_WIDE here (an expression or variable it feeds can be held in a double word)";
      ir::Expr *x = m_.new_expr(ir::Op::Const, scalar_of(e->getType()), l);
      x->value = *c;
      return x;
    }
  // Unsigned subtraction and negation wrap modulo 2^N in C++ (constants, above, are folded
  // with C++'s semantics); the emitted C computes in signed words, so `n - 5u` would be -5
  // there and 4294967291 in the source.
  {
    QualType wraps;
    if (const auto *bo = dyn_cast<BinaryOperator>(e); bo && (bo->getOpcode() == BO_Sub || bo->getOpcode() == BO_SubAssign))
      wraps = isa<CompoundAssignOperator>(bo) ? cast<CompoundAssignOperator>(bo)->getComputationResultType() : bo->getType();
    else if (const auto *uo = dyn_cast<UnaryOperator>(e); uo && uo->getOpcode() == UO_Minus)
      wraps = uo->getType();
    if (!wraps.isNull() && wraps.getCanonicalType()->isUnsignedIntegerType() && !wraps->isBooleanType())
      unsupported(e->getExprLoc(), "unsigned subtraction or negation (it wraps modulo 2^N in C++; the emitted C computes in signed words)",
                  "compute in int");
  }
  if (const auto *cast = dyn_cast<CastExpr>(e)) {
    const Expr *sub = cast->getSubExpr();
    switch (cast->getCastKind()) {
    case CK_LValueToRValue: {
      // c ? a : b of two lvalues (an lvalue in C++) read as a value: the choice of two loads
      if (const auto *co = dyn_cast<ConditionalOperator>(sub->IgnoreParens())) {
        ir::Expr *x = m_.new_expr(ir::Op::Select, scalar_of(e->getType()), loc(co->getQuestionLoc()));
        x->args = {expr(co->getCond()), rvalue_of(co->getTrueExpr(), scalar_of(e->getType())), rvalue_of(co->getFalseExpr(), scalar_of(e->getType()))};
        return x;
      }
      ir::Expr *x = m_.new_expr(ir::Op::Load, scalar_of(e->getType()), l);
      x->place = place(sub);
      if (x->place.type->kind != ir::Type::ScalarT)
        unsupported(e->getExprLoc(), "copying a whole array or struct");
      return x;
    }
    case CK_IntegralToFloating: return as_real(expr(sub));
    case CK_FloatingToIntegral: {
      ir::Expr *x = m_.new_expr(ir::Op::ToInt, ir::Scalar::Int, l);
      x->args = {expr(sub)};
      return x;
    }
    case CK_IntegralToBoolean:
    case CK_FloatingToBoolean: {
      const ir::Expr *v = expr(sub);
      ir::Expr *zero = m_.new_expr(ir::Op::Const, v->type, l);
      ir::Expr *x = m_.new_expr(ir::Op::Ne, ir::Scalar::Bool, l);
      x->args = {v, zero};
      return x;
    }
    case CK_BooleanToSignedIntegral:
    case CK_IntegralCast:
    case CK_FloatingCast:
    case CK_NoOp: {
      const ir::Expr *v = expr(sub);
      if (v->type == ir::Scalar::Bool && scalar_of(e->getType()) != ir::Scalar::Bool)
        unsupported(e->getExprLoc(), "arithmetic on a bool");
      return v;
    }
    default:
      unsupported(e->getExprLoc(), std::string("the conversion '") + cast->getCastKindName() + "'");
    }
  }
  if (const auto *bo = dyn_cast<BinaryOperator>(e)) {
    if (bo->isAssignmentOp() || bo->getOpcode() == BO_Comma)
      unsupported(bo->getOperatorLoc(), "an assignment or comma inside an expression");
    ir::Op op;
    switch (bo->getOpcode()) {
    case BO_Add: op = ir::Op::Add; break;
    case BO_Sub: op = ir::Op::Sub; break;
    case BO_Mul: op = ir::Op::Mul; break;
    case BO_Div: op = ir::Op::Div; break;
    case BO_LT: op = ir::Op::Lt; break;
    case BO_LE: op = ir::Op::Le; break;
    case BO_GT: op = ir::Op::Gt; break;
    case BO_GE: op = ir::Op::Ge; break;
    case BO_EQ: op = ir::Op::Eq; break;
    case BO_NE: op = ir::Op::Ne; break;
    case BO_LAnd: op = ir::Op::And; break;
    case BO_LOr: op = ir::Op::Or; break;
    default:
      unsupported(bo->getOperatorLoc(), "the operator '" + bo->getOpcodeStr().str() + "'");
    }
    ir::Expr *x = m_.new_expr(op, scalar_of(e->getType()), loc(bo->getOperatorLoc()));
    x->args = {expr(bo->getLHS()), expr(bo->getRHS())};
    return x;
  }
  if (const auto *uo = dyn_cast<UnaryOperator>(e)) {
    switch (uo->getOpcode()) {
    case UO_Plus: return expr(uo->getSubExpr());
    case UO_Minus: {
      ir::Expr *x = m_.new_expr(ir::Op::Neg, scalar_of(e->getType()), l);
      x->args = {expr(uo->getSubExpr())};
      return x;
    }
    case UO_LNot: {
      ir::Expr *x = m_.new_expr(ir::Op::Not, ir::Scalar::Bool, l);
      x->args = {expr(uo->getSubExpr())};
      return x;
    }
    default:
      unsupported(uo->getOperatorLoc(), "the operator '" +
                                            UnaryOperator::getOpcodeStr(uo->getOpcode()).str() +
                                            "' inside an expression");
    }
  }
  if (const auto *ce = dyn_cast<CallExpr>(e))
    return call(ce);
  if (const auto *mt = dyn_cast<MaterializeTemporaryExpr>(e))
    return expr(mt->getSubExpr());
  if (const auto *ew = dyn_cast<ExprWithCleanups>(e))
    return expr(ew->getSubExpr());
  if (const auto *co = dyn_cast<ConditionalOperator>(e)) {
    ir::Expr *x = m_.new_expr(ir::Op::Select, scalar_of(e->getType()), loc(co->getQuestionLoc()));
    x->args = {expr(co->getCond()), expr(co->getTrueExpr()), expr(co->getFalseExpr())};
    if (x->type == ir::Scalar::Real) {
      x->args[1] = as_real(x->args[1]);
      x->args[2] = as_real(x->args[2]);
    }
    return x;
  }
  unsupported(e->getExprLoc(), "the expression " + source_text(e) + " (" + e->getStmtClassName() + ")");
}

} // namespace fx::frontend
