// Html.cpp: see Html.h.
#include "report/Html.h"

#include <llvm/Support/JSON.h>
#include <llvm/Support/MemoryBuffer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace fx::report {
namespace {

std::string esc(const std::string &s) {
  std::string o;
  for (char c : s) {
    switch (c) {
    case '&': o += "&amp;"; break;
    case '<': o += "&lt;"; break;
    case '>': o += "&gt;"; break;
    case '"': o += "&quot;"; break;
    default: o += c;
    }
  }
  return o;
}
std::string g(double v, int digits = 6) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}
std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f%%", std::clamp(v, 0.0, 100.0));
  return b;
}

std::vector<std::string> split_csv(const std::string &line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
bool number(const std::string &s, double &v) {
  char *end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == 0 && std::isfinite(v);
}
// The column (1-based) where field i of a CSV line starts.
int column_of(const std::string &line, size_t field) {
  int col = 1;
  for (size_t i = 0, f = 0; i < line.size() && f < field; ++i, ++col)
    if (line[i] == ',')
      ++f;
  return col;
}

// Fields [from, end) of CSV line `n` as finite numbers; else `error` names FILE:LINE:COL.
bool numbers(const std::string &path, int n, const std::string &line, const std::vector<std::string> &c, size_t from,
             std::vector<double> &out, std::string &error) {
  out.clear();
  for (size_t i = from; i < c.size(); ++i) {
    double v = 0;
    if (!number(c[i], v)) {
      error = path + ":" + std::to_string(n) + ":" + std::to_string(column_of(line, i)) + ": '" + c[i] +
              "' is not a finite number";
      return false;
    }
    out.push_back(v);
  }
  return true;
}

const char *kStyle = R"(body{font:14px/1.4 system-ui,sans-serif;margin:2em;color:#222}
h1{font-size:1.5em}h2{font-size:1.2em;margin-top:2em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:0.5em 0}td,th{padding:2px 8px;border-bottom:1px solid #eee;text-align:left;vertical-align:top}
th{background:#f4f4f4}td.num{text-align:right;font-variant-numeric:tabular-nums}
.bar{position:relative;width:320px;height:14px;background:#fafafa;border:1px solid #ddd}
.bar span{position:absolute;top:0;height:100%}
.word{background:#e3ecf7}.range{background:#4a7fc1}.obs{background:#e07b00;width:2px !important}
.budget{position:relative;width:480px;height:18px;background:#f3f3f3;border:1px solid #ccc}
.budget .used{position:absolute;top:0;left:0;height:100%;background:#4a9a5a}.budget .used.over{background:#c0392b}
.sev-error{color:#b00020;font-weight:bold}.sev-warning{color:#9a6700}.sev-note{color:#555}
pre{margin:0;font-size:12px;background:#f7f7f7;padding:2px 4px}.legend span{display:inline-block;margin-right:1em}
.muted{color:#777}.axis{font-size:11px;fill:#555}tr.outside{background:#fde8e8})";

} // namespace

bool read_observed_csv(const std::string &path, HtmlInput &in, std::string &error) {
  std::ifstream f(path);
  if (!f) {
    error = path + ": cannot read";
    return false;
  }
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    if (n == 1) {
      if (line != "name,lo,hi" && line != "name,lo,hi\r") {
        error = path + ":1:1: expected the header 'name,lo,hi'";
        return false;
      }
      continue;
    }
    if (line.empty())
      continue;
    const std::vector<std::string> c = split_csv(line);
    if (c.size() != 3) {
      error = path + ":" + std::to_string(n) + ":1: expected 3 fields (name,lo,hi), found " + std::to_string(c.size());
      return false;
    }
    std::vector<double> v;
    if (!numbers(path, n, line, c, 1, v, error))
      return false;
    const double lo = v[0], hi = v[1];
    if (lo > hi) {
      error = path + ":" + std::to_string(n) + ":1: lo " + c[1] + " is above hi " + c[2];
      return false;
    }
    in.observed[c[0]] = {lo, hi};
  }
  if (n == 0) {
    error = path + ":1:1: empty (expected the header 'name,lo,hi')";
    return false;
  }
  in.observed_source = path;
  return true;
}

bool read_series_csv(const std::string &path, HtmlInput &in, std::string &error) {
  std::ifstream f(path);
  if (!f) {
    error = path + ": cannot read";
    return false;
  }
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    if (line.empty())
      continue;
    const std::vector<std::string> c = split_csv(line);
    if (in.series_columns.empty()) {
      if (c.size() < 2) {
        error = path + ":" + std::to_string(n) + ":1: the header needs an x column and at least one series";
        return false;
      }
      in.series_columns = c;
      continue;
    }
    if (c.size() != in.series_columns.size()) {
      error = path + ":" + std::to_string(n) + ":1: " + std::to_string(c.size()) + " fields, the header has " +
              std::to_string(in.series_columns.size());
      return false;
    }
    std::vector<double> row;
    if (!numbers(path, n, line, c, 0, row, error))
      return false;
    in.series_rows.push_back(std::move(row));
  }
  if (in.series_columns.empty()) {
    error = path + ":1:1: empty (expected a header x,series...)";
    return false;
  }
  if (in.series_rows.empty()) {
    error = path + ":2:1: a header and no rows: nothing to draw";
    return false;
  }
  return true;
}

bool read_cost_json(const std::string &path, const std::map<std::string, double> &frames, HtmlInput &in,
                    std::string &error) {
  auto buf = llvm::MemoryBuffer::getFile(path);
  if (!buf) {
    error = path + ": cannot read";
    return false;
  }
  llvm::Expected<llvm::json::Value> v = llvm::json::parse((*buf)->getBuffer());
  if (!v) {
    error = path + ": not JSON: " + llvm::toString(v.takeError());
    return false;
  }
  const llvm::json::Object *o = v->getAsObject();
  const llvm::json::Array *fns = o ? o->getArray("functions") : nullptr;
  if (!fns) {
    error = path + ": not an `fxscale cost --format json` report (no \"functions\")";
    return false;
  }
  if (auto t = o->getString("target"))
    in.cost_target = t->str();
  in.clock_hz = o->getNumber("clock_hz").getValueOr(0);
  std::map<std::string, double> left = frames;
  for (const llvm::json::Value &fv : *fns) {
    const llvm::json::Object *fo = fv.getAsObject();
    auto name = fo ? fo->getString("name") : llvm::None;
    auto cyc = fo ? fo->getNumber("cycles") : llvm::None;
    if (!name || !cyc) {
      error = path + ": a function without \"name\" or \"cycles\"";
      return false;
    }
    auto fr = frames.find(name->str());
    if (fr == frames.end())
      continue;
    in.budgets.push_back({name->str(), *cyc, fr->second});
    left.erase(name->str());
  }
  if (!left.empty()) {
    error = "--frame " + left.begin()->first + ": no such function in " + path;
    return false;
  }
  if (!in.budgets.empty() && in.clock_hz <= 0) {
    error = path + ": the target gives no clock_hz, so cycles have no time";
    return false;
  }
  return true;
}

std::string html(const HtmlInput &in) {
  std::ostringstream o;
  const Run &r = in.run;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">" << kHtmlGenerator << " " << esc(r.version)
    << "\"><title>" << esc(in.title)
    << "</title>\n<style>" << kStyle << "</style></head><body>\n<h1>" << esc(in.title) << "</h1>\n"
    << "<p class=\"muted\" id=\"meta\">fxscale " << esc(r.version) << " &middot; " << r.word_bits
    << "-bit words, rounding " << esc(r.rounding) << " &middot; inputs:";
  for (const std::string &s : r.inputs)
    o << " <code>" << esc(s) << "</code>";
  o << " &middot; " << r.values.size() << (r.values.size() == 1 ? " value, " : " values, ") << r.findings.size()
    << (r.findings.size() == 1 ? " finding" : " findings") << "</p>\n";

  // ---- values ----
  double emin = 0, emax = 0;
  bool first = true;
  auto mag = [](double lo, double hi) { return std::max(std::fabs(lo), std::fabs(hi)); };
  for (const Run::Value &v : r.values) {
    if (v.type != "real" || !(v.price > 0))
      continue;
    const double e = std::log2(v.price), m = mag(v.lo, v.hi);
    const double top = m > 0 ? std::log2(m) : e;
    emin = first ? e : std::min(emin, e);
    emax = first ? std::max(top, e + r.word_bits - 1) : std::max({emax, top, e + r.word_bits - 1});
    first = false;
  }
  if (emax <= emin)
    emax = emin + 1;
  auto x = [&](double e) { return 100.0 * (e - emin) / (emax - emin); };
  o << "<h2>Values</h2>\n<section id=\"values\"><p>Bars on a log<sub>2</sub> scale from 2<sup>" << g(std::floor(emin), 4)
    << "</sup> to 2<sup>" << g(std::ceil(emax), 4)
    << "</sup>: light, the word at the value's price (its LSB to its top bit); dark, the bits its static range "
       "uses; orange, the largest observed magnitude"
    << (in.observed_source.empty() ? " (no run supplied one)" : " (" + esc(in.observed_source) + ")") << ".</p>\n"
    << "<table><tr><th>value</th><th>where</th><th>static range</th><th>observed</th><th>price</th>"
       "<th>error bound</th><th>bound by</th><th>bits</th></tr>\n";
  for (const Run::Value &v : r.values) {
    const bool real = v.type == "real" && v.price > 0;
    auto ob = in.observed.find(v.name);
    // outside by more than decimal printing can explain (a relative 1e-12)
    const double slack = 1e-12 * std::max(std::fabs(v.lo), std::fabs(v.hi));
    const bool outside = ob != in.observed.end() && (ob->second.first < v.lo - slack || ob->second.second > v.hi + slack);
    o << "<tr data-value=\"" << esc(v.name) << "\"" << (outside ? " class=\"outside\"" : "") << "><td><code>"
      << esc(v.name) << "</code>"
      << (v.assumed ? " <span class=\"muted\">(assumed)</span>" : "") << "</td><td>" << esc(v.file) << ":" << v.line
      << "</td><td class=\"num\">[" << g(v.lo) << ", " << g(v.hi) << "]</td><td class=\"num\">"
      << (ob == in.observed.end() ? std::string("") : "[" + g(ob->second.first) + ", " + g(ob->second.second) + "]")
      << (outside ? " <strong class=\"sev-error\">outside the static range</strong>" : "")
      << "</td><td class=\"num\">"
      << (real ? (v.has_exp ? "2<sup>" + std::to_string(v.exp) + "</sup>" : g(v.price)) : std::string(esc(v.type)))
      << "</td><td class=\"num\">" << (real ? g(v.error, 3) : std::string()) << "</td><td>"
      << (real ? esc(v.error_method) + (v.error_boxes > 1 ? ", " + std::to_string(v.error_boxes) + " boxes" : "")
               : std::string())
      << "</td><td>";
    if (real) {
      const double e = std::log2(v.price), m = mag(v.lo, v.hi);
      const double top = m > 0 ? std::max(std::log2(m), e) : e;
      o << "<div class=\"bar\"><span class=\"word\" style=\"left:" << pct(x(e)) << ";width:"
        << pct(x(e + r.word_bits - 1) - x(e)) << "\"></span><span class=\"range\" style=\"left:" << pct(x(e))
        << ";width:" << pct(std::max(x(top) - x(e), 0.3)) << "\"></span>";
      if (ob != in.observed.end()) {
        const double om = mag(ob->second.first, ob->second.second);
        o << "<span class=\"obs\" style=\"left:" << pct(x(om > 0 ? std::max(std::log2(om), emin) : e)) << "\"></span>";
      }
      o << "</div>";
    }
    o << "</td></tr>\n";
  }
  o << "</table>\n";
  // how much the bounds say: by method, and how many are a useful accuracy statement (below
  // 2^-10 of the value's magnitude) or none at all (at least the magnitude)
  int n_real = 0, n_taylor = 0, n_interval = 0, n_exact = 0, n_boxes = 0, useful = 0, vacuous = 0;
  for (const Run::Value &v : r.values) {
    if (v.type != "real" || !(v.price > 0))
      continue;
    ++n_real;
    n_taylor += v.error_method == "taylor";
    n_interval += v.error_method == "interval";
    n_exact += v.error_method == "exact";
    n_boxes += v.error_boxes > 1;
    const double m = mag(v.lo, v.hi);
    useful += v.error <= std::ldexp(m, -10);
    vacuous += m > 0 && v.error >= m;
  }
  o << "<p id=\"bounds\">Error bounds of the " << n_real << " real values: " << n_interval
    << " by interval propagation, " << n_taylor << " by Taylor forms, " << n_exact << " exact; " << n_boxes
    << " the largest over input boxes. " << useful << " are below 2<sup>-10</sup> of their value's magnitude; "
    << vacuous << " are at least the magnitude (they say nothing a range does not).</p></section>\n";

  // ---- findings ----
  o << "<h2>Findings</h2>\n<section id=\"findings\">";
  if (r.findings.empty())
    o << "<p>No findings.</p>";
  else {
    o << "<table><tr><th>finding</th><th>severity</th><th>where</th><th>message</th></tr>\n";
    for (const Run::Finding &f : r.findings)
      o << "<tr data-finding=\"" << esc(f.id) << "\"><td><code>" << esc(f.id) << "</code></td><td class=\"sev-"
        << esc(f.severity) << "\">" << esc(f.severity) << "</td><td>" << esc(f.file) << ":" << f.line << ":" << f.column
        << "</td><td>" << esc(f.message)
        << (f.suppressed ? " <span class=\"muted\">(suppressed in the source: " + esc(f.justification) + ")</span>"
                         : std::string())
        << (f.source.empty() ? "" : "<pre>" + esc(f.source) + "</pre>")
        << "</td></tr>\n";
    o << "</table>";
  }
  o << "</section>\n";

  // ---- diff ----
  o << "<h2>Since the baseline</h2>\n<section id=\"diff\">";
  if (!in.have_baseline) {
    o << "<p class=\"muted\">No baseline given (--baseline FILE).</p>";
  } else {
    const DiffResult d = diff(in.baseline, r);
    o << "<p>Against <code>" << esc(in.baseline.path) << "</code>: "
      << (d.empty() ? std::string("nothing moved") : std::to_string(d.changes.size()) + " changes") << ".</p>";
    if (!d.empty()) {
      o << "<table><tr><th>change</th><th>name</th><th>where</th><th>was</th><th>now</th></tr>\n";
      for (const Change &c : d.changes)
        o << "<tr data-change=\"" << kind_name(c.kind) << "\"><td>" << kind_name(c.kind) << "</td><td><code>"
          << esc(c.name) << "</code></td><td>" << esc(c.file) << ":" << c.line << "</td><td>" << esc(c.was)
          << "</td><td>" << esc(c.now) << "</td></tr>\n";
      o << "</table>";
    }
  }
  o << "</section>\n";

  // ---- budget ----
  o << "<h2>Machine time against the frames</h2>\n<section id=\"budget\">";
  if (in.budgets.empty()) {
    o << "<p class=\"muted\">No cost report given (--cost FILE --frame FUNCTION=SECONDS).</p>";
  } else {
    o << "<p>Cycles per call from the emitted code (<code>fxscale cost</code>, target " << esc(in.cost_target) << ", "
      << g(in.clock_hz) << " Hz), as a share of each function's frame; red: over it.</p>\n"
      << "<table><tr><th>function</th><th>cycles</th><th>time</th><th>frame</th><th>share</th><th></th></tr>\n";
    for (const HtmlInput::Budget &b : in.budgets) {
      const double t = b.cycles / in.clock_hz, share = 100.0 * t / b.frame_s;
      o << "<tr data-budget=\"" << esc(b.name) << "\"><td><code>" << esc(b.name) << "</code></td><td class=\"num\">"
        << g(b.cycles, 7) << "</td><td class=\"num\">" << g(1e3 * t, 4) << " ms</td><td class=\"num\">"
        << g(1e3 * b.frame_s, 4) << " ms</td><td class=\"num\">" << g(share, 3) << " %</td><td><div class=\"budget\">"
        << "<span class=\"used" << (share > 100 ? " over" : "") << "\" style=\"width:" << pct(share) << "\"></span></div></td></tr>\n";
    }
    o << "</table>";
  }
  o << "</section>\n";

  // ---- series ----
  o << "<h2>" << esc(in.series_title.empty() ? std::string("Series") : in.series_title) << "</h2>\n<section id=\"series\">";
  if (in.series_rows.empty()) {
    o << "<p class=\"muted\">No series given (--series CSV).</p>";
  } else {
    const int W = 820, H = 320, L = 70, B = 40, T = 10, R = 10;
    double x0 = in.series_rows.front()[0], x1 = x0, ylo = 0, yhi = 0;
    bool any = false;
    for (const auto &row : in.series_rows) {
      x0 = std::min(x0, row[0]);
      x1 = std::max(x1, row[0]);
      for (size_t c = 1; c < row.size(); ++c)
        if (std::fabs(row[c]) > 0) {
          const double l = std::log10(std::fabs(row[c]));
          ylo = any ? std::min(ylo, l) : l;
          yhi = any ? std::max(yhi, l) : l;
          any = true;
        }
    }
    ylo = std::floor(ylo);
    yhi = std::max(std::ceil(yhi), ylo + 1);
    if (x1 <= x0)
      x1 = x0 + 1;
    auto px = [&](double v) { return L + (W - L - R) * (v - x0) / (x1 - x0); };
    auto py = [&](double v) {
      const double l = std::fabs(v) > 0 ? std::log10(std::fabs(v)) : ylo;
      return T + (H - T - B) * (1.0 - (std::max(l, ylo) - ylo) / (yhi - ylo));
    };
    const char *colors[] = {"#4a7fc1", "#e07b00", "#4a9a5a", "#c0392b", "#8e44ad", "#555555"};
    long zeros = 0;
    for (const auto &row : in.series_rows)
      for (size_t c = 1; c < row.size(); ++c)
        zeros += row[c] == 0;
    o << "<p>|value| on a log<sub>10</sub> scale against <code>" << esc(in.series_columns[0]) << "</code>"
      << (zeros ? "; " + std::to_string(zeros) + " zero values, drawn on the bottom line and marked with a circle"
                : std::string())
      << ".</p>"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" role=\"img\">"
      << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\"" << H - T - B
      << "\" fill=\"#fcfcfc\" stroke=\"#ccc\"/>";
    const double step = std::max(1.0, std::ceil((yhi - ylo) / 8.0)); // at most 9 labels
    for (double l = ylo; l <= yhi + 1e-9; l += step)
      o << "<text class=\"axis\" x=\"" << L - 6 << "\" y=\"" << py(std::pow(10.0, l)) + 4
        << "\" text-anchor=\"end\">1e" << g(l, 3) << "</text>";
    for (int i = 0; i <= 4; ++i) {
      const double v = x0 + (x1 - x0) * i / 4.0;
      o << "<text class=\"axis\" x=\"" << px(v) << "\" y=\"" << H - B + 16 << "\" text-anchor=\"middle\">" << g(v, 4)
        << "</text>";
    }
    for (size_t c = 1; c < in.series_columns.size(); ++c) {
      o << "<polyline data-series=\"" << esc(in.series_columns[c]) << "\" fill=\"none\" stroke-width=\"1.5\" stroke=\""
        << colors[(c - 1) % 6] << "\" points=\"";
      for (const auto &row : in.series_rows)
        o << g(px(row[0]), 6) << "," << g(py(row[c]), 6) << " ";
      o << "\"/>";
      for (const auto &row : in.series_rows)
        if (row[c] == 0)
          o << "<circle data-zero=\"" << esc(in.series_columns[c]) << "\" cx=\"" << g(px(row[0]), 6) << "\" cy=\""
            << g(py(0), 6) << "\" r=\"3\" fill=\"none\" stroke=\"" << colors[(c - 1) % 6] << "\"/>";
    }
    o << "</svg><p class=\"legend\">";
    for (size_t c = 1; c < in.series_columns.size(); ++c)
      o << "<span style=\"color:" << colors[(c - 1) % 6] << "\">&#9632; " << esc(in.series_columns[c]) << "</span>";
    o << "</p>";
  }
  o << "</section>\n</body></html>\n";
  return o.str();
}

} // namespace fx::report
