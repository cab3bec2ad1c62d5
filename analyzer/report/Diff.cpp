// Diff.cpp: reading analyze reports back and comparing two of them (Diff.h).
#include "report/Diff.h"
#include "report/Report.h"
#include "ir/IR.h"

#include <llvm/ADT/StringExtras.h>
#include <llvm/Support/Error.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/JSON.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Path.h>
#include <llvm/Support/Regex.h>
#include <llvm/Support/raw_ostream.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <tuple>

namespace fx::report {
namespace js = llvm::json;

namespace {

// 1-based line and column of byte `off` in `text`.
std::pair<int, int> line_col(const std::string &text, size_t off) {
  int line = 1, col = 1;
  for (size_t i = 0; i < off && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

class Reader {
public:
  Reader(const std::string &text, const std::string &path, std::string &error)
      : text_(text), path_(path), error_(error) {}

  // An error at the first place `needle` occurs at or after `from` (the start of the file
  // when it does not occur).
  bool fail(const std::string &msg, const std::string &needle = "", size_t from = 0) {
    size_t off = needle.empty() ? std::string::npos : text_.find(needle, from);
    auto [l, c] = line_col(text_, off == std::string::npos ? 0 : off);
    error_ = path_ + ":" + std::to_string(l) + ":" + std::to_string(c) + ": " + msg;
    return false;
  }
  // Where the entry of value `name` starts (to place errors in it).
  size_t value_at(const std::string &name) const {
    std::string quoted;
    llvm::raw_string_ostream os(quoted);
    os << js::Value(name);
    os.flush();
    const size_t q = text_.find("\"name\": " + quoted);
    return q == std::string::npos ? 0 : q;
  }

private:
  const std::string &text_, &path_;
  std::string &error_;
};

bool number_of(const js::Value *v, double &out) {
  if (!v)
    return false;
  if (auto d = v->getAsNumber()) {
    out = *d;
    return true;
  }
  if (auto s = v->getAsString()) { // JSON has no infinity: the report writes "inf" / "-inf"
    if (*s == "inf" || *s == "-inf") {
      out = *s == "inf" ? HUGE_VAL : -HUGE_VAL;
      return true;
    }
  }
  return false;
}

std::string price_text(const Run::Value &v) {
  if (v.price == 0)
    return "none";
  return v.has_exp ? "2^" + std::to_string(v.exp) : num(v.price);
}

std::string range_text(double lo, double hi) { return "[" + num(lo) + ", " + num(hi) + "]"; }

// The base name of an array cell: `S::a[1][2]` -> `S::a`.
std::string base_of(const std::string &name) {
  const size_t b = name.find('[');
  return b == std::string::npos ? name : name.substr(0, b);
}

} // namespace

bool parse_run(const std::string &text, const std::string &path, Run &out, std::string &error) {
  Reader rd(text, path, error);
  out = Run();
  out.path = path;
  if (text.empty())
    return rd.fail("empty file: not an fxscale analyze report");
  llvm::Expected<js::Value> parsed = js::parse(text);
  if (!parsed) {
    // llvm::json says "[LINE:COL, byte=N]: what"; say it the way compilers do.
    std::string msg = llvm::toString(parsed.takeError());
    llvm::SmallVector<llvm::StringRef, 4> m;
    if (llvm::Regex("^\\[([0-9]+):([0-9]+), byte=[0-9]+\\]: (.*)$").match(msg, &m))
      error = path + ":" + m[1].str() + ":" + std::to_string(std::max(1, std::stoi(m[2].str()))) + ": not valid JSON: " + m[3].str() +
              " (a truncated or edited report?)";
    else
      error = path + ": not valid JSON: " + msg;
    return false;
  }
  const js::Object *root = parsed->getAsObject();
  if (!root)
    return rd.fail("not an fxscale analyze report (the top level is not an object)");
  const auto tool = root->getString("tool");
  if (!tool || *tool != "fxscale")
    return rd.fail("not an fxscale analyze report (no \"tool\": \"fxscale\")", "\"tool\"");
  const auto version = root->getString("version");
  if (!version)
    return rd.fail("an fxscale report without a version (written before fxscale 0.16): "
                   "analyse again and accept the new run");
  out.version = version->str();
  if (const js::Array *ins = root->getArray("inputs"))
    for (const js::Value &f : *ins)
      if (auto s = f.getAsString())
        out.inputs.push_back(s->str());
  if (auto wb = root->getInteger("word_bits"))
    out.word_bits = static_cast<int>(*wb);
  if (auto r = root->getString("rounding"))
    out.rounding = r->str();
  const js::Array *values = root->getArray("values");
  if (!values)
    return rd.fail("an fxscale report without \"values\": is this an analyze --format json report?");
  for (const js::Value &vv : *values) {
    const js::Object *o = vv.getAsObject();
    const size_t at = out.values.empty() ? 0 : rd.value_at(out.values.back().name);
    if (!o)
      return rd.fail("a value entry that is not an object", "\"values\"", at);
    Run::Value v;
    const auto name = o->getString("name");
    if (!name || name->empty())
      return rd.fail("a value without a name", "{", at + 1);
    v.name = name->str();
    const size_t here = rd.value_at(v.name);
    const js::Array *range = o->getArray("range");
    if (!range || range->size() != 2 || !number_of(&(*range)[0], v.lo) || !number_of(&(*range)[1], v.hi) ||
        !(v.lo <= v.hi))
      return rd.fail("value '" + v.name + "': \"range\" is not [lo, hi] with lo <= hi", "\"range\"", here);
    if (!number_of(o->get("price"), v.price) || !(v.price >= 0))
      return rd.fail("value '" + v.name + "': \"price\" is missing or not a number >= 0", "\"price\"", here);
    if (!number_of(o->get("error"), v.error) || !(v.error >= 0))
      return rd.fail("value '" + v.name + "': \"error\" is missing or not a number >= 0", "\"error\"", here);
    if (auto e = o->getInteger("exp")) {
      v.has_exp = true;
      v.exp = static_cast<int>(*e);
      if (std::ldexp(1.0, v.exp) != v.price)
        return rd.fail("value '" + v.name + "': \"exp\" " + std::to_string(v.exp) + " is not the log2 of its price",
                       "\"exp\"", here);
    }
    const auto origin = o->getString("origin");
    if (!origin || (*origin != "proven" && *origin != "assumed"))
      return rd.fail("value '" + v.name + "': \"origin\" is not proven or assumed", "\"origin\"", here);
    v.assumed = *origin == "assumed";
    v.dictated = o->getBoolean("dictated").getValueOr(false);
    if (auto t = o->getString("type"))
      v.type = t->str();
    if (auto em = o->getString("error_method")) {
      if (*em != "exact" && *em != "interval" && *em != "taylor")
        return rd.fail("value '" + v.name + "': \"error_method\" is not exact, interval or taylor",
                       "\"error_method\"", here);
      v.error_method = em->str();
    }
    if (auto wb = o->getInteger("word_bits"))
      v.word_bits = static_cast<int>(*wb);
    if (auto b = o->getInteger("error_boxes")) {
      if (*b < 1)
        return rd.fail("value '" + v.name + "': \"error_boxes\" is below 1", "\"error_boxes\"", here);
      v.error_boxes = static_cast<int>(*b);
    }
    if (auto f = o->getString("file"))
      v.file = f->str();
    if (auto l = o->getInteger("line"))
      v.line = static_cast<int>(*l);
    if (!out.values.empty() && !ir::natural_less(out.values.back().name, v.name))
      return rd.fail("value '" + v.name + "' is out of order or listed twice (an edited report?)", "\"name\"",
                     here);
    out.values.push_back(std::move(v));
  }
  const js::Array *diags = root->getArray("diagnostics");
  if (!diags)
    return rd.fail("an fxscale report without \"diagnostics\" (a truncated report?)");
  for (const js::Value &dv : *diags) {
    const js::Object *o = dv.getAsObject();
    Run::Finding f;
    const auto id = o ? o->getString("id") : llvm::None;
    const auto msg = o ? o->getString("message") : llvm::None;
    if (!id || !msg)
      return rd.fail("a diagnostic without \"id\" or \"message\"", "\"diagnostics\"");
    f.id = id->str();
    f.message = msg->str();
    if (auto s = o->getString("severity"))
      f.severity = s->str();
    if (auto s = o->getString("file"))
      f.file = s->str();
    f.suppressed = o->getBoolean("suppressed").getValueOr(false);
    if (auto s = o->getString("justification"))
      f.justification = s->str();
    if (auto s = o->getString("source"))
      f.source = s->str();
    if (auto l = o->getInteger("line"))
      f.line = static_cast<int>(*l);
    if (auto c = o->getInteger("column"))
      f.column = static_cast<int>(*c);
    out.findings.push_back(std::move(f));
  }
  if (!root->getObject("summary"))
    return rd.fail("an fxscale report without \"summary\" (a truncated report?)");
  return true;
}

bool read_run(const std::string &path, Run &out, std::string &error) {
  auto buf = llvm::MemoryBuffer::getFile(path, /*IsText=*/true);
  if (!buf) {
    error = path + ": cannot read: " + buf.getError().message();
    return false;
  }
  return parse_run((*buf)->getBuffer().str(), path, out, error);
}

bool written_by_fxscale(const std::string &path) {
  auto buf = llvm::MemoryBuffer::getFile(path, /*IsText=*/true);
  if (!buf)
    return false;
  llvm::Expected<js::Value> v = js::parse((*buf)->getBuffer());
  if (!v) {
    llvm::consumeError(v.takeError());
    return false;
  }
  const js::Object *o = v->getAsObject();
  return o && o->getString("tool") == llvm::Optional<llvm::StringRef>("fxscale");
}

int DiffResult::count(Change::Kind k) const {
  return static_cast<int>(std::count_if(changes.begin(), changes.end(), [&](const Change &c) { return c.kind == k; }));
}

const char *kind_name(Change::Kind k) {
  switch (k) {
  case Change::PriceMoved: return "price";
  case Change::RangeGrown: return "range-grown";
  case Change::RangeShrunk: return "range-shrunk";
  case Change::RangeMoved: return "range-moved";
  case Change::ErrorWorse: return "error-worse";
  case Change::OriginChanged: return "origin";
  case Change::ValueNew: return "value-new";
  case Change::ValueGone: return "value-gone";
  case Change::FindingNew: return "finding-new";
  case Change::FindingGone: return "finding-gone";
  case Change::FindingChanged: return "finding-changed";
  }
  return "?";
}

DiffResult diff(const Run &old, const Run &now) {
  DiffResult d;
  d.values = static_cast<int>(now.values.size());
  d.findings = static_cast<int>(now.findings.size());
  std::map<std::string, const Run::Value *> before;
  for (const Run::Value &v : old.values)
    before[v.name] = &v;
  std::vector<Change> by_kind[Change::FindingChanged + 1];
  auto add = [&](Change::Kind k, const Run::Value &v, std::string was, std::string is) {
    Change c{k, v.name, v.file, v.line, 0, std::move(was), std::move(is)};
    by_kind[k].push_back(std::move(c));
    return &by_kind[k].back();
  };
  std::map<std::string, bool> seen;
  for (const Run::Value &v : now.values) {
    auto it = before.find(v.name);
    if (it == before.end()) {
      add(Change::ValueNew, v, "", range_text(v.lo, v.hi) + " at " + price_text(v));
      continue;
    }
    seen[v.name] = true;
    const Run::Value &o = *it->second;
    if (o.price != v.price || o.dictated != v.dictated) {
      Change *c = add(Change::PriceMoved, v, price_text(o) + (o.dictated ? " (dictated)" : ""),
                      price_text(v) + (v.dictated ? " (dictated)" : ""));
      c->was_num = o.price;
      c->now_num = v.price;
    }
    if (o.lo != v.lo || o.hi != v.hi) {
      const bool grows = v.lo < o.lo || v.hi > o.hi, shrinks = v.lo > o.lo || v.hi < o.hi;
      add(grows && shrinks ? Change::RangeMoved : grows ? Change::RangeGrown : Change::RangeShrunk, v,
          range_text(o.lo, o.hi), range_text(v.lo, v.hi));
    }
    if (v.error > o.error) {
      Change *c = add(Change::ErrorWorse, v, num(o.error), num(v.error));
      c->was_num = o.error;
      c->now_num = v.error;
    } else if (v.error < o.error) {
      ++d.errors_better;
      Change c{Change::ErrorWorse, v.name, v.file, v.line, 0, num(o.error), num(v.error)};
      c.was_num = o.error;
      c.now_num = v.error;
      d.better.push_back(std::move(c));
    }
    if (o.assumed != v.assumed)
      add(Change::OriginChanged, v, o.assumed ? "assumed" : "proven", v.assumed ? "assumed" : "proven");
  }
  for (const Run::Value &o : old.values)
    if (!seen.count(o.name))
      add(Change::ValueGone, o, range_text(o.lo, o.hi) + " at " + price_text(o), "");

  // Findings: paired by (ID, file, source line text, column), in order among equals.
  using Key = std::tuple<std::string, std::string, std::string, int>;
  auto key = [](const Run::Finding &f) {
    return Key{f.id, f.file, f.source.empty() ? std::to_string(f.line) : f.source, f.column};
  };
  std::map<Key, std::vector<const Run::Finding *>> was;
  for (const Run::Finding &f : old.findings)
    was[key(f)].push_back(&f);
  std::map<Key, size_t> used;
  auto finding = [&](Change::Kind k, const Run::Finding &f, std::string a, std::string b) {
    by_kind[k].push_back(Change{k, f.id, f.file, f.line, f.column, std::move(a), std::move(b)});
  };
  for (const Run::Finding &f : now.findings) {
    const Key k = key(f);
    auto it = was.find(k);
    size_t &u = used[k];
    if (it == was.end() || u >= it->second.size()) {
      finding(Change::FindingNew, f, "", f.severity + ": " + f.message);
      continue;
    }
    const Run::Finding &o = *it->second[u++];
    if (o.message != f.message || o.severity != f.severity)
      finding(Change::FindingChanged, f, o.severity + ": " + o.message, f.severity + ": " + f.message);
  }
  for (auto &[k, list] : was)
    for (size_t i = used[k]; i < list.size(); ++i)
      finding(Change::FindingGone, *list[i], list[i]->severity + ": " + list[i]->message, "");
  for (auto &v : by_kind) {
    if (&v - by_kind >= Change::FindingNew) // findings in the order of their place
      std::stable_sort(v.begin(), v.end(), [](const Change &a, const Change &b) {
        return std::tie(a.file, a.line, a.column) < std::tie(b.file, b.line, b.column);
      });
    for (Change &c : v)
      d.changes.push_back(std::move(c));
  }
  return d;
}

namespace {
const char *section_title(Change::Kind k) {
  switch (k) {
  case Change::PriceMoved: return "prices moved";
  case Change::RangeGrown: return "ranges grown";
  case Change::RangeShrunk: return "ranges shrunk";
  case Change::RangeMoved: return "ranges moved"; // grown on one side, shrunk on the other
  case Change::ErrorWorse: return "error bounds worse";
  case Change::OriginChanged: return "origin changed (proven / assumed)";
  case Change::ValueNew: return "values new";
  case Change::ValueGone: return "values gone";
  case Change::FindingNew: return "findings new";
  case Change::FindingGone: return "findings gone";
  case Change::FindingChanged: return "findings changed";
  }
  return "?";
}

std::string place(const Change &c) {
  if (c.file.empty())
    return "";
  return c.file + ":" + std::to_string(c.line) + (c.column > 0 ? ":" + std::to_string(c.column) : "") + ": ";
}
} // namespace

std::string diff_text(const DiffResult &d, const Run &old, const Run &now) {
  std::string out = "fxscale diff: " + old.path + " -> " + now.path + "\n";
  if (old.version != now.version)
    out += "note: the runs are of different fxscale versions (" + old.version + ", " + now.version +
           "): some changes may come from the tool, not the source\n";
  if (d.empty())
    return out + "no change: " + std::to_string(d.values) + (d.values == 1 ? " value and " : " values and ") +
           std::to_string(d.findings) + (d.findings == 1 ? " finding" : " findings") + " as before\n";
  // the changes, then the error bounds that got better (listed, not counted as a move)
  std::vector<Change> all = d.changes;
  const size_t moved = all.size();
  all.insert(all.end(), d.better.begin(), d.better.end());
  size_t i = 0;
  while (i < all.size()) {
    const Change::Kind k = all[i].kind;
    size_t end = i;
    while (end < all.size() && all[end].kind == k && (end < moved) == (i < moved))
      ++end;
    const bool is_value = k < Change::FindingNew;
    out += std::string(i >= moved ? "error bounds better" : section_title(k)) + " (" + std::to_string(end - i) +
           (is_value ? (end - i == 1 ? " value" : " values") : "") + "):\n";
    while (i < end) {
      const Change &c = all[i];
      // Fold the cells of one array that changed alike into one line.
      size_t j = i + 1;
      if (is_value)
        while (j < end && base_of(all[j].name) == base_of(c.name) && all[j].was == c.was && all[j].now == c.now &&
               base_of(c.name) != c.name)
          ++j;
      const std::string name = j - i > 1 ? base_of(c.name) + "[...] (" + std::to_string(j - i) + " cells)" : c.name;
      if (is_value) {
        out += "  " + place(c) + name + ": ";
        if (k == Change::ValueNew)
          out += c.now;
        else if (k == Change::ValueGone)
          out += c.was;
        else
          out += c.was + " -> " + c.now;
      } else {
        out += "  " + place(c) + (k == Change::FindingGone ? c.was : c.now) + " [" + c.name + "]";
        if (k == Change::FindingChanged)
          out += "\n    was: " + c.was;
      }
      out += "\n";
      i = j;
    }
  }
  out += "summary:";
  const char *sep = " ";
  for (int k = Change::PriceMoved; k <= Change::FindingChanged; ++k) {
    const int n = d.count(static_cast<Change::Kind>(k));
    if (n == 0)
      continue;
    std::string title = section_title(static_cast<Change::Kind>(k));
    if (n == 1) // "1 price moved", "1 error bound worse"
      for (const char *w : {"prices", "ranges", "bounds", "values", "findings"})
        if (const size_t at = title.find(w); at != std::string::npos) {
          title.erase(at + std::strlen(w) - 1, 1);
          break;
        }
    out += sep + std::to_string(n) + " " + title;
    sep = ", ";
  }
  if (d.errors_better > 0)
    out += std::string(sep) + std::to_string(d.errors_better) +
           (d.errors_better == 1 ? " error bound better" : " error bounds better");
  return out + "\n";
}

std::string diff_json(const DiffResult &d, const Run &old, const Run &now) {
  js::Array changes;
  for (const Change &c : d.changes) {
    js::Object o{{"kind", kind_name(c.kind)}, {"file", c.file}, {"line", c.line}};
    if (c.kind < Change::FindingNew)
      o["name"] = c.name;
    else {
      o["id"] = c.name;
      o["column"] = c.column;
    }
    if (!c.was.empty())
      o["was"] = c.was;
    if (!c.now.empty())
      o["now"] = c.now;
    if (c.kind == Change::PriceMoved || c.kind == Change::ErrorWorse) {
      o[c.kind == Change::PriceMoved ? "price_was" : "error_was"] = c.was_num;
      o[c.kind == Change::PriceMoved ? "price_now" : "error_now"] = c.now_num;
    }
    changes.push_back(std::move(o));
  }
  js::Array better; // smaller error bounds: not a move, listed apart from the changes
  for (const Change &c : d.better)
    better.push_back(js::Object{{"kind", "error-better"},
                                {"name", c.name},
                                {"file", c.file},
                                {"line", c.line},
                                {"was", c.was},
                                {"now", c.now},
                                {"error_was", c.was_num},
                                {"error_now", c.now_num}});
  // errors_better: the count's first spelling, kept for the reports that read it
  js::Object summary{{"values", d.values},
                     {"findings", d.findings},
                     {"errors_better", d.errors_better},
                     {"error-better", d.errors_better}};
  for (int k = Change::PriceMoved; k <= Change::FindingChanged; ++k)
    summary[kind_name(static_cast<Change::Kind>(k))] = d.count(static_cast<Change::Kind>(k));
  js::Object root{{"tool", "fxscale"},
                  {"version", FX_VERSION},
                  {"old", js::Object{{"path", old.path}, {"version", old.version}}},
                  {"new", js::Object{{"path", now.path}, {"version", now.version}}},
                  {"changes", std::move(changes)},
                  {"better", std::move(better)},
                  {"summary", std::move(summary)}};
  std::string out;
  llvm::raw_string_ostream os(out);
  os << llvm::formatv("{0:2}", js::Value(std::move(root)));
  os.flush();
  return out + "\n";
}

namespace {
std::set<std::string> canonical(const std::vector<std::string> &files) {
  std::set<std::string> out;
  for (const std::string &f : files) {
    llvm::SmallString<256> p(f), real;
    if (!llvm::sys::fs::real_path(p, real)) {
      out.insert(std::string(real.str()));
      continue;
    }
    llvm::sys::fs::make_absolute(p);
    llvm::sys::path::remove_dots(p, /*remove_dot_dot=*/true);
    out.insert(std::string(p.str()));
  }
  return out;
}
} // namespace

bool same_files(const std::vector<std::string> &a, const std::vector<std::string> &b) {
  return canonical(a) == canonical(b);
}

bool covers(const std::vector<std::string> &now, const std::vector<std::string> &base) {
  const std::set<std::string> n = canonical(now), b = canonical(base);
  return std::includes(n.begin(), n.end(), b.begin(), b.end());
}

bool read_locks(const std::string &path, const std::vector<std::string> &sources, scale::Locks &locks,
                std::string &error) {
  Run run;
  if (!read_run(path, run, error)) {
    error = ": " + error;
    return false;
  }
  if (!covers(sources, run.inputs)) {
    error = " " + path + " is a run of other sources (" + llvm::join(run.inputs, ", ") + "); this run analyses " +
            llvm::join(sources, ", ");
    return false;
  }
  for (const Run::Value &v : run.values)
    if (v.type == "real" && v.has_exp && v.price > 0)
      locks[v.name] = {v.price, v.word_bits};
  return true;
}

} // namespace fx::report
