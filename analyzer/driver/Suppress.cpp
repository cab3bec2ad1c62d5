// Suppress.cpp: see Suppress.h.
#include "driver/Suppress.h"

#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace fx::driver {
namespace {

struct Allow {
  std::string id, reason;
  unsigned line = 0, col = 0; // of the comment's "fx-allow"
  unsigned target = 0;        // the line it applies to
  bool used = false;
};

// The fx-allow comments of one file.
std::vector<Allow> scan(const std::string &path) {
  std::vector<Allow> out;
  std::ifstream in(path);
  std::string text;
  unsigned n = 0;
  while (std::getline(in, text)) {
    ++n;
    // The comment must begin with it: `// fx-allow(ID): reason` (prose that mentions fx-allow
    // further into a comment is not one).
    const size_t open = std::min(text.find("//"), text.find("/*"));
    if (open == std::string::npos)
      continue;
    const size_t at = text.find_first_not_of(" \t", open + 2);
    if (at == std::string::npos || text.compare(at, 9, "fx-allow(") != 0)
      continue;
    Allow a;
    a.line = n;
    a.col = static_cast<unsigned>(at + 1);
    const size_t close = text.find(')', at);
    a.id = close == std::string::npos ? "" : text.substr(at + 9, close - at - 9);
    if (close != std::string::npos && close + 1 < text.size() && text[close + 1] == ':') {
      std::string r = text.substr(close + 2);
      const size_t end = r.find("*/");
      if (end != std::string::npos)
        r = r.substr(0, end);
      const size_t b = r.find_first_not_of(" \t"), e = r.find_last_not_of(" \t\r");
      a.reason = b == std::string::npos ? "" : r.substr(b, e - b + 1);
    }
    const bool alone = text.find_first_not_of(" \t") == open;
    a.target = alone ? n + 1 : n;
    out.push_back(a);
  }
  return out;
}

bool known(const std::string &id) {
#define FX_FINDING(E, ID, SEV, DOC)                                                                                    \
  if (id == ID)                                                                                                        \
    return true;
#include "ir/Findings.def"
  return false;
}

std::string all_ids() {
  std::string s;
#define FX_FINDING(E, ID, SEV, DOC) s += std::string(" ") + ID;
#include "ir/Findings.def"
  return s;
}

} // namespace

int apply_suppressions(const ir::Module &m, DiagList &diags, bool &malformed) {
  malformed = false;
  std::map<int, std::vector<Allow>> allows; // file index -> comments
  for (size_t f = 0; f < m.files.size(); ++f) {
    std::vector<Allow> a = scan(m.files[f]);
    if (!a.empty())
      allows[static_cast<int>(f)] = std::move(a);
  }
  if (allows.empty())
    return 0;
  int marked = 0;
  std::vector<Diag> added;
  for (Diag &d : diags.items) {
    auto it = allows.find(d.loc.file);
    if (it == allows.end() || d.severity == Severity::Note)
      continue;
    for (Allow &a : it->second) {
      if (a.target != d.loc.line || a.id != finding_name(d.id) || a.reason.empty())
        continue;
      a.used = true;
      if (d.severity == Severity::Error) {
        Diag e;
        e.id = FindingId::Annotation;
        e.severity = Severity::Error;
        e.loc = {d.loc.file, a.line, a.col};
        e.message = "fx-allow(" + a.id + ") cannot suppress an error-level finding: the code would be wrong; the " +
                    "finding stands (fix the ranges or the algorithm)";
        added.push_back(e);
        continue;
      }
      d.suppressed = true;
      d.justification = a.reason;
      ++marked;
    }
  }
  for (auto &[file, list] : allows)
    for (const Allow &a : list) {
      Diag e;
      e.id = FindingId::Annotation;
      e.loc = {file, a.line, a.col};
      e.severity = Severity::Error;
      if (!known(a.id)) {
        e.message = "fx-allow(" + a.id + "): no such finding (fxscale's findings:" + all_ids() + ")";
        malformed = true;
      } else if (a.reason.empty()) {
        e.message = "fx-allow(" + a.id + ") needs a reason: `fx-allow(" + a.id + "): why this is acceptable`";
        malformed = true;
      } else if (!a.used) {
        e.severity = Severity::Warning;
        e.message = "fx-allow(" + a.id + ") suppresses nothing: no " + a.id + " finding on line " +
                    std::to_string(a.target);
      } else
        continue;
      added.push_back(e);
    }
  for (Diag &e : added)
    diags.items.push_back(std::move(e));
  return marked;
}

} // namespace fx::driver
