// Verify.cpp: see Verify.h.
#include "verify/Verify.h"

#include "exec/Exec.h"

#include <llvm/Support/FileSystem.h>
#include <llvm/Support/Path.h>
#include <llvm/Support/FormatVariadic.h>
#include <llvm/Support/JSON.h>

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace fx::verify {

CellMap cells_of(const driver::Analysis &a, const std::string &st_name) {
  CellMap c;
  for (auto &st : a.m->structs) {
    if (st->name != st_name)
      continue;
    ir::Var v;
    v.name = st_name;
    v.type = a.m->struct_type(st.get());
    v.kind = ir::Var::Param;
    for (int64_t i = 0; i < v.type->cells(); ++i) {
      const ir::CellInfo info = ir::describe_cell(&v, i);
      auto k = a.r.key_of.find(info.name);
      const int key = k == a.r.key_of.end() ? -1 : k->second;
      const bool real = info.scalar == ir::Scalar::Real;
      c.key.push_back(key);
      c.real.push_back(real);
      c.price.push_back(key >= 0 && real && a.plan.keys[key].price > 0 ? a.plan.keys[key].price : 1.0);
      c.path.push_back(exec::cell_path(v.type, i));
    }
  }
  return c;
}

// The range a cell's value is drawn from on entry: what the analysis started it from (the
// refined entry of state, else the annotation).
bool entry_range(const driver::Analysis &a, int key, double &lo, double &hi) {
  if (key < 0)
    return false;
  const ranges::ValueRange &v = a.r.values[key];
  auto e = a.r.refined_entry.find(key);
  if (e != a.r.refined_entry.end()) {
    lo = e->second.lo;
    hi = e->second.hi;
    return true;
  }
  if (!v.annot || !v.annot->has_range)
    return false;
  lo = v.annot->lo;
  hi = v.annot->hi;
  return true;
}

std::string unsupported_params(const ir::Function &fn) {
  std::string why;
  for (const ir::Var *p : fn.params) {
    if (p->is_ref && p->type->kind != ir::Type::StructT)
      why = "a reference parameter that is not a struct ('" + p->name + "')";
    if (!p->is_ref && p->type->kind != ir::Type::ScalarT)
      why = "a parameter passed by value that is not a scalar ('" + p->name + "')";
  }
  return why;
}

bool Report::clean() const {
  if (!ok)
    return false;
  for (const KernelReport &k : kernels)
    if (k.above_bound || k.outside_range || k.overflows || k.assume_fixed || k.assume_float)
      return false;
  return true;
}

namespace {

std::string quote(const std::string &s) {
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A value of the cell inside [lo, hi], on its price's grid (trial 0: lo, trial 1: hi).
struct Draw {
  double value = 0; // physical
  int32_t raw = 0;
};
Draw draw(std::mt19937_64 &g, long trial, double lo, double hi, double price, bool real) {
  Draw d;
  double x;
  if (trial == 0)
    x = lo;
  else if (trial == 1)
    x = hi;
  else
    x = std::uniform_real_distribution<double>(lo, hi)(g);
  if (!real) {
    // integers: uniform over the integers of [lo, hi]
    const double l = std::ceil(lo), h = std::floor(hi);
    if (trial > 1 && h > l)
      x = std::floor(std::uniform_real_distribution<double>(l, h + 1)(g));
    x = std::min(std::max(std::round(x), l), h);
    d.raw = static_cast<int32_t>(x);
    d.value = x;
    return d;
  }
  // The grid point nearest x that is still inside [lo, hi] (the range's ends need not be on
  // the grid), so the three executions start from one value the analysis covers.
  double r = std::nearbyint(x / price);
  if (r * price > hi) r -= 1;
  if (r * price < lo) r += 1;
  r = std::min(std::max(r, -2147483648.0), 2147483647.0);
  d.raw = static_cast<int32_t>(r);
  d.value = r * price;
  return d;
}

struct Param {
  const ir::Var *var;
  CellMap cells;   // reference parameters
  int key = -1;    // value parameters
  double price = 1;
};

std::vector<std::string> split_csv(const std::string &line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else if (c != '\r' && c != ' ' && c != '\t')
      out.back() += c;
  }
  return out;
}

// The inputs file: a header `kernel,NAME,NAME,...` (NAME as in the JSON report: `k::x`,
// `Filt::y`, `VsInput::dgamma[3][1]`), then one call per line: the kernel's name and the
// values (physical units; an empty field is drawn inside its range). `#` starts a comment.
bool read_inputs(const driver::Analysis &a, const std::vector<const ir::Function *> &kernels,
                 const std::string &file, std::map<std::string, std::vector<std::map<int, double>>> &given,
                 std::string &error) {
  std::ifstream in(file);
  if (!in) {
    error = "cannot read the inputs file '" + file + "'";
    return false;
  }
  std::set<std::string> names;
  for (const ir::Function *k : kernels)
    names.insert(k->name);
  std::vector<int> cols;
  std::string line;
  int n = 0;
  auto where = [&] { return file + ":" + std::to_string(n) + ": "; };
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#')
      continue;
    const std::vector<std::string> f = split_csv(line);
    if (cols.empty()) {
      if (f[0] != "kernel") {
        error = where() + "the header must start with 'kernel'";
        return false;
      }
      for (size_t i = 1; i < f.size(); ++i) {
        auto k = a.r.key_of.find(f[i]);
        if (k == a.r.key_of.end()) {
          error = where() + "no value named '" + f[i] + "' (names as in the JSON report)";
          return false;
        }
        cols.push_back(k->second);
      }
      if (cols.empty())
        cols.push_back(-1); // a header without values: every value drawn
      continue;
    }
    if (!names.count(f[0])) {
      error = where() + "'" + f[0] + "' is not an analysed kernel";
      return false;
    }
    if (f.size() > cols.size() + 1) {
      error = where() + "more fields than the header names";
      return false;
    }
    std::map<int, double> row;
    for (size_t i = 1; i < f.size(); ++i) {
      if (f[i].empty() || cols[i - 1] < 0)
        continue;
      char *end = nullptr;
      const double v = std::strtod(f[i].c_str(), &end);
      if (end == f[i].c_str() || *end != 0 || !std::isfinite(v)) {
        error = where() + "'" + f[i] + "' is not a number";
        return false;
      }
      const int key = cols[i - 1];
      double lo = 0, hi = 0;
      if (!entry_range(a, key, lo, hi)) {
        error = where() + a.r.values[key].name + " is not an input or state value (a kernel computes it)";
        return false;
      }
      if (v < lo || v > hi) {
        error = where() + a.r.values[key].name + " = " + f[i] + " is outside the range the analysis covers [" +
                std::to_string(lo) + ", " + std::to_string(hi) + "]";
        return false;
      }
      row[key] = v;
    }
    given[f[0]].push_back(std::move(row));
  }
  if (cols.empty()) {
    error = file + ": no header line";
    return false;
  }
  return true;
}

} // namespace

