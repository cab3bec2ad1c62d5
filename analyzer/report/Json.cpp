// Json.cpp: the JSON report (contract: architecture.md, "fxscale analyze") and SARIF 2.1.0.
//
// JSON: {"tool", "word_bits", "rounding", "values": [{name, type, range, origin,
// origin_reason?, price, exp?, dictated, word_bits, q_format?, headroom_bits, error,
// error_method, error_boxes?, fixed_range?}],
// "diagnostics": [{file, line, column, id, severity, message, notes, fix?}],
// "summary": {...}}. SARIF: one run, the finding table as rules, results with physical
// locations and related locations for the notes.
#include "report/Report.h"
#include "ir/Values.h"

#include <llvm/ADT/SmallString.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/JSON.h>
#include <llvm/Support/Path.h>
#include <llvm/Support/raw_ostream.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <tuple>

namespace fx::report {
namespace js = llvm::json;

std::string num(double v) {
  char buf[40];
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.17g", v);
  // shortest form that round-trips
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v)
      break;
  }
  return buf;
}

const char *error_method(double err, bool taylor) { return err == 0 ? "exact" : taylor ? "taylor" : "interval"; }

bool priced_narrower(const Input &in, int key) {
  // only where the word cannot hold every value of the annotation at that price
  const ranges::ValueRange &v = in.r.values[key];
  if (!v.written || !v.annot || !v.annot->has_range || v.scalar != ir::Scalar::Real || v.value < 0 ||
      !in.m.values().info(v.value).field)
    return false;
  const scale::Price &p = in.plan.keys[key];
  const double top = p.price * std::ldexp(1.0, p.word_bits - 1);
  return p.price > 0 && (v.annot->lo < -top || v.annot->hi >= top) &&
         (v.range.lo > v.annot->lo || v.range.hi < v.annot->hi);
}

namespace {
const char *severity(Severity s) {
  return s == Severity::Error ? "error" : s == Severity::Warning ? "warning" : "note";
}

js::Value number(double v) {
  if (std::isfinite(v))
    return v;
  return v > 0 ? "inf" : "-inf";
}

std::vector<int> sorted_keys(const ranges::Result &r) {
  std::vector<int> keys;
  for (size_t k = 0; k < r.values.size(); ++k)
    if (r.values[k].seen)
      keys.push_back(static_cast<int>(k));
  std::sort(keys.begin(), keys.end(),
            [&](int a, int b) { return ir::natural_less(r.values[a].name, r.values[b].name); });
  return keys;
}

js::Object loc_obj(const ir::Module &m, ir::SrcLoc l) {
  return js::Object{{"file", l.valid() ? m.files[l.file] : ""}, {"line", l.line}, {"column", l.col}};
}

// The text of source lines, read once per file: a finding carries its line's text so that
// `fxscale diff` can follow it when lines above it are added or removed.
class Lines {
public:
  explicit Lines(const ir::Module &m) : m_(m) {}
  std::string at(ir::SrcLoc l) {
    if (!l.valid() || l.line == 0)
      return "";
    auto it = files_.find(l.file);
    if (it == files_.end()) {
      std::vector<std::string> lines;
      std::ifstream in(m_.files[l.file]);
      for (std::string s; std::getline(in, s);)
        lines.push_back(s);
      it = files_.emplace(l.file, std::move(lines)).first;
    }
    if (l.line > it->second.size())
      return "";
    std::string s = it->second[l.line - 1];
    const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
  }

private:
  const ir::Module &m_;
  std::map<int, std::vector<std::string>> files_;
};
// Percent-encode what a URI path may not hold as it is (RFC 3986: unreserved and '/').
std::string uri_escape(const std::string &s) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}
} // namespace

