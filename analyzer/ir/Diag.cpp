// Diag.cpp: the finding table's accessors and the stable output order.
#include "ir/Diag.h"

#include "llvm/Support/raw_ostream.h"

#include <algorithm>
#include <tuple>

namespace fx {

const char *finding_name(FindingId id) {
  switch (id) {
#define FX_FINDING(E, ID, SEV, DOC) case FindingId::E: return ID;
#include "ir/Findings.def"
  }
  return "fx-unknown";
}

Severity default_severity(FindingId id) {
  switch (id) {
#define FX_FINDING(E, ID, SEV, DOC) case FindingId::E: return Severity::SEV;
#include "ir/Findings.def"
  }
  return Severity::Error;
}

const char *finding_doc(FindingId id) {
  switch (id) {
#define FX_FINDING(E, ID, SEV, DOC) case FindingId::E: return DOC;
#include "ir/Findings.def"
  }
  return "";
}

void DiagList::sort() {
  std::stable_sort(items.begin(), items.end(), [](const Diag &a, const Diag &b) {
    return std::make_tuple(a.loc.file, a.loc.line, a.loc.col, int(a.id), a.message) <
           std::make_tuple(b.loc.file, b.loc.line, b.loc.col, int(b.id), b.message);
  });
  // The same finding from two analysis contexts (a helper inlined twice) is reported once.
  items.erase(std::unique(items.begin(), items.end(),
                          [](const Diag &a, const Diag &b) {
                            return a.id == b.id && a.loc.file == b.loc.file &&
                                   a.loc.line == b.loc.line && a.loc.col == b.loc.col &&
                                   a.message == b.message;
                          }),
              items.end());
}

char FindingsError::ID = 0;

void FindingsError::log(llvm::raw_ostream &os) const {
  for (size_t i = 0; i < diags.items.size(); ++i)
    os << (i ? "\n" : "") << finding_name(diags.items[i].id) << ": " << diags.items[i].message;
}

} // namespace fx