Report run(const driver::Analysis &a, const std::vector<emit::File> &files, const Options &opt) {
  Report rep;
  std::string dir = opt.work_dir;
  const bool temp = dir.empty();
  if (temp) {
    // in the system's temporary directory ($TMPDIR, else /tmp), a fresh name of its own
    llvm::SmallString<256> base;
    llvm::sys::path::system_temp_directory(/*ErasedOnReboot=*/true, base);
    std::string tmpl = std::string(base.str()) + "/fxscale-verify.XXXXXX";
    if (!::mkdtemp(tmpl.data())) {
      rep.error = "cannot create a temporary directory in " + std::string(base.str());
      return rep;
    }
    dir = tmpl;
  }
  struct Cleanup {
    std::string d;
    bool on;
    ~Cleanup() {
      if (on)
        llvm::sys::fs::remove_directories(d);
    }
  } cleanup{dir, temp};

  std::vector<std::string> sources;
  std::ostringstream wrap;
  wrap << "/* fxv_wrap.c: generated by fxscale verify: one entry with a uniform signature per kernel. */\n"
          "#include <stdint.h>\n";
  for (const emit::File &f : files) {
    std::ofstream os(dir + "/" + f.name, std::ios::binary);
    os << f.text;
    if (!os) {
      rep.error = "cannot write " + dir + "/" + f.name;
      return rep;
    }
    const std::string &n = f.name;
    if (n.size() > 5 && n.compare(n.size() - 5, 5, "_fx.h") == 0)
      wrap << "#include \"" << n << "\"\n";
    if (n.size() > 2 && n.compare(n.size() - 2, 2, ".c") == 0 &&
        !(n.size() > 6 && n.compare(n.size() - 6, 6, "_eva.c") == 0))
      sources.push_back(dir + "/" + n);
  }
  wrap << "#include \"fx_types.h\"\n\n";

  std::vector<const ir::Function *> kernels;
  std::map<const ir::Function *, std::string> skipped;
  for (auto &fp : a.m->functions) {
    const ir::Function *fn = fp.get();
    if (!fn->is_kernel || !fn->defined)
      continue;
    kernels.push_back(fn);
    const std::string why = unsupported_params(*fn);
    if (!why.empty()) {
      skipped[fn] = why;
      continue;
    }
    wrap << "int64_t fxv_" << fn->name << "(void *const *refs, const int32_t *vals);\n"
         << "int64_t fxv_" << fn->name << "(void *const *refs, const int32_t *vals) {\n  ";
    if (fn->ret)
      wrap << "return (int64_t)";
    wrap << fn->name << "(";
    int ri = 0, vi = 0;
    for (size_t i = 0; i < fn->params.size(); ++i) {
      const ir::Var *p = fn->params[i];
      wrap << (i ? ", " : "");
      if (p->is_ref)
        wrap << "(" << (p->is_const ? "const " : "") << "struct " << p->type->st->name << " *)refs[" << ri++ << "]";
      else
        wrap << "vals[" << vi++ << "]";
    }
    wrap << ");\n";
    if (!fn->ret)
      wrap << "  return 0;\n";
    if (ri == 0)
      wrap << "  (void)refs;\n";
    if (vi == 0)
      wrap << "  (void)vals;\n";
    wrap << "}\n";
  }
  {
    std::ofstream os(dir + "/fxv_wrap.c");
    os << wrap.str();
  }
  sources.push_back(dir + "/fxv_wrap.c");
  sources.push_back(opt.runtime_dir + "/fx_runtime.c");
  const bool truncate = a.pricing.rounding == ranges::Rounding::Truncate;
  std::string cmd = quote(opt.cc) + " -std=c99 -O1 -fPIC -shared -DFX_CHECKED=1 -DFX_ROUNDING=" +
                    (truncate ? "FX_ROUND_TRUNCATE" : "FX_ROUND_NEAREST") + " -I" + quote(opt.runtime_dir) +
                    " -I" + quote(dir);
  for (const std::string &s : sources)
    cmd += " " + quote(s);
  // -Bsymbolic: the emitted functions call each other, not a library's function of the same
  // name already loaded (a kernel called `step` would otherwise bind to glibc's step()).
  cmd += " -Wl,-Bsymbolic -o " + quote(dir + "/fxv.so") + " -lm > " + quote(dir + "/cc.log") + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream log(dir + "/cc.log");
    std::stringstream ss;
    ss << log.rdbuf();
    rep.error = "the emitted code does not build with '" + opt.cc + "':\n" + ss.str();
    return rep;
  }
  void *so = ::dlopen((dir + "/fxv.so").c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!so) {
    rep.error = std::string("cannot load the emitted code: ") + ::dlerror();
    return rep;
  }
  struct Close {
    void *h;
    ~Close() { ::dlclose(h); }
  } close{so};
  long *overflow_count = static_cast<long *>(::dlsym(so, "fx_overflow_count"));
  long *assume_count = static_cast<long *>(::dlsym(so, "fx_assume_count"));
  if (!overflow_count || !assume_count) {
    rep.error = "the runtime's checked-mode counters are missing from the build";
    return rep;
  }

  std::map<std::string, std::vector<std::map<int, double>>> given; // kernel -> rows (key -> value)
  if (!opt.inputs_csv.empty() && !read_inputs(a, kernels, opt.inputs_csv, given, rep.error))
    return rep;
  for (const ir::Function *fn : kernels) {
    KernelReport kr;
    kr.name = fn->name;
    if (skipped.count(fn)) {
      kr.skipped = skipped[fn];
      rep.kernels.push_back(kr);
      continue;
    }
    using Entry = int64_t (*)(void *const *, const int32_t *);
    Entry entry = reinterpret_cast<Entry>(::dlsym(so, ("fxv_" + fn->name).c_str()));
    if (!entry) {
      kr.skipped = "no entry in the built code";
      rep.kernels.push_back(kr);
      continue;
    }
    std::vector<Param> params;
    for (const ir::Var *p : fn->params) {
      Param q{p, {}, -1, 1.0};
      if (p->is_ref) {
        q.cells = cells_of(a, p->type->st->name);
      } else {
        auto k = a.r.key_of.find(fn->name + "::" + p->name);
        q.key = k == a.r.key_of.end() ? -1 : k->second;
        if (q.key >= 0 && p->type->scalar == ir::Scalar::Real && a.plan.keys[q.key].price > 0)
          q.price = a.plan.keys[q.key].price;
      }
      params.push_back(std::move(q));
    }
    exec::Machine fl(*a.m, a.r, exec::Mode::Float), ex(*a.m, a.r, exec::Mode::Exact);
    std::vector<int> fobj, eobj;
    std::vector<std::vector<int32_t>> raw;
    for (const Param &p : params)
      if (p.var->is_ref) {
        fobj.push_back(fl.object(p.var->type->st->name));
        eobj.push_back(ex.object(p.var->type->st->name));
        raw.emplace_back(p.cells.path.size(), 0);
      }
    const int ret_key = fn->ret ? [&] {
      auto k = a.r.key_of.find(fn->name + "::return");
      return k == a.r.key_of.end() ? -1 : k->second;
    }() : -1;
    std::mt19937_64 g(opt.seed);
    const long before_overflow = *overflow_count, before_assume = *assume_count;
    auto compare = [&](int key, double fixed, double exact, double flt) {
      if (key < 0)
        return;
      const ranges::ValueRange &v = a.r.values[key];
      const double price = a.plan.keys[key].price > 0 ? a.plan.keys[key].price : 1.0;
      const double diff = std::fabs(fixed - exact);
      ++kr.compared;
      if (diff > v.err)
        ++kr.above_bound;
      const double ratio = v.err > 0 ? diff / v.err : (diff > 0 ? INFINITY : 0);
      if (kr.worst_ratio_cell.empty() || ratio > kr.worst_ratio) {
        kr.worst_ratio = ratio;
        kr.worst_ratio_cell = v.name;
      }
      if (kr.worst_lsb_cell.empty() || diff / price > kr.worst_lsb) {
        kr.worst_lsb = diff / price;
        kr.worst_lsb_cell = v.name;
      }
      const double fd = std::fabs(fixed - flt);
      if (kr.worst_float_cell.empty() || fd > kr.worst_float_diff) {
        kr.worst_float_diff = fd;
        kr.worst_float_cell = v.name;
      }
      if (!v.assumed) { // proven ranges hold the float value; the fixed one stays in fixed_range
        const ranges::Interval fr = v.has_fixed ? hull(v.range, v.fixed) : v.range;
        kr.outside_range += flt < v.range.lo || flt > v.range.hi || fixed < fr.lo || fixed > fr.hi;
      }
    };
    const std::vector<std::map<int, double>> *rows = nullptr;
    if (!given.empty()) {
      auto it = given.find(fn->name);
      if (it == given.end()) {
        kr.skipped = "no rows in the inputs file";
        rep.kernels.push_back(kr);
        continue;
      }
      rows = &it->second;
    }
    const long trials = rows ? static_cast<long>(rows->size()) : opt.trials;
    for (long t = 0; t < trials; ++t) {
      const std::map<int, double> *row = rows ? &(*rows)[t] : nullptr;
      // A given value, quantised to its price; the others drawn (not at the ranges' ends).
      auto pick = [&](int key, double lo, double hi, double price, bool real) {
        if (row) {
          auto v = row->find(key);
          if (v != row->end()) {
            Draw d;
            d.raw = static_cast<int32_t>(real ? std::nearbyint(v->second / price) : std::round(v->second));
            d.value = real ? d.raw * price : d.raw;
            return d;
          }
        }
        return draw(g, row ? t + 2 : t, lo, hi, price, real);
      };
      std::vector<double> fscal;
      std::vector<int32_t> vals;
      size_t ri = 0;
      for (const Param &p : params) {
        if (p.var->is_ref) {
          const CellMap &c = p.cells;
          for (size_t i = 0; i < c.path.size(); ++i) {
            double lo, hi;
            if (!entry_range(a, c.key[i], lo, hi)) { // never read before written: any value
              raw[ri][i] = 0;
              fl.set(fobj[ri], c.path[i], 0.0);
              ex.set(eobj[ri], c.path[i], 0.0);
              continue;
            }
            const Draw d = pick(c.key[i], lo, hi, c.price[i], c.real[i]);
            raw[ri][i] = d.raw;
            fl.set(fobj[ri], c.path[i], d.value);
            ex.set(eobj[ri], c.path[i], d.value);
          }
          ++ri;
        } else {
          double lo = 0, hi = 0;
          const bool real = p.var->type->scalar == ir::Scalar::Real;
          const Draw d = entry_range(a, p.key, lo, hi) ? pick(p.key, lo, hi, p.price, real) : Draw{};
          vals.push_back(d.raw);
          fscal.push_back(d.value);
        }
      }
      std::vector<void *> refs;
      for (auto &r : raw)
        refs.push_back(r.data());
      const int64_t ret_raw = entry(refs.data(), vals.data());
      const double fret = fl.call(fn->name, fobj, fscal), eret = ex.call(fn->name, eobj, fscal);
      ++kr.trials;
      if (ret_key >= 0) {
        const bool real = fn->ret->scalar == ir::Scalar::Real;
        const double price = real && a.plan.keys[ret_key].price > 0 ? a.plan.keys[ret_key].price : 1.0;
        compare(ret_key, static_cast<double>(ret_raw) * price, eret, fret);
      }
      ri = 0;
      for (const Param &p : params) {
        if (!p.var->is_ref)
          continue;
        if (!p.var->is_const) {
          const CellMap &c = p.cells;
          for (size_t i = 0; i < c.path.size(); ++i)
            compare(c.key[i], raw[ri][i] * c.price[i], ex.get(eobj[ri], c.path[i]), fl.get(fobj[ri], c.path[i]));
        }
        ++ri;
      }
    }
    kr.overflows = *overflow_count - before_overflow;
    kr.assume_fixed = *assume_count - before_assume;
    kr.assume_float = fl.assumption_violations();
    rep.kernels.push_back(kr);
  }
  rep.ok = true;
  return rep;
}

