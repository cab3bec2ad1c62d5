// Text.cpp: clang-style diagnostics through Clang's DiagnosticsEngine and
// TextDiagnosticPrinter: `file:line:col: warning: message [fx-id]`, the source line and a
// caret, then the notes and the suggested fix as `note:` lines.
#include "report/Report.h"

#include <clang/Basic/Diagnostic.h>
#include <clang/Basic/DiagnosticOptions.h>
#include <clang/Basic/FileManager.h>
#include <clang/Basic/LangOptions.h>
#include <clang/Basic/SourceManager.h>
#include <clang/Frontend/TextDiagnosticPrinter.h>

namespace fx::report {
using namespace clang;

namespace {
SourceLocation locate(SourceManager &sm, FileManager &fm, const ir::Module &m, ir::SrcLoc l) {
  if (!l.valid())
    return {};
  auto fe = fm.getFileRef(m.files[l.file]);
  if (!fe) {
    llvm::consumeError(fe.takeError());
    return {};
  }
  FileID fid = sm.translateFile(*fe);
  if (fid.isInvalid())
    fid = sm.createFileID(*fe, SourceLocation(), SrcMgr::C_User);
  return sm.translateLineCol(fid, l.line, l.col);
}
} // namespace

void text(const Input &in, llvm::raw_ostream &os, bool color) {
  IntrusiveRefCntPtr<DiagnosticOptions> opts = new DiagnosticOptions();
  opts->ShowColors = color;
  TextDiagnosticPrinter printer(os, opts.get());
  IntrusiveRefCntPtr<DiagnosticIDs> ids(new DiagnosticIDs());
  DiagnosticsEngine de(ids, opts, &printer, false);
  FileSystemOptions fso;
  FileManager fm(fso);
  SourceManager sm(de, fm);
  de.setSourceManager(&sm);
  LangOptions lo;
  printer.BeginSourceFile(lo, nullptr);
  int suppressed = 0;
  for (const Diag &d : in.diags.items) {
    if (d.suppressed) { // counted below; JSON and SARIF list each with its justification
      ++suppressed;
      continue;
    }
    const DiagnosticsEngine::Level level = d.severity == Severity::Error ? DiagnosticsEngine::Error
                                           : d.severity == Severity::Warning ? DiagnosticsEngine::Warning
                                                                             : DiagnosticsEngine::Note;
    de.Report(locate(sm, fm, in.m, d.loc), de.getCustomDiagID(level, "%0"))
        << d.message + " [" + finding_name(d.id) + "]";
    for (const DiagNote &n : d.notes)
      de.Report(locate(sm, fm, in.m, n.loc), de.getCustomDiagID(DiagnosticsEngine::Note, "%0"))
          << n.message;
    if (!d.fix.empty())
      de.Report(locate(sm, fm, in.m, d.loc), de.getCustomDiagID(DiagnosticsEngine::Note, "%0"))
          << "suggested fix: " + d.fix;
  }
  printer.EndSourceFile();
  if (suppressed)
    os << "fxscale: " << suppressed << " finding" << (suppressed == 1 ? "" : "s")
       << " suppressed in the source (fx-allow; --format json or sarif lists them with their reasons)\n";
}

} // namespace fx::report