std::string json(const Input &in) {
  js::Array values;
  for (int k : sorted_keys(in.r)) {
    const ranges::ValueRange &v = in.r.values[k];
    const scale::Price &p = in.plan.keys[k];
    js::Object o{{"name", v.name},
                   {"type", v.scalar == ir::Scalar::Real ? "real" : v.scalar == ir::Scalar::Int ? "int" : "bool"},
                   {"range", js::Array{number(v.range.lo), number(v.range.hi)}},
                   {"origin", v.assumed ? "assumed" : "proven"},
                   {"price", number(p.price)},
                   {"dictated", p.dictated},
                   {"word_bits", p.word_bits},
                   {"headroom_bits", p.headroom_bits},
                   {"error", number(v.err)},
                   {"error_method", error_method(v.err, v.taylor)}};
    if (v.decl_loc.valid()) {
      o["file"] = in.m.files[v.decl_loc.file];
      o["line"] = v.decl_loc.line;
    }
    if (v.boxes > 1) // the bound is the largest over that many input boxes (roundoff::settle)
      o["error_boxes"] = v.boxes;
    if (v.assumed)
      o["origin_reason"] = v.origin_reason;
    if (priced_narrower(in, k)) // state priced for its stores' hull, inside its annotation
      o["annotated_range"] = js::Array{number(v.annot->lo), number(v.annot->hi)};
    if (p.pow2 && !p.zero && !p.unbounded && v.scalar == ir::Scalar::Real) {
      o["exp"] = p.exp;
      o["q_format"] = scale::q_format(p, p.word_bits);
    }
    if (v.has_fixed) // the values the fixed-point code can hold (range widened by rounding)
      o["fixed_range"] = js::Array{number(v.fixed.lo), number(v.fixed.hi)};
    if (v.global)
      o["constant_table"] = true;
    values.push_back(std::move(o));
  }
  // The alignment plan: per arithmetic operation, its result's price and how each operand
  // is brought to it (a right shift of `shift` bits; negative: a left shift). A product is
  // formed at pa * pb in the wide word, then shifted; a quotient's dividend is pre-shifted.
  // Listed by source position: expression ids follow the order in which the parse threads
  // finish, so two runs would list the same operations in another order.
  std::vector<int> order(static_cast<size_t>(in.m.expr_count()));
  for (int i = 0; i < in.m.expr_count(); ++i)
    order[static_cast<size_t>(i)] = i;
  static const std::string kNoFile;
  auto pos = [&](int i) {
    const ir::SrcLoc &l = in.m.expr(i)->loc; // (a reference: std::tie keeps references)
    return std::tie(l.valid() ? in.m.files[l.file] : kNoFile, l.line, l.col);
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return pos(a) < pos(b); });
  js::Array ops;
  for (int i : order) {
    const ir::Expr *e = in.m.expr(i);
    const ranges::ExprRange &er = in.r.exprs[i];
    if (!er.seen || e->type != ir::Scalar::Real ||
        (e->op != ir::Op::Add && e->op != ir::Op::Sub && e->op != ir::Op::Mul && e->op != ir::Op::Div))
      continue;
    const scale::Price &p = in.plan.exprs[i];
    if (p.price <= 0)
      continue;
    js::Object o = loc_obj(in.m, e->loc);
    o["op"] = ir::op_name(e->op);
    o["range"] = js::Array{number(er.range.lo), number(er.range.hi)};
    o["price"] = number(p.price);
    o["word_bits"] = p.word_bits;
    o["error"] = number(er.err);
    o["error_method"] = error_method(er.err, er.taylor);
    if (er.boxes > 1)
      o["error_boxes"] = er.boxes;
    if (er.has_fixed)
      o["fixed_range"] = js::Array{number(er.fixed.lo), number(er.fixed.hi)};
    js::Array operands;
    // the shifts are the plan's (scale::Align)
    const scale::Align &al = in.plan.align[i];
    const double pa = in.plan.exprs[e->args[0]->id].price, pb = in.plan.exprs[e->args[1]->id].price;
    if (e->op == ir::Op::Add || e->op == ir::Op::Sub) {
      operands.push_back(js::Object{{"price", number(pa)}, {"shift", number(al.ops[0].bits)}});
      operands.push_back(js::Object{{"price", number(pb)}, {"shift", number(al.ops[1].bits)}});
    } else {
      operands.push_back(js::Object{{"price", number(pa)}});
      operands.push_back(js::Object{{"price", number(pb)}});
      o[e->op == ir::Op::Mul ? "product_shift" : "dividend_preshift"] = number(al.wide_bits);
    }
    o["operands"] = std::move(operands);
    ops.push_back(std::move(o));
  }
  js::Array diags;
  int errors = 0, warnings = 0, suppressed = 0;
  Lines lines(in.m);
  for (const Diag &d : in.diags.items) {
    js::Object o = loc_obj(in.m, d.loc);
    o["source"] = lines.at(d.loc);
    o["id"] = finding_name(d.id);
    o["severity"] = severity(d.severity);
    o["message"] = d.message;
    js::Array notes;
    for (const DiagNote &n : d.notes) {
      js::Object no = loc_obj(in.m, n.loc);
      no["message"] = n.message;
      notes.push_back(std::move(no));
    }
    o["notes"] = std::move(notes);
    if (!d.fix.empty())
      o["fix"] = d.fix;
    if (d.suppressed) {
      o["suppressed"] = true;
      o["justification"] = d.justification;
      ++suppressed;
    } else {
      errors += d.severity == Severity::Error;
      warnings += d.severity == Severity::Warning;
    }
    diags.push_back(std::move(o));
  }
  js::Array inputs;
  for (const std::string &f : in.inputs)
    inputs.push_back(f);
  int assumed = 0;
  for (const auto &v : in.r.values)
    assumed += v.seen && v.assumed;
  js::Object root{
      {"tool", "fxscale"},
      {"version", FX_VERSION},
      {"word_bits", in.plan.word_bits},
      {"rounding", in.rounding == scale::Rounding::Nearest ? "nearest" : "truncate"},
      {"inputs", std::move(inputs)},
      {"float_as_real", in.m.single_precision},
      {"values", std::move(values)},
      {"operations", std::move(ops)},
      {"diagnostics", std::move(diags)},
      {"summary", js::Object{{"errors", errors},
                               {"warnings", warnings},
                               {"suppressed", suppressed},
                               {"assumed_values", assumed},
                               {"z3_queries", static_cast<int64_t>(in.r.stats.z3_queries)},
                               {"z3_proved", static_cast<int64_t>(in.r.stats.z3_proved)},
                               {"z3_skipped", static_cast<int64_t>(in.r.stats.z3_skipped)},
                               {"z3_rlimit", static_cast<int64_t>(in.r.stats.z3_rlimit)},
                               {"abstract_ops", static_cast<int64_t>(in.r.stats.ops)}}}};
  std::string out;
  llvm::raw_string_ostream os(out);
  os << llvm::formatv("{0:2}", js::Value(std::move(root)));
  os.flush();
  return out + "\n";
}