std::string text(const Report &r) {
  std::ostringstream o;
  if (!r.ok) {
    o << "fxscale verify: " << r.error << "\n";
    return o.str();
  }
  o << "| kernel | trials | values compared | above bound | largest diff / bound | largest diff (LSB) | "
       "largest fixed − float | outside static range | overflows | fx::range violated (fixed / float) |\n"
       "|---|---|---|---|---|---|---|---|---|---|\n";
  char buf[64];
  auto g = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return std::string(buf);
  };
  for (const KernelReport &k : r.kernels) {
    if (!k.skipped.empty()) {
      o << "| `" << k.name << "` | not run: " << k.skipped << " | | | | | | | | |\n";
      continue;
    }
    o << "| `" << k.name << "` | " << k.trials << " | " << k.compared << " | " << k.above_bound << " | "
      << g(k.worst_ratio) << (k.worst_ratio_cell.empty() ? "" : " (`" + k.worst_ratio_cell + "`)") << " | "
      << g(k.worst_lsb) << " | " << g(k.worst_float_diff) << " | " << k.outside_range << " | " << k.overflows
      << " | " << k.assume_fixed << " / " << k.assume_float << " |\n";
  }
  o << (r.clean() ? "verify: clean\n" : "verify: FAILED\n");
  return o.str();
}

