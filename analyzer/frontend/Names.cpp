// Names.cpp: names of the source that the emitted C99 cannot carry (see Lowerer.h).
//
// The emitted code keeps the source's names (kernels, functions, parameters, locals,
// structs, fields) and adds its own: temporaries fxt_N (the common subexpressions computed
// once), tables fxe_NAME, prices fxp_NAME, and the runtime's fx_ and FX_ names. A local of
// the source named like one of them hides it, or is hidden by it, in the emitted C: the C
// compiles and computes something else (a local `fxt_1` read where the emitted code's
// temporary fxt_1 was meant). A name that is a keyword of C99 but not of C++ (`restrict`),
// and a function named like one of the C library's the emitted units are compiled with
// (math.h through fx_convert.h, stdlib.h), do not compile or collide. Each is refused at its
// declaration (fx-unsupported), before anything is emitted.
#include "frontend/Lowerer.h"

#include <set>

namespace fx::frontend {

namespace {
bool starts_with(const std::string &s, const char *p) { return s.rfind(p, 0) == 0; }

// The emitted code's own names: why `name` cannot be one of the source's, or "".
std::string reserved(const std::string &name) {
  for (const char *p : {"fxt_", "fxe_", "fxp_", "fx_", "FX_"})
    if (starts_with(name, p))
      return std::string("names beginning ") + p + " are the emitted code's own (temporaries fxt_N, tables fxe_, "
             "prices fxp_, the runtime's fx_ and FX_)";
  if (name == "restrict" || name == "_Bool" || name == "_Complex" || name == "_Imaginary")
    return "it is a keyword of C99, the language of the emitted code";
  return {};
}

// A function of the C library the emitted units are compiled or linked with.
bool c_library(const std::string &name) {
  static const std::set<std::string> names = {
      // math.h (C99)
      "acos", "acosh", "asin", "asinh", "atan", "atan2", "atanh", "cbrt", "ceil", "copysign", "cos", "cosh", "erf",
      "erfc", "exp", "exp2", "expm1", "fabs", "fdim", "floor", "fma", "fmax", "fmin", "fmod", "frexp", "hypot",
      "ilogb", "ldexp", "lgamma", "llrint", "llround", "log", "log10", "log1p", "log2", "logb", "lrint", "lround",
      "modf", "nan", "nearbyint", "nextafter", "nexttoward", "pow", "remainder", "remquo", "rint", "round",
      "scalbln", "scalbn", "sin", "sinh", "sqrt", "tan", "tanh", "tgamma", "trunc",
      // math.h of POSIX and GNU C (gcc's default -std=gnu17 declares them): Bessel functions,
      // the reentrant gamma, the float and long double forms of the common ones
      "j0", "j1", "jn", "y0", "y1", "yn", "lgamma_r", "gamma", "drem", "finite", "significand", "sincos",
      "exp10", "pow10", "sinf", "cosf", "sqrtf", "fabsf", "floorf", "ceilf", "roundf", "fmaxf", "fminf",
      // stdlib.h, string.h, stdio.h: what a harness links
      "abs", "labs", "llabs", "div", "ldiv", "exit", "abort", "malloc", "calloc", "realloc", "free", "rand",
      "srand", "atoi", "atof", "strtod", "qsort", "bsearch", "memcpy", "memset", "memmove", "memcmp", "strlen",
      "printf", "fprintf", "sprintf", "snprintf", "puts", "main"};
  return names.count(name) > 0;
}
} // namespace

void reserved_names(const ir::Module &m, DiagList &diags) {
  std::set<std::pair<std::string, std::string>> seen; // (name, location): one finding per declaration
  auto refuse = [&](const std::string &name, ir::SrcLoc loc, const std::string &what, const std::string &why) {
    if (!seen.insert({name, loc.file + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col)}).second)
      return;
    Diag &d = diags.add(FindingId::Unsupported, loc,
                        what + " '" + name + "' cannot be named so in the emitted C: " + why);
    d.fix = "rename it";
  };
  auto check = [&](const std::string &name, ir::SrcLoc loc, const std::string &what) {
    const std::string why = reserved(name);
    if (!why.empty())
      refuse(name, loc, what, why);
  };
  for (const auto &f : m.functions) {
    check(f->name, f->loc, f->is_kernel ? "the kernel" : "the function");
    if (reserved(f->name).empty() && c_library(f->name))
      refuse(f->name, f->loc, f->is_kernel ? "the kernel" : "the function",
             "the C library has a function of that name (math.h, stdlib.h, string.h, stdio.h), which the emitted "
             "units and their harness are compiled with");
    for (const ir::Var *p : f->params)
      check(p->name, p->loc, "the parameter");
  }
  for (const ir::Var *g : m.globals)
    check(g->name, g->loc, "the table");
  for (const auto &st : m.structs) {
    check(st->name, st->loc, "the struct");
    for (const ir::Field &fd : st->fields)
      check(fd.name, fd.loc, "the field");
  }
  ir::each_stmt(m, [&](const ir::Stmt *s) {
    if ((s->kind == ir::Stmt::Decl || s->kind == ir::Stmt::For) && s->var)
      check(s->var->name, s->var->loc, "the local");
  });
}

} // namespace fx::frontend
