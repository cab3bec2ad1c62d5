// support.cpp: see support.h.
#include "support.h"

#include <clang/Frontend/ASTUnit.h>
#include <clang/Tooling/Tooling.h>

namespace fxtest {

std::unique_ptr<Analysed> analyse(const std::string &code, fx::ranges::Rounding rounding, bool use_z3) {
  auto a = std::make_unique<Analysed>();
  const std::string src = "#include \"fx/annotate.h\"\n#include <cmath>\n" + code;
  std::unique_ptr<clang::ASTUnit> ast = clang::tooling::buildASTFromCodeWithArgs(
      src, {"-std=c++17", "-resource-dir", FX_CLANG_RESOURCE_DIR, "-I", FX_ANNOTATIONS_DIR},
      "unit.cpp");
  if (!ast || ast->getDiagnostics().hasErrorOccurred())
    return a;
  fx::frontend::Frontend fe(*a->m, a->diags);
  fe.lower(ast->getASTContext());
  fe.finish();
  if (a->diags.has_errors())
    return a;
  fx::ranges::Options opt;
  opt.use_z3 = use_z3;
  a->r = fx::ranges::analyze(*a->m, opt, a->diags);
  a->plan = fx::scale::choose(*a->m, a->r, a->diags);
  fx::check::Options copt;
  copt.rounding = rounding;
  fx::check::run(*a->m, a->r, a->plan, copt, a->diags);
  a->pricing = fx::scale::to_pricing(a->plan, rounding);
  fx::ranges::roundoff(*a->m, opt, a->pricing, a->r);
  a->ok = true;
  return a;
}

} // namespace fxtest