std::string json(const Report &r) {
  namespace js = llvm::json;
  js::Array ks;
  for (const KernelReport &k : r.kernels) {
    js::Object o{{"name", k.name}};
    if (!k.skipped.empty()) {
      o["skipped"] = k.skipped;
    } else {
      o["trials"] = static_cast<int64_t>(k.trials);
      o["compared"] = static_cast<int64_t>(k.compared);
      o["above_bound"] = static_cast<int64_t>(k.above_bound);
      o["worst_diff_over_bound"] = std::isfinite(k.worst_ratio) ? js::Value(k.worst_ratio) : js::Value("inf");
      o["worst_diff_over_bound_value"] = k.worst_ratio_cell;
      o["worst_diff_lsb"] = k.worst_lsb;
      o["worst_fixed_minus_float"] = k.worst_float_diff;
      o["outside_static_range"] = static_cast<int64_t>(k.outside_range);
      o["overflows"] = static_cast<int64_t>(k.overflows);
      o["assumptions_violated_fixed"] = static_cast<int64_t>(k.assume_fixed);
      o["assumptions_violated_float"] = static_cast<int64_t>(k.assume_float);
    }
    ks.push_back(std::move(o));
  }
  js::Object top{{"tool", "fxscale verify"}, {"ok", r.ok}, {"clean", r.clean()}, {"kernels", std::move(ks)}};
  if (!r.ok)
    top["error"] = r.error;
  std::string s;
  llvm::raw_string_ostream os(s);
  os << llvm::formatv("{0:2}", js::Value(std::move(top))) << "\n";
  os.flush();
  return s;
}

} // namespace fx::verify
