// LowerDecl.cpp: types, structs, annotations, globals and functions (frontend).
//
// Annotations are GNU annotate attributes (annotations/fx/annotate.h): "fx.range" with two
// constant-expression bounds, "fx.price" with one, "fx.kernel" with none. Their arguments
// are evaluated here; a bound that is not a finite constant, lo > hi, or a price that is not
// positive is an fx-annotation finding and the annotation is dropped.
#include "frontend/Lowerer.h"

#include <llvm/ADT/SmallString.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/Path.h>

#include <clang/AST/Attr.h>
#include <clang/AST/DeclCXX.h>
#include <clang/AST/Mangle.h>
#include <clang/AST/RecursiveASTVisitor.h>

#include <cctype>
#include <cmath>

namespace fx::frontend {
using namespace clang;

ir::Scalar scalar_of(QualType t) {
  t = t.getCanonicalType();
  if (t->isBooleanType())
    return ir::Scalar::Bool;
  if (t->isIntegerType())
    return ir::Scalar::Int;
  return ir::Scalar::Real;
}

ir::SrcLoc Lowerer::loc(SourceLocation l) {
  ir::SrcLoc out;
  if (l.isInvalid())
    return out;
  PresumedLoc p = sm_.getPresumedLoc(sm_.getExpansionLoc(l));
  if (p.isInvalid())
    return out;
  // Files under the directory fxscale runs in are named relative to it, as the user named
  // them (ClangTool makes the main files absolute): reports and baselines then read the
  // same in every checkout of a project.
  static const std::string cwd = [] {
    llvm::SmallString<256> d;
    llvm::sys::fs::current_path(d);
    return std::string(d.str()) + "/";
  }();
  std::string file = p.getFilename();
  if (file.size() > cwd.size() && file.compare(0, cwd.size(), cwd) == 0)
    file = file.substr(cwd.size());
  for (size_t i = 0; i < m_.files.size(); ++i)
    if (m_.files[i] == file)
      out.file = static_cast<int>(i);
  if (out.file < 0) {
    m_.files.push_back(file);
    out.file = static_cast<int>(m_.files.size()) - 1;
  }
  out.line = p.getLine();
  out.col = p.getColumn();
  return out;
}

void Lowerer::unsupported(SourceLocation l, const std::string &what, const std::string &fix) {
  Diag &d = diags_.add(FindingId::Unsupported, loc(l), what + " is outside the subset fxscale supports");
  d.fix = fix;
  throw Unsupported{};
}

std::optional<double> Lowerer::eval_const(const Expr *e) {
  if (e->isValueDependent() || e->isTypeDependent())
    return std::nullopt;
  Expr::EvalResult r;
  if (!e->EvaluateAsRValue(r, ctx_) || r.HasSideEffects)
    return std::nullopt;
  if (r.Val.isFloat())
    return r.Val.getFloat().convertToDouble();
  if (r.Val.isInt())
    return static_cast<double>(r.Val.getInt().getSExtValue());
  return std::nullopt;
}

ir::Annot Lowerer::read_annot(const Decl *d) {
  ir::Annot a;
  for (const AnnotateAttr *at : d->specific_attrs<AnnotateAttr>()) {
    const StringRef name = at->getAnnotation();
    if ((name != "fx.range" && name != "fx.price" && name != "fx.wide") || at->isInherited())
      continue;
    const ir::SrcLoc l = loc(at->getLocation());
    if (name == "fx.wide") { // FX_WIDE: no arguments; what it may stand on is checked by the caller
      if (at->args_size() != 0)
        diags_.add(FindingId::Annotation, l, "fx.wide takes no arguments");
      else if (a.wide)
        diags_.add(FindingId::Annotation, l, "FX_WIDE given twice on one declaration");
      a.wide = true;
      a.wide_loc = l;
      continue;
    }
    const size_t want = name == "fx.range" ? 2 : 1;
    std::vector<double> v;
    bool ok = at->args_size() == want;
    if (!ok)
      diags_.add(FindingId::Annotation, l,
                 std::string(name) + " takes " + std::to_string(want) + " argument(s)");
    for (Expr *arg : at->args()) {
      if (!ok)
        break;
      auto c = eval_const(arg);
      if (!c) {
        diags_.add(FindingId::Annotation, loc(arg->getExprLoc()),
                   "annotation argument is not a constant expression");
        ok = false;
      } else if (!std::isfinite(*c)) {
        diags_.add(FindingId::Annotation, loc(arg->getExprLoc()),
                   "annotation bound is " + std::string(std::isnan(*c) ? "NaN" : "infinite"));
        ok = false;
      } else {
        v.push_back(*c);
      }
    }
    if (!ok)
      continue;
    if ((name == "fx.range" && a.has_range) || (name == "fx.price" && a.has_price)) {
      Diag &d = diags_.add(FindingId::Annotation, l,
                           std::string(name == "fx.range" ? "FX_RANGE" : "FX_PRICE") +
                               " given twice on one declaration: which one holds is ambiguous");
      d.notes.push_back({name == "fx.range" ? a.range_loc : a.price_loc, "the other one is here"});
      d.fix = "keep one annotation";
      continue;
    }
    if (name == "fx.range") {
      if (v[0] > v[1]) {
        diags_.add(FindingId::Annotation, l,
                   "range lower bound " + ir::shortest(v[0]) + " exceeds upper bound " +
                       ir::shortest(v[1]));
        continue;
      }
      a.has_range = true;
      a.lo = v[0];
      a.hi = v[1];
      a.range_loc = l;
    } else {
      if (!(v[0] > 0)) {
        diags_.add(FindingId::Annotation, l, "price must be positive");
        continue;
      }
      a.has_price = true;
      a.price = v[0];
      a.price_loc = l;
    }
  }
  return a;
}

ir::StructType *Lowerer::lower_struct(const RecordDecl *rd) {
  const std::string key = rd->getQualifiedNameAsString();
  auto it = s_.structs.find(key);
  if (it != s_.structs.end())
    return it->second;
  const RecordDecl *def = rd->getDefinition();
  if (!def)
    unsupported(rd->getLocation(), "an incomplete struct");
  if (def->isUnion())
    unsupported(def->getLocation(), "a union");
  if (auto *cx = dyn_cast<CXXRecordDecl>(def); cx && cx->isLambda())
    unsupported(def->getLocation(), "a lambda", "write it as a function");
  if (auto *cx = dyn_cast<CXXRecordDecl>(def))
    if (cx->getNumBases() > 0 || cx->isPolymorphic())
      unsupported(def->getLocation(), "a struct with base classes or virtual functions");
  auto st = std::make_unique<ir::StructType>();
  st->name = def->getName().empty() ? "anon" : def->getName().str();
  st->loc = loc(def->getLocation());
  for (const FieldDecl *fd : def->fields()) {
    ir::Field f;
    f.name = fd->getName().str();
    f.type = lower_type(fd->getType(), fd->getLocation());
    f.annot = read_annot(fd);
    f.loc = loc(fd->getLocation());
    f.offset = st->cells;
    st->cells += f.type->cells();
    st->fields.push_back(f);
  }
  ir::StructType *raw = st.get();
  m_.structs.push_back(std::move(st));
  s_.structs[key] = raw;
  return raw;
}

const ir::Type *Lowerer::lower_type(QualType t, SourceLocation where) {
  QualType c = t.getCanonicalType();
  if (c->isBooleanType())
    return m_.scalar(ir::Scalar::Bool);
  if (c->isIntegerType() && !c->isEnumeralType())
    return m_.scalar(ir::Scalar::Int);
  if (c->isSpecificBuiltinType(BuiltinType::LongDouble))
    unsupported(where, "'long double' (a double word is FX_WIDE on a double)",
                "use double, with FX_WIDE where one word cannot hold the value");
  if (c->isRealFloatingType()) {
    if (!c->isSpecificBuiltinType(BuiltinType::Double))
      m_.single_precision = true; // float (or half): the compiled original rounds to it
    return m_.scalar(ir::Scalar::Real);
  }
  if (const auto *at = ctx_.getAsConstantArrayType(c))
    return m_.array_of(lower_type(at->getElementType(), where), at->getSize().getSExtValue());
  if (const auto *rt = c->getAs<RecordType>())
    return m_.struct_type(lower_struct(rt->getDecl()));
  unsupported(where, "the type '" + t.getAsString() + "'");
}

namespace {
bool has_kernel_attr(const FunctionDecl *fd) {
  for (const FunctionDecl *r : fd->redecls())
    for (const AnnotateAttr *at : r->specific_attrs<AnnotateAttr>())
      if (at->getAnnotation() == "fx.kernel")
        return true;
  return false;
}

void flatten(const APValue &v, const ir::Type *t, std::vector<double> &out) {
  switch (t->kind) {
  case ir::Type::ScalarT:
    if (v.isFloat())
      out.push_back(v.getFloat().convertToDouble());
    else if (v.isInt())
      out.push_back(static_cast<double>(v.getInt().getSExtValue()));
    else
      out.push_back(NAN);
    return;
  case ir::Type::ArrayT:
    for (int64_t i = 0; i < t->length; ++i) {
      const bool init = v.isArray() && i < static_cast<int64_t>(v.getArrayInitializedElts());
      if (init)
        flatten(v.getArrayInitializedElt(i), t->elem, out);
      else if (v.isArray() && v.hasArrayFiller())
        flatten(v.getArrayFiller(), t->elem, out);
      else
        out.insert(out.end(), t->elem->cells(), NAN);
    }
    return;
  case ir::Type::StructT:
    for (size_t i = 0; i < t->st->fields.size(); ++i) {
      if (v.isStruct() && i < v.getStructNumFields())
        flatten(v.getStructField(i), t->st->fields[i].type, out);
      else
        out.insert(out.end(), t->st->fields[i].type->cells(), NAN);
    }
    return;
  }
}
} // namespace

void flatten_value(const APValue &v, const ir::Type *t, std::vector<double> &out) { flatten(v, t, out); }


ir::Var *Lowerer::global_for(const VarDecl *vd, SourceLocation use) {
  const std::string key = vd->getQualifiedNameAsString();
  ir::Var *g = nullptr;
  auto it = s_.globals.find(key);
  if (it != s_.globals.end()) {
    g = it->second;
  } else {
    if (!vd->getType().isConstQualified())
      unsupported(use, "mutable global '" + key + "' (state must be passed by reference)");
    g = m_.new_var();
    g->kind = ir::Var::Global;
    g->name = vd->getName().str();
    g->type = lower_type(vd->getType(), vd->getLocation());
    g->is_const = true;
    g->annot = read_annot(vd);
    g->loc = loc(vd->getLocation());
    s_.globals[key] = g;
    m_.globals.push_back(g);
  }
  if (g->init.empty()) {
    const VarDecl *def = nullptr;
    if (vd->getAnyInitializer(def) && def) {
      if (const APValue *v = def->evaluateValue()) {
        std::vector<double> cells;
        flatten(*v, g->type, cells);
        bool ok = true;
        for (double c : cells)
          ok = ok && std::isfinite(c);
        if (ok)
          g->init = cells;
      }
    }
  }
  return g;
}

ir::Function *Lowerer::function_for(const FunctionDecl *fd) {
  std::string key;
  {
    ASTNameGenerator gen(ctx_);
    key = gen.getName(fd);
  }
  // A function of internal linkage (static, or in an anonymous namespace) is one per file it
  // is defined in: `static double sq(double)` in two source files is two functions (in a
  // header both include, one).
  const bool internal = fd->getFormalLinkage() == InternalLinkage;
  std::string def_file;
  if (internal) {
    const FunctionDecl *def = fd->getDefinition();
    const ir::SrcLoc at = loc((def ? def : fd)->getLocation());
    def_file = at.valid() ? m_.files[at.file] : std::string();
    key += "@" + def_file;
  }
  auto it = s_.functions.find(key);
  if (it != s_.functions.end())
    return it->second;
  // The emitted C has one namespace of function names. Internal functions of one name in
  // two files are told apart by their file's name (sq_a, sq_b: the emitted C and the value
  // names, sq_b::v); any other two functions of one name (overloads, or the same name in two
  // namespaces) would be two C functions of that name.
  std::string c_name = fd->getName().str();
  auto by_file = [](const std::string &name, const std::string &file) {
    std::string stem = llvm::sys::path::stem(file).str();
    for (char &ch : stem)
      if (!std::isalnum(static_cast<unsigned char>(ch)))
        ch = '_';
    return name + "_" + stem;
  };
  if (auto other = s_.by_c_name.find(c_name); other != s_.by_c_name.end()) {
    ir::Function *was = other->second;
    if (s_.internal_file.count(was) && s_.internal_file[was] != def_file) {
      // the one lowered first gets its file's name too, so neither depends on the order
      const std::string renamed = by_file(was->name, s_.internal_file[was]);
      if (!s_.by_c_name.count(renamed)) {
        s_.by_c_name.erase(other);
        was->name = renamed;
        s_.by_c_name[renamed] = was;
      }
    }
    if (internal)
      c_name = by_file(c_name, def_file);
  }
  if (auto other = s_.by_c_name.find(c_name); other != s_.by_c_name.end()) {
    Diag &d = diags_.add(FindingId::Unsupported, loc(fd->getLocation()),
                         "a second function named '" + fd->getName().str() + "' (the other is at " +
                             m_.loc_str(other->second->loc) +
                             "): the emitted C has one function of each name, so overloads and equal names in "
                             "two namespaces are outside the subset fxscale supports");
    d.fix = "give the functions different names";
    throw Unsupported{};
  }
  auto f = std::make_unique<ir::Function>();
  f->name = c_name;
  f->qual_name = fd->getQualifiedNameAsString();
  f->is_kernel = has_kernel_attr(fd);
  f->loc = loc(fd->getLocation());
  ir::Function *raw = f.get();
  m_.functions.push_back(std::move(f));
  s_.functions[key] = raw;
  s_.by_c_name[raw->name] = raw;
  if (internal)
    s_.internal_file[raw] = def_file;
  s_.broken.insert(raw); // until its signature is lowered completely
  QualType rt = fd->getReturnType();
  if (!rt->isVoidType()) {
    if (!rt->isArithmeticType())
      unsupported(fd->getLocation(), "a function returning '" + rt.getAsString() + "'");
    raw->ret = lower_type(rt, fd->getLocation());
  }
  for (const FunctionDecl *r : fd->redecls()) {
    ir::Annot a = read_annot(r);
    if (a.any())
      raw->ret_annot = a;
  }
  for (unsigned i = 0; i < fd->getNumParams(); ++i) {
    const ParmVarDecl *p = fd->getParamDecl(i);
    ir::Var *v = m_.new_var();
    v->kind = ir::Var::Param;
    v->owner = raw;
    v->name = p->getName().str();
    v->loc = loc(p->getLocation());
    QualType t = p->getType();
    if (t->isReferenceType()) {
      v->is_ref = true;
      t = t->getPointeeType();
      v->is_const = t.isConstQualified();
    } else if (!t->isArithmeticType()) {
      unsupported(p->getLocation(), "a parameter of type '" + t.getAsString() +
                                        "' (pass structs and arrays by reference)");
    }
    v->type = lower_type(t, p->getLocation());
    v->annot = read_annot(p);
    // A prototype's annotations count (a header declares the kernel, a source file defines
    // it); two declarations annotating one parameter differently are ambiguous.
    for (const FunctionDecl *r : fd->redecls()) {
      if (r == fd || r->getNumParams() != fd->getNumParams())
        continue;
      const ParmVarDecl *rp = r->getParamDecl(i);
      ir::Annot a = read_annot(rp);
      if (!a.any())
        continue;
      if (!v->annot.any()) {
        v->annot = a;
        continue;
      }
      if (a.has_range != v->annot.has_range || a.has_price != v->annot.has_price || a.wide != v->annot.wide ||
          (a.has_range && (a.lo != v->annot.lo || a.hi != v->annot.hi)) || (a.has_price && a.price != v->annot.price)) {
        Diag &d = diags_.add(FindingId::Annotation, loc(rp->getLocation()),
                             "parameter '" + v->name + "' is annotated differently here and at " +
                                 m_.loc_str(loc(p->getLocation())));
        d.fix = "annotate it once, on the declaration in the header";
        throw Unsupported{};
      }
    }
    raw->params.push_back(v);
  }
  s_.broken.erase(raw);
  return raw;
}

void Lowerer::lower_body(const FunctionDecl *def, ir::Function *f) {
  if (f->defined && f->loc.valid()) {
    // One definition per function: the same one seen again (a header's inline function in
    // two files) is fine; two different ones (a kernel defined in two files) are ambiguous.
    const ir::SrcLoc here = loc(def->getLocation());
    if (here.valid() && (m_.files[here.file] != m_.files[f->loc.file] || here.line != f->loc.line) &&
        s_.duplicate_reported.insert(f).second) {
      Diag &d = diags_.add(FindingId::Unsupported, here,
                           "'" + f->name + "' is defined a second time; the other definition is at " +
                               m_.loc_str(f->loc) + " (fxscale cannot tell which one the target uses)");
      d.fix = "analyse one of the two files, or give the functions different names";
    }
    return;
  }
  if (f->defined || lowering_.count(def->getCanonicalDecl()) || s_.broken.count(f) ||
      f->params.size() != def->getNumParams())
    return;
  lowering_.insert(def->getCanonicalDecl());
  ir::Function *saved = cur_;
  auto saved_vars = vars_;
  auto saved_loops = loop_vars_;
  const int saved_depth = expr_depth_; // a callee's expressions nest on their own
  expr_depth_ = 0;
  cur_ = f;
  f->loc = loc(def->getLocation()); // the definition's file is the function's unit
  vars_.clear();
  loop_vars_.clear();
  for (unsigned i = 0; i < def->getNumParams(); ++i) {
    ir::Var *v = const_cast<ir::Var *>(f->params[i]);
    const ParmVarDecl *p = def->getParamDecl(i);
    if (!p->getName().empty())
      v->name = p->getName().str();
    ir::Annot a = read_annot(p);
    if (a.any())
      v->annot = a;
    vars_[p] = v;
  }
  try {
    std::vector<const ir::Stmt *> body;
    stmt(def->getBody(), body);
    f->body = std::move(body);
    f->defined = true;
  } catch (Unsupported &) {
    f->body.clear();
    s_.broken.insert(f);
  }
  cur_ = saved;
  vars_ = saved_vars;
  loop_vars_ = saved_loops;
  expr_depth_ = saved_depth;
  lowering_.erase(def->getCanonicalDecl());
}

void Lowerer::lower_draws(const std::vector<const FunctionDecl *> &kernels) {
  class Finder : public RecursiveASTVisitor<Finder> {
  public:
    std::vector<std::pair<const FunctionDecl *, const AnnotateAttr *>> found;
    bool VisitFunctionDecl(FunctionDecl *fd) {
      if (fd->doesThisDeclarationHaveABody())
        for (const AnnotateAttr *at : fd->specific_attrs<AnnotateAttr>())
          if (at->getAnnotation() == "fx.draw")
            found.push_back({fd, at});
      return true;
    }
  } finder;
  finder.TraverseDecl(ctx_.getTranslationUnitDecl());
  for (auto [fd, at] : finder.found) {
    if (sm_.isInSystemHeader(fd->getLocation()))
      continue;
    const ir::SrcLoc l = loc(fd->getLocation());
    const StringLiteral *lit =
        at->args_size() == 1 ? dyn_cast<StringLiteral>((*at->args_begin())->IgnoreParenImpCasts()) : nullptr;
    if (!lit) {
      diags_.add(FindingId::Annotation, l, "FX_DRAW takes one argument, the name of the kernel it draws inputs for");
      continue;
    }
    const std::string name = lit->getString().str();
    const FunctionDecl *k = nullptr;
    for (const FunctionDecl *c : kernels)
      if (c->getNameAsString() == name)
        k = c;
    if (!k) {
      diags_.add(FindingId::Annotation, l,
                 "FX_DRAW(" + name + ") on '" + fd->getNameAsString() + "': no FX_KERNEL named '" + name +
                     "' is defined in this file");
      continue;
    }
    // The kernel's parameters, each by non-const reference.
    std::string want;
    bool ok = fd->getReturnType()->isVoidType() && fd->getNumParams() == k->getNumParams();
    for (unsigned i = 0; i < k->getNumParams(); ++i) {
      const QualType kt = k->getParamDecl(i)->getType().getNonReferenceType().getUnqualifiedType();
      want += (i ? ", " : "") + kt.getAsString(ctx_.getPrintingPolicy()) + " &" + k->getParamDecl(i)->getNameAsString();
      if (!ok)
        continue;
      const QualType dt = fd->getParamDecl(i)->getType();
      ok = dt->isLValueReferenceType() && !dt.getNonReferenceType().isConstQualified() &&
           ctx_.hasSameUnqualifiedType(dt.getNonReferenceType(), kt);
    }
    if (!ok) {
      Diag &d = diags_.add(FindingId::Annotation, l,
                           "FX_DRAW(" + name + ") on '" + fd->getNameAsString() +
                               "': a draw function takes the kernel's parameters, each by non-const reference, "
                               "and returns void");
      d.fix = "declare it as void " + fd->getNameAsString() + "(" + want + ")";
      d.notes.push_back({loc(k->getLocation()), "the kernel is declared here"});
      continue;
    }
    const ir::DrawHook *first = nullptr;
    for (const ir::DrawHook &h : m_.draws)
      if (h.kernel == name)
        first = &h;
    if (first) {
      Diag &d = diags_.add(FindingId::Annotation, l, "a second FX_DRAW for kernel '" + name + "'");
      d.notes.push_back({first->loc, "the first one is here"});
      continue;
    }
    m_.draws.push_back({name, fd->getQualifiedNameAsString(), l});
  }
}

int Lowerer::lower_kernels() {
  int kernels = 0;
  class Finder : public RecursiveASTVisitor<Finder> {
  public:
    std::vector<const FunctionDecl *> found;
    std::vector<const AnnotateAttr *> on_typedefs; // fx annotations a typedef carries
    bool VisitFunctionDecl(FunctionDecl *fd) {
      if (fd->doesThisDeclarationHaveABody() && has_kernel_attr(fd))
        found.push_back(fd);
      return true;
    }
    // annotations on something that holds no value: the annotation and what it is on
    std::vector<std::pair<const AnnotateAttr *, std::string>> on_nothing;
    bool VisitTypedefNameDecl(TypedefNameDecl *td) {
      for (const AnnotateAttr *at : td->specific_attrs<AnnotateAttr>())
        if (at->getAnnotation().startswith("fx."))
          on_typedefs.push_back(at);
      return true;
    }
    bool VisitTagDecl(TagDecl *td) {
      for (const AnnotateAttr *at : td->specific_attrs<AnnotateAttr>())
        if (at->getAnnotation().startswith("fx."))
          on_nothing.push_back({at, std::string("the type '") + td->getName().str() + "' (a " +
                                        td->getKindName().str() + " holds no value of its own)"});
      return true;
    }
    bool VisitDecl(Decl *d) {
      const auto *fd = dyn_cast<FunctionDecl>(d);
      for (const AnnotateAttr *at : d->specific_attrs<AnnotateAttr>()) {
        const StringRef a = at->getAnnotation();
        if (a == "fx.kernel" && !fd)
          on_nothing.push_back({at, "something that is not a function (FX_KERNEL marks a function)"});
        else if (fd && fd->getReturnType()->isVoidType() && (a == "fx.range" || a == "fx.price")) // FX_WIDE: range stage
          on_nothing.push_back({at, "the function '" + fd->getNameAsString() + "' (it returns void)"});
      }
      return true;
    }
  } finder;
  finder.TraverseDecl(ctx_.getTranslationUnitDecl());
  // An annotation on a type name would apply to nothing fxscale reads: said, not dropped.
  for (const AnnotateAttr *at : finder.on_typedefs)
    if (!sm_.isInSystemHeader(at->getLocation()))
      diags_.add(FindingId::Annotation, loc(at->getLocation()),
                 "an annotation on a typedef or using declaration is not read (fxscale reads annotations on "
                 "variables, parameters, fields and functions)")
          .fix = "put the annotation on each variable, parameter or field of that type";
  for (const auto &[at, what] : finder.on_nothing)
    if (!sm_.isInSystemHeader(at->getLocation()))
      diags_.add(FindingId::Annotation, loc(at->getLocation()),
                 "an annotation on " + what + " applies to nothing fxscale reads (it reads annotations on "
                 "variables, parameters, fields and functions returning a value)")
          .fix = "put it on the variables, parameters or fields it is meant for";
  lower_draws(finder.found);
  for (const FunctionDecl *fd : finder.found) {
    if (sm_.isInSystemHeader(fd->getLocation()))
      continue;
    ++kernels;
    try {
      // Kernels are plain functions: name what a kernel is instead (these reach the lowering
      // as pointers and dependent types, whose messages would be in the compiler's words).
      if (const auto *md = dyn_cast<CXXMethodDecl>(fd); md && !md->isStatic())
        unsupported(fd->getLocation(), "a member function as a kernel (its object is an implicit pointer)",
                    "write it as a free function taking the struct by reference");
      if (fd->getTemplatedKind() != FunctionDecl::TK_NonTemplate || fd->isDependentContext())
        unsupported(fd->getLocation(), "a function template as a kernel", "write the kernel as a plain function on double");
      ir::Function *f = function_for(fd);
      lower_body(fd, f);
    } catch (Unsupported &) {
    }
  }
  return kernels;
}

int Lowerer::lower_missing() {
  class Finder : public RecursiveASTVisitor<Finder> {
  public:
    std::vector<const FunctionDecl *> found;
    bool VisitFunctionDecl(FunctionDecl *fd) {
      if (fd->doesThisDeclarationHaveABody())
        found.push_back(fd);
      return true;
    }
  } finder;
  finder.TraverseDecl(ctx_.getTranslationUnitDecl());
  int lowered = 0;
  ASTNameGenerator gen(ctx_);
  for (const FunctionDecl *fd : finder.found) {
    auto it = s_.functions.find(gen.getName(fd));
    if (it == s_.functions.end() || it->second->defined || s_.broken.count(it->second))
      continue;
    try {
      lower_body(fd, it->second);
      ++lowered;
    } catch (Unsupported &) {
    }
  }
  return lowered;
}

Frontend::Frontend(ir::Module &m, DiagList &diags)
    : session_(std::make_unique<Session>()), m_(m), diags_(diags) {}
Frontend::~Frontend() = default;

int Frontend::lower(ASTContext &ctx) {
  contexts_.push_back(&ctx);
  Lowerer l(ctx, m_, diags_, *session_);
  return l.lower_kernels();
}

void Frontend::finish() {
  for (bool progress = true; progress;) {
    progress = false;
    for (clang::ASTContext *ctx : contexts_) {
      Lowerer l(*ctx, m_, diags_, *session_);
      progress = l.lower_missing() > 0 || progress;
    }
  }
  for (auto &[call, f] : session_->calls)
    if (!f->defined && !session_->broken.count(f)) {
      diags_.add(FindingId::Unsupported, call->loc,
                   "call to '" + f->name + "', which has no definition in the analysed files");
      session_->broken.insert(f);
    }
  for (const ir::Var *g : m_.globals)
    if (g->init.empty())
      diags_.add(FindingId::Unsupported, g->loc,
                 "global table '" + g->name +
                     "' has no constant initialiser in the analysed files");
  reserved_names(m_, diags_);
}

} // namespace fx::frontend