std::string sarif(const Input &in) {
  js::Array rules;
#define FX_FINDING(E, ID, SEV, DOC)                                                            \
  rules.push_back(js::Object{{"id", ID},                                                     \
                               {"shortDescription", js::Object{{"text", DOC}}},              \
                               {"defaultConfiguration",                                        \
                                js::Object{{"level", severity(Severity::SEV)}}}});
#include "ir/Findings.def"
  // Locations relative to one base directory (SRCROOT), as SARIF viewers resolve them: the
  // directory fxscale ran in when every analysed file lies under it, else the analysed
  // files' common directory. A file outside the base keeps its absolute file: URI.
  llvm::SmallString<256> cwd;
  llvm::sys::fs::current_path(cwd);
  std::string base = std::string(cwd.str()) + "/";
  auto absolute = [&](const std::string &f) {
    llvm::SmallString<256> p(!f.empty() && f[0] == '/' ? f : base + f);
    llvm::sys::path::remove_dots(p, /*remove_dot_dot=*/true);
    return std::string(p.str());
  };
  auto under = [](const std::string &f, const std::string &dir) { return f.compare(0, dir.size(), dir) == 0; };
  bool all_under = true;
  for (const std::string &f : in.inputs)
    all_under = all_under && under(absolute(f), base);
  if (!all_under && !in.inputs.empty()) {
    std::string common = absolute(in.inputs[0]);
    common = common.substr(0, common.rfind('/') + 1);
    for (const std::string &f : in.inputs)
      while (!under(absolute(f), common) && common.size() > 1)
        common = common.substr(0, common.rfind('/', common.size() - 2) + 1);
    base = common;
  }
  auto artifact = [&](ir::SrcLoc l) {
    const std::string f = l.valid() ? in.m.files[l.file] : "";
    const std::string abs = absolute(f);
    if (f.empty() || !under(abs, base))
      return js::Object{{"uri", "file://" + uri_escape(abs)}};
    const std::string rel = abs.substr(base.size());
    return js::Object{{"uri", uri_escape(rel)}, {"uriBaseId", "SRCROOT"}};
  };
  auto phys = [&](ir::SrcLoc l) {
    js::Object region{{"startLine", std::max(1u, l.line)}, {"startColumn", std::max(1u, l.col)}};
    return js::Object{
        {"physicalLocation", js::Object{{"artifactLocation", artifact(l)}, {"region", std::move(region)}}}};
  };
  js::Array results;
  for (const Diag &d : in.diags.items) {
    js::Array related;
    int id = 0;
    for (const DiagNote &n : d.notes) {
      js::Object r = phys(n.loc);
      r["id"] = id++;
      r["message"] = js::Object{{"text", n.message}};
      related.push_back(std::move(r));
    }
    js::Object res{{"ruleId", finding_name(d.id)},
                     {"level", severity(d.severity)},
                     {"message", js::Object{{"text", d.message + (d.fix.empty() ? "" : " Suggested fix: " + d.fix)}}},
                     {"locations", js::Array{phys(d.loc)}}};
    if (!related.empty())
      res["relatedLocations"] = std::move(related);
    if (d.suppressed) // SARIF 2.1.0 3.27.23: suppressed in the source, with its reason
      res["suppressions"] = js::Array{js::Object{{"kind", "inSource"}, {"justification", d.justification}}};
    results.push_back(std::move(res));
  }
  js::Object root{
      {"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
      {"version", "2.1.0"},
      {"runs", js::Array{js::Object{
                   {"tool", js::Object{{"driver", js::Object{{"name", "fxscale"},
                                                                 {"version", FX_VERSION},
                                                                 {"rules", std::move(rules)}}}}},
                   {"originalUriBaseIds",
                    js::Object{{"SRCROOT", js::Object{{"uri", "file://" + uri_escape(base)}}}}},
                   {"results", std::move(results)}}}}};
  std::string out;
  llvm::raw_string_ostream os(out);
  os << llvm::formatv("{0:2}", js::Value(std::move(root)));
  os.flush();
  return out + "\n";
}

std::string table(const Input &in) {
  std::string out = "| value | range | origin | price | Q format | headroom (bits) | error bound | bound by |\n"
                    "|---|---|---|---|---|---|---|---|\n";
  // The cells of one array that share range, origin, price and bound are one row.
  std::string base, rest, first, last;
  int cells = 0;
  auto flush = [&] {
    if (cells == 0)
      return;
    out += "| `" + first + (cells > 1 ? "` ... `" + last + "` (" + std::to_string(cells) + " cells)" : "`") + rest;
    cells = 0;
  };
  for (int k : sorted_keys(in.r)) {
    const ranges::ValueRange &v = in.r.values[k];
    if (v.scalar != ir::Scalar::Real || v.global)
      continue;
    const scale::Price &p = in.plan.keys[k];
    const std::string row = " | [" + num(v.range.lo) + ", " + num(v.range.hi) + "] | " +
                            (v.assumed ? "assumed" : "proven") + " | " + scale::price_str(p) +
                            (p.dictated ? " (dictated)" : "") + " | " + scale::q_format(p, p.word_bits) + " | " +
                            std::to_string(p.headroom_bits) + " | " + num(v.err) + " | " +
                            error_method(v.err, v.taylor) + " |\n";
    const std::string b = v.name.substr(0, v.name.find('['));
    if (cells > 0 && b == base && b != v.name && row == rest) {
      ++cells;
      last = v.name;
      continue;
    }
    flush();
    base = b;
    rest = row;
    first = v.name;
    cells = 1;
  }
  flush();
  return out;
}

} // namespace fx::report
