// Frontend.h: Clang AST -> fxscale IR.
//
// In: a parsed translation unit. Out: every FX_KERNEL function of it, and every function
// they call, lowered into the Module, with the annotations read (bounds evaluated as
// constant expressions). Anything outside the subset becomes an fx-unsupported finding at
// its location and is left out of the IR (the function is then marked and not analysed),
// never a crash and never a silent guess. Annotation errors are fx-annotation findings.
// Several translation units lower into one Module: functions, structs and global tables
// are matched by qualified name, so a kernel may call a function defined in another file.
#ifndef FX_FRONTEND_FRONTEND_H
#define FX_FRONTEND_FRONTEND_H

#include "ir/Diag.h"
#include "ir/IR.h"

#include <memory>
#include <vector>

namespace clang {
class ASTContext;
}

namespace fx::frontend {

class Session; // cross-TU state (name -> IR entity)

class Frontend {
public:
  Frontend(ir::Module &m, DiagList &diags);
  ~Frontend();
  // Lowers the kernels of one translation unit; returns how many kernels it found.
  int lower(clang::ASTContext &ctx);
  // After the last translation unit: lower functions called in one translation unit and
  // defined in another, then report calls to functions defined nowhere. The ASTContexts
  // passed to lower() must still be alive.
  void finish();

private:
  std::unique_ptr<Session> session_;
  std::vector<clang::ASTContext *> contexts_; // kept alive by the caller until finish()
  ir::Module &m_;
  DiagList &diags_;
};

} // namespace fx::frontend

#endif // FX_FRONTEND_FRONTEND_H
