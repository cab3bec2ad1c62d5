// Diag.h: one finding (or note) of any stage, as a record. Rendering (text through
// Clang's DiagnosticsEngine, JSON, SARIF) lives in analyzer/report; every stage only
// appends records here, so the same findings come out in every format.
#ifndef FX_IR_DIAG_H
#define FX_IR_DIAG_H

#include "ir/IR.h"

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

} // namespace fx

#endif // FX_IR_DIAG_H
