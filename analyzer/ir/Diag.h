// Diag.h: one finding (or note) of any stage, as a record. Rendering (text through
// Clang's DiagnosticsEngine, JSON, SARIF) lives in analyzer/report; every stage only
// appends records here, so the same findings come out in every format.
#ifndef FX_IR_DIAG_H
#define FX_IR_DIAG_H

#include "ir/IR.h"

#include "llvm/Support/Error.h"

#include <string>
#include <vector>

namespace fx {

enum class FindingId {
#define FX_FINDING(E, ID, SEV, DOC) E,
#include "ir/Findings.def"
};
enum class Severity { Note, Warning, Error };

const char *finding_name(FindingId id);   // "fx-overflow"
Severity default_severity(FindingId id);
const char *finding_doc(FindingId id);

struct DiagNote {
  ir::SrcLoc loc;
  std::string message;
};

struct Diag {
  FindingId id = FindingId::Unsupported;
  Severity severity = Severity::Error;
  ir::SrcLoc loc;
  std::string message;
  std::vector<DiagNote> notes;
  std::string fix; // a suggested fix, when one exists ("" otherwise)
  // Suppressed in the source by an fx-allow comment (driver/Suppress.h): reported with its
  // justification, not counted for the exit status.
  bool suppressed = false;
  std::string justification;
};

class DiagList {
public:
  Diag &add(FindingId id, ir::SrcLoc loc, std::string message) {
    Diag d;
    d.id = id;
    d.severity = default_severity(id);
    d.loc = loc;
    d.message = std::move(message);
    items.push_back(std::move(d));
    return items.back();
  }
  bool has_errors() const {
    for (const Diag &d : items)
      if (d.severity == Severity::Error)
        return true;
    return false;
  }
  // Stable order for output: by file, line, column, then id and message.
  void sort();
  std::vector<Diag> items;
};

// Findings as an llvm::Error: a stage that cannot produce its output for reasons it states
// at source locations (emit: a construct it cannot express) returns them; the driver renders
// them (report/) and sets the exit status.
class FindingsError : public llvm::ErrorInfo<FindingsError> {
public:
  static char ID;
  explicit FindingsError(DiagList diags) : diags(std::move(diags)) {}
  void log(llvm::raw_ostream &os) const override; // the messages, one per line
  std::error_code convertToErrorCode() const override { return llvm::inconvertibleErrorCode(); }
  DiagList diags;
};

} // namespace fx

#endif // FX_IR_DIAG_H
