// Text.cpp: clang-style diagnostics through Clang's DiagnosticsEngine and
// TextDiagnosticPrinter: `file:line:col: warning: message [fx-id]`, the source line and a
// caret, then the notes and the suggested fix as `note:` lines.
#include "report/Report.h"

#include <algorithm>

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
  // State priced for the hull of what the kernels store, inside its annotation: the emitted
  // header says so at each field; the reader of the report learns it here.
  std::vector<std::string> narrowed;
  for (size_t k = 0; k < in.r.values.size(); ++k)
    if (const ranges::ValueRange &v = in.r.values[k]; priced_narrower(in, static_cast<int>(k)))
      narrowed.push_back(v.name + " annotated [" + num(v.annot->lo) + ", " + num(v.annot->hi) + "], priced for " +
                         v.range.str());
  if (!narrowed.empty()) {
    std::sort(narrowed.begin(), narrowed.end(), ir::natural_less);
    os << "fxscale: note: " << narrowed.size() << " state value" << (narrowed.size() == 1 ? " is" : "s are")
       << " priced for the hull of what the kernels store, whose word cannot hold every value of the annotation: ";
    for (size_t i = 0; i < narrowed.size() && i < 4; ++i)
      os << (i ? "; " : "") << narrowed[i];
    if (narrowed.size() > 4)
      os << "; and " << narrowed.size() - 4 << " more (--format json: annotated_range)";
    os << ". This assumes the kernels alone set them: a host that sets one must stay inside (FX_CHECKED builds "
          "count a value outside in fx_assume_count); --no-refine-state prices the annotations\n";
  }
  if (in.m.single_precision)
    os << "fxscale: note: the kernels declare float values: fxscale analyses them as exact reals, so the "
          "error bounds are of the fixed-point code against exact arithmetic; the float original's own "
          "rounding (24-bit significands) is not in them (verify compares the float original with "
          "exact arithmetic at 1e-4 of each value)\n";
}

} // namespace fx::report
