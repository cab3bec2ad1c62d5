// Diff.h: re-scaling, the users' daily loop (architecture.md, "Re-scaling"): what moved
// between two analyses, read back from their JSON reports.
//
// A Run is an `fxscale analyze --format json` report read back: per value its name, source
// line, range, origin, price and error bound; per finding its ID, place, source line text
// and message. read_run checks what it reads and names the place of anything wrong
// ("PATH:LINE:COL: ..."), so a corrupt, truncated or foreign file is an error, never an
// empty baseline.
//
// diff(old, now) pairs values by name (names are stable across runs: `kernel::var`,
// `Struct::field[i]`, `kernel::return`) and findings by (ID, file, the text of their source
// line, column), so a finding is followed when lines above it are added or removed; it lists
// prices moved, ranges grown or shrunk, error bounds worse, origins changed, values new and
// gone, findings new, gone and changed. Error bounds that got better are counted only.
#ifndef FX_REPORT_DIFF_H
#define FX_REPORT_DIFF_H

#include "scale/Scale.h"

#include <map>
#include <string>
#include <vector>

namespace fx::report {

struct Run {
  struct Value {
    std::string name, file;
    int line = 0;
    double lo = 0, hi = 0, price = 0, error = 0;
    bool has_exp = false; // price is 2^exp
    int exp = 0;
    bool assumed = false, dictated = false;
    std::string type; // real, int, bool
    std::string error_method; // exact, interval, taylor ("" in a report that predates it)
    int error_boxes = 1;      // the bound is the largest over that many input boxes
    int word_bits = 0;        // 32, or 64 for a double word (0: the report does not say)
  };
  struct Finding {
    std::string id, severity, file, source, message;
    int line = 0, column = 0;
    bool suppressed = false; // by an fx-allow comment, with its justification
    std::string justification;
  };
  std::string path; // where it was read from
  std::string version;
  std::vector<std::string> inputs;
  int word_bits = 32;
  std::string rounding;
  std::vector<Value> values;
  std::vector<Finding> findings;
};

// Read an analyze JSON report. False (and `error` naming the place) when the file cannot be
// read, is not JSON, or is not a complete fxscale report.
bool read_run(const std::string &path, Run &out, std::string &error);
// The same files, in any order and however spelled (./a.cpp, an absolute path, a symbolic
// link): each compared by its real path where it exists. `covers`: every file of `base` is
// among `now` (this run may add files).
bool same_files(const std::vector<std::string> &a, const std::vector<std::string> &b);
bool covers(const std::vector<std::string> &now, const std::vector<std::string> &base);
// analyze --lock FILE: the accepted prices of a run of the same sources, or of some of them
// (this run may add files; exp and price of each real value), or false and why (": ..." or
// " FILE is a run of other sources ...").
bool read_locks(const std::string &path, const std::vector<std::string> &sources, scale::Locks &locks,
                std::string &error);
bool parse_run(const std::string &text, const std::string &path, Run &out, std::string &error);
// The file is JSON with "tool": "fxscale" (a report of any version, which --accept may replace).
bool written_by_fxscale(const std::string &path);

struct Change {
  enum Kind {
    PriceMoved,
    RangeGrown,
    RangeShrunk,
    RangeMoved, // grown on one side, shrunk on the other
    ErrorWorse,
    OriginChanged,
    ValueNew,
    ValueGone,
    FindingNew,
    FindingGone,
    FindingChanged,
  } kind;
  std::string name; // the value's name, or the finding's ID
  std::string file;
  int line = 0, column = 0;
  std::string was, now; // rendered old and new (a price, a range, a bound, a message)
  double was_num = 0, now_num = 0; // price or error bound where that is what changed
};

struct DiffResult {
  std::vector<Change> changes; // in the order of Kind, then by name or place
  int values = 0, findings = 0; // in the new run
  int errors_better = 0;
  // error bounds now smaller (Change::ErrorWorse's kind): listed, not counted as a move
  std::vector<Change> better;
  int count(Change::Kind k) const;
  bool empty() const { return changes.empty(); }
};

DiffResult diff(const Run &old, const Run &now);
// Text: one section per kind, array cells with the same change folded into one line.
std::string diff_text(const DiffResult &d, const Run &old, const Run &now);
// JSON: {"tool", "version", "old", "new", "changes": [{kind, name, file, line, was, now,
// ...}], "summary": {per kind a count}}.
std::string diff_json(const DiffResult &d, const Run &old, const Run &now);
const char *kind_name(Change::Kind k);

} // namespace fx::report

#endif // FX_REPORT_DIFF_H
