// Emit.cpp: prices, exponent tables, the types header and the price sheet (see Emit.h).
#include "emit/Emitter.h"

#include <llvm/ADT/SmallString.h>
#include <llvm/Support/FileSystem.h>
#include "ir/Values.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <set>

namespace fx::emit {

std::string c_name(const std::string &s) {
  std::string o;
  for (char c : s)
    o += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  for (size_t p; (p = o.find("__")) != std::string::npos;)
    o.erase(p, 1);
  return o;
}

namespace {
// "{{a, b}, {c, d}}" for the flattened values of an array of shape dims.
std::string nested(const std::vector<std::string> &vals, const std::vector<int64_t> &dims, size_t level = 0,
                   size_t offset = 0) {
  if (dims.empty())
    return vals.empty() ? "0" : vals[0];
  int64_t stride = 1;
  for (size_t i = level + 1; i < dims.size(); ++i)
    stride *= dims[i];
  std::string o = "{";
  for (int64_t i = 0; i < dims[level]; ++i) {
    o += i ? ", " : "";
    if (level + 1 == dims.size())
      o += vals[offset + i];
    else
      o += nested(vals, dims, level + 1, offset + i * stride);
  }
  return o + "}";
}
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string unit_of(const std::string &file) {
  const size_t slash = file.rfind('/');
  std::string b = slash == std::string::npos ? file : file.substr(slash + 1);
  const size_t dot = b.rfind('.');
  return c_name(dot == std::string::npos ? b : b.substr(0, dot));
}
} // namespace

int Emitter::key_of_cell(const ir::Var *root, int64_t cell) const { return r_.key(m_.values().cell(root, cell)); }
int Emitter::key_of_field(const ir::StructType *st, int field, int64_t elem) const {
  return r_.key(m_.values().field(st, field, elem));
}
int Emitter::key_of_result(const ir::Function *fn) const { return r_.key(m_.values().result(fn)); }
bool Emitter::pow2_key(int key) const { return key < 0 || plan_.keys[key].pow2 || plan_.keys[key].price == 1.0; }
int Emitter::exp_of_key(int key) const { return key < 0 ? 0 : plan_.keys[key].exp; }
bool Emitter::expr_pow2(const ir::Expr *e) const { return plan_.exprs[e->id].pow2 || plan_.exprs[e->id].price == 0; }
int Emitter::expr_exp(const ir::Expr *e) const { return plan_.exprs[e->id].exp; }

// The name of the value a place's cells belong to, and the index steps below it: the
// innermost struct field ("VsAxes::v", indices [a][i]) or the root variable.
std::string Emitter::cell_name(const ir::Place &p, std::vector<const ir::PathStep *> &tail, PlaceBase *b) {
  PlaceBase pb;
  const ir::Type *t = p.root->type;
  tail.clear();
  for (const ir::PathStep &st : p.path) {
    if (st.field >= 0) {
      pb.st = t->st;
      pb.field = st.field;
      t = t->st->fields[st.field].type;
      tail.clear();
    } else {
      tail.push_back(&st);
      t = t->elem;
    }
  }
  if (b)
    *b = pb;
  const int first = pb.st ? m_.values().field(pb.st, pb.field, 0) : m_.values().cell(p.root, 0);
  return ir::without_index(m_.values().info(first).name);
}

int Emitter::key_below(const ir::Place &p, const PlaceBase &b, int64_t flat) const {
  return b.st ? key_of_field(b.st, b.field, flat) : key_of_cell(p.root, flat);
}

void Emitter::ref_params_agree(const ir::Function *f) {
  for (const ir::Var *p : f->params) {
    const int64_t n = scale::real_ref_elements(p);
    if (n == 0)
      continue; // not a reference; a struct's fields have their own prices; an int is exact
    std::vector<std::set<int>> bound;
    std::string clash;
    if (!scale::bound_cells(m_, r_, p, n, bound))
      clash = "its bindings cannot be followed";
    for (int64_t i = 0; i < n && clash.empty(); ++i) {
      std::set<std::tuple<double, bool>> prices;
      for (int k : bound[i])
        prices.insert({plan_.keys[k].price, plan_.keys[k].wide});
      const bool wide_differs = !prices.empty() && std::get<1>(*prices.begin()) != p->annot.wide;
      if (prices.size() < 2 && !wide_differs)
        continue;
      std::string names;
      for (int k : bound[i])
        names += (names.empty() ? "" : ", ") + r_.values[k].name + " at " + scale::price_str(plan_.keys[k]) +
                 (wide_key(k) ? " (a double word)" : "");
      clash = (n == 1 ? std::string("it") : "its element " + std::to_string(i)) + " is bound to " + names +
              (wide_differs ? std::string(", and the parameter is ") + (p->annot.wide ? "" : "not ") + "FX_WIDE" : "");
    }
    if (clash.empty())
      continue;
    failed_ = true;
    diags_.add(FindingId::Unsupported, p->loc,
               "emit: the reference parameter '" + p->name + "' of '" + f->name +
                   "' is read by one emitted function for every call, which needs one price per element, but " +
                   clash)
        .fix = "give the calls arguments of one price (copy into a local first; a dictated price or a double word "
               "is kept as it is), or pass the value instead";
  }
}

std::string Emitter::place_exp(const ir::Place &p, const std::vector<int> &keys) {
  bool same = !keys.empty();
  for (int k : keys)
    same = same && exp_of_key(k) == exp_of_key(keys[0]);
  if (same || keys.empty())
    return std::to_string(keys.empty() ? 0 : exp_of_key(keys[0]));
  // Elements differ: an exponent table over the value's array shape, or, where the indices
  // are constants (a loop being unrolled), the cell's own exponent.
  std::vector<const ir::PathStep *> tail;
  PlaceBase pb;
  const std::string base = cell_name(p, tail, &pb);
  const std::vector<int64_t> dims = scale::base_dims(p); // the array type below `base`
  if (!bound_.empty() && dims.size() == tail.size()) {
    // the tail's indices all constants: the flat index of the cell
    long long flat = 0;
    bool known = true;
    for (size_t i = 0; i < tail.size() && known; ++i) {
      long long v = 0;
      known = int_value(tail[i]->index, v) && v >= 0 && v < dims[i];
      flat = flat * dims[i] + v;
    }
    if (known) {
      const int k = key_below(p, pb, flat);
      if (k >= 0 && std::find(keys.begin(), keys.end(), k) != keys.end())
        return std::to_string(exp_of_key(k));
    }
  }
  const std::string table = "fxe_" + c_name(base);
  if (!exp_tables_.count(table)) {
    int64_t n = 1;
    for (int64_t d : dims)
      n *= d;
    std::string def = "static const int8_t " + table;
    for (int64_t d : dims)
      def += "[" + std::to_string(d) + "]";
    std::vector<std::string> vals;
    if (!pb.st && p.root->kind == ir::Var::Param && p.root->is_ref) {
      // a reference parameter: its elements are priced as the cells the calls bind there
      // (one price per element for every call: ref_params_agree checked it)
      std::vector<std::set<int>> bound;
      if (!scale::bound_cells(m_, r_, p.root, n, bound))
        bound.assign(static_cast<size_t>(n), {});
      for (int64_t i = 0; i < n; ++i)
        vals.push_back(std::to_string(bound[i].empty() ? 0 : exp_of_key(*bound[i].begin())));
    } else {
      for (int64_t i = 0; i < n; ++i)
        vals.push_back(std::to_string(exp_of_key(key_below(p, pb, i))));
    }
    def += " = " + nested(vals, dims) + "; /* price exponents of " + base + " */\n";
    exp_tables_[table] = def;
  }
  used_tables_.insert(table);
  std::string ref = table;
  for (const ir::PathStep *st : tail)
    ref += "[" + expr(st->index) + "]";
  return ref;
}

std::string Emitter::loc_comment(ir::SrcLoc l) const {
  if (!l.valid())
    return "";
  std::string f = m_.files[l.file];
  const size_t slash = f.rfind('/');
  return "/* " + (slash == std::string::npos ? f : f.substr(slash + 1)) + ":" + std::to_string(l.line) + " */";
}


std::string Emitter::type_decl(const ir::Type *t, const std::string &name, bool wide) {
  std::string dims;
  while (t->kind == ir::Type::ArrayT) {
    dims += "[" + std::to_string(t->length) + "]";
    t = t->elem;
  }
  const std::string base = t->kind == ir::Type::StructT ? "struct " + t->st->name : wide ? "int64_t" : "int32_t";
  return base + " " + name + dims;
}

// The interface constants of one value (a kernel parameter, a result, a struct field):
// its price, power of two and Q format, and conversions at the target's rounding. `keys`
// are its cells; nothing is written when they do not share one price (the price tables
// fxp_* and the price sheet give each cell's).
std::string Emitter::interface(const std::string &id, const std::string &what, const std::vector<int> &keys,
                               const ir::Annot *annot) const {
  if (keys.empty() || keys[0] < 0)
    return "";
  const scale::Price &p = plan_.keys[keys[0]];
  if (p.price <= 0 || r_.values[keys[0]].scalar != ir::Scalar::Real)
    return "";
  ranges::Interval hull = r_.values[keys[0]].range;
  for (int k : keys) {
    if (k < 0 || plan_.keys[k].price != p.price)
      return "/* " + what + ": its cells have different prices (fxp_ tables, prices.md) */\n";
    hull = ranges::hull(hull, r_.values[k].range);
  }
  std::ostringstream o;
  o << "#define FX_PRICE_" << id << " " << num(p.price) << " /* " << what << ": " << scale::price_str(p);
  if (p.pow2)
    o << ", " << scale::q_format(p, p.wide ? 64 : 32) << (p.wide ? " in a double word (int64_t)" : "");
  o << (p.dictated ? ", dictated" : "") << "; range " << hull.str() << " */\n";
  if (annot && annot->has_range && (hull.lo > annot->lo || hull.hi < annot->hi))
    o << "/* " << what << " is annotated [" << num(annot->lo) << ", " << num(annot->hi) << "] but priced for "
      << hull.str() << ", the hull of what the kernels store into it: this assumes the kernels alone set it (a host "
         "that sets it must stay inside; FX_CHECKED builds count a value outside as a violated assumption; "
         "fxscale --no-refine-state prices the annotation) */\n";
  if (p.pow2)
    o << "#define FX_EXP_" << id << " (" << p.exp << ")\n";
  // A value outside the range the analysis covers is counted in checked builds (FX_HOST_IN).
  const std::string w = p.wide ? "64" : "", t = p.wide ? "int64_t" : "int32_t";
  o << "static inline " << t << " " << id << "_to_raw(double v) { FX_HOST_IN(v, " << num(hull.lo) << ", "
    << num(hull.hi) << "); return fx_to_raw" << w << "(v, FX_PRICE_" << id << ", FX_ROUNDING == FX_ROUND_TRUNCATE); }\n"
    << "static inline double " << id << "_from_raw(" << t << " raw) { return fx_from_raw" << w << "(raw, FX_PRICE_" << id
    << "); }\n";
  return o.str();
}

std::vector<int> Emitter::cells_of(const ir::Var *v) const {
  std::vector<int> keys;
  for (int64_t i = 0; i < v->type->cells(); ++i)
    keys.push_back(key_of_cell(v, i));
  return keys;
}

std::vector<int> Emitter::cells_of(const ir::StructType *st, int field) const {
  std::vector<int> keys;
  for (int64_t i = 0; i < st->fields[field].type->cells(); ++i)
    keys.push_back(key_of_field(st, field, i));
  return keys;
}

std::string short_num(double v) { return ir::shortest(v); }

std::vector<File> Emitter::run() {
  std::vector<File> out;
  // Which structs are used by analysed code: every struct of the module.
  std::ostringstream th, tc;
  th << "/* fx_types.h: generated by fxscale emit; do not edit. Target: " << opt_.target << ", "
     << (opt_.rounding == scale::Rounding::Nearest ? "round to nearest" : "truncation")
     << ". Every value is int32_t raw = round(physical / price) (int64_t for a double word, FX_WIDE). */\n"
        "#ifndef FX_TYPES_H\n#define FX_TYPES_H\n\n"
     << "#define FX_ROUNDING " << (opt_.rounding == scale::Rounding::Nearest ? "FX_ROUND_NEAREST" : "FX_ROUND_TRUNCATE")
     << "\n#include \"fx_runtime.h\"\n#include \"fx_convert.h\"\n\n#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
  tc << "/* fx_types.c: generated by fxscale emit; do not edit. The price of every struct field. */\n"
        "#include \"fx_types.h\"\n\n";
  for (auto &st : m_.structs) {
    th << "struct " << st->name << " {\n";
    for (size_t fi = 0; fi < st->fields.size(); ++fi) {
      const ir::Field &f = st->fields[fi];
      th << "  " << type_decl(f.type, f.name, f.annot.wide) << ";";
      const ir::Type *t = f.type;
      while (t->kind == ir::Type::ArrayT)
        t = t->elem;
      if (t->kind == ir::Type::ScalarT) {
        const int k = key_of_field(st.get(), static_cast<int>(fi), 0);
        if (k >= 0 && t->scalar == ir::Scalar::Real && !r_.values[k].seen && r_.values[k].annot &&
            r_.values[k].annot->has_range)
          th << " /* not used by these kernels; annotated "
             << ranges::Interval(r_.values[k].annot->lo, r_.values[k].annot->hi).str() << ", price "
             << scale::price_str(plan_.keys[k]) << (plan_.keys[k].dictated ? " (dictated)" : "") << " */";
        else if (k >= 0 && t->scalar == ir::Scalar::Real) {
          // an array's cells: the hull of their ranges, and their prices when they differ
          ranges::Interval hull = r_.values[k].range;
          int fine = k, coarse = k;
          for (int c : cells_of(st.get(), static_cast<int>(fi))) {
            if (c < 0 || !r_.values[c].seen)
              continue;
            hull = ranges::hull(hull, r_.values[c].range);
            if (plan_.keys[c].price < plan_.keys[fine].price)
              fine = c;
            if (plan_.keys[c].price > plan_.keys[coarse].price)
              coarse = c;
          }
          th << " /* " << hull.str() << ", price "
             << (fine == coarse ? scale::price_str(plan_.keys[k])
                                : scale::price_str(plan_.keys[fine]) + " to " + scale::price_str(plan_.keys[coarse]) +
                                      " by cell (fxp_" + c_name(st->name + "_" + f.name) + ")")
             << (plan_.keys[k].dictated ? " (dictated)" : "") << " */";
        }
      }
      th << "\n";
    }
    th << "};\n";
    // the price tables
    for (size_t fi = 0; fi < st->fields.size(); ++fi) {
      const ir::Field &f = st->fields[fi];
      const ir::Type *t = f.type;
      std::vector<int64_t> dims;
      while (t->kind == ir::Type::ArrayT) {
        dims.push_back(t->length);
        t = t->elem;
      }
      if (t->kind != ir::Type::ScalarT)
        continue;
      const std::string name = "fxp_" + c_name(st->name + "_" + f.name);
      std::string decl = "const double " + name;
      int64_t n = 1;
      for (int64_t d : dims) {
        decl += "[" + std::to_string(d) + "]";
        n *= d;
      }
      th << "extern " << decl << "; /* price of each " << st->name << "::" << f.name << " */\n";
      if (t->scalar == ir::Scalar::Real)
        th << interface(c_name(st->name + "_" + f.name),
                        ir::without_index(m_.values().info(m_.values().field(st.get(), static_cast<int>(fi), 0)).name),
                        cells_of(st.get(), static_cast<int>(fi)), &f.annot);
      std::vector<std::string> vals;
      for (int64_t i = 0; i < n; ++i) {
        const int k = key_of_field(st.get(), static_cast<int>(fi), i);
        vals.push_back(num(k >= 0 && plan_.keys[k].price > 0 ? plan_.keys[k].price : 1.0));
      }
      tc << decl << " = " << (dims.empty() ? vals[0] : nested(vals, dims)) << ";\n";
    }
    th << "\n";
  }
  th << "#ifdef __cplusplus\n}\n#endif\n\n#endif\n";
  // The guard names this unit's types (a hash of the header), so that a C file may include
  // the fx_types.h of two units emitted into two folders: one guard for both hid the second.
  std::string types = th.str();
  uint32_t h = 2166136261u; // FNV-1a
  for (unsigned char c : types)
    h = (h ^ c) * 16777619u;
  char guard[32];
  std::snprintf(guard, sizeof guard, "FX_TYPES_H_%08X", static_cast<unsigned>(h));
  for (size_t at; (at = types.find("FX_TYPES_H\n")) != std::string::npos;)
    types.replace(at, 10, guard);
  out.push_back({"fx_types.h", types});
  out.push_back({"fx_types.c", tc.str()});

  // Functions by translation unit (the file that defines them), in module order.
  std::map<std::string, std::vector<const ir::Function *>> units;
  // One output unit per source file: two files whose names give one unit (a-b.cpp and a_b.cpp,
  // or util.cpp in two folders) would be merged into one <unit>_fx.c.
  std::map<std::string, std::string> file_of_unit;
  std::set<std::string> reported_units;
  auto claim = [&](const std::string &file, ir::SrcLoc at) {
    llvm::SmallString<256> real; // one file under two spellings (./a.cpp, /abs/a.cpp) is one file
    const std::string id = llvm::sys::fs::real_path(file, real) ? file : std::string(real.str());
    auto [it, fresh] = file_of_unit.emplace(unit_of(file), id);
    if (fresh || it->second == id)
      return true;
    failed_ = true;
    if (!reported_units.insert(it->first).second)
      return false;
    diags_.add(FindingId::Unsupported, at,
               "emit: '" + file + "' and '" + it->second + "' would both be written as " + it->first +
                   "_fx.c (one output unit per source file)")
        .fix = "rename one of the two files";
    return false;
  };
  for (const std::string &src : opt_.sources)
    if (claim(src, ir::SrcLoc{}))
      units[unit_of(src)];
  for (auto &f : m_.functions) {
    if (!f->defined)
      continue;
    // reached by the analysis: some expression of its body was evaluated
    bool seen = false;
    std::vector<const ir::Stmt *> todo(f->body.begin(), f->body.end());
    while (!todo.empty() && !seen) {
      const ir::Stmt *s = todo.back();
      todo.pop_back();
      seen = (s->value && r_.exprs[s->value->id].seen) || (s->cond && r_.exprs[s->cond->id].seen);
      todo.insert(todo.end(), s->body.begin(), s->body.end());
      todo.insert(todo.end(), s->other.begin(), s->other.end());
    }
    if ((seen || f->is_kernel) && f->loc.valid() && claim(m_.files[f->loc.file], f->loc)) // a kernel always
      units[unit_of(m_.files[f->loc.file])].push_back(f.get());
  }
  if (failed_)
    return {};
  // Each unit includes its own header and those of the units whose functions it calls.
  std::map<const ir::Function *, std::string> unit_of_fn;
  for (auto &[u, fns] : units)
    for (const ir::Function *f : fns)
      unit_of_fn[f] = u;
  auto callees = [](const ir::Function *f) {
    std::set<const ir::Function *> out;
    std::function<void(const ir::Expr *)> ex = [&](const ir::Expr *e) {
      if (!e)
        return;
      if (e->op == ir::Op::Call && e->callee)
        out.insert(e->callee);
      for (const ir::Expr *a : e->args)
        ex(a);
      for (const ir::Place &p : e->ref_args)
        for (const ir::PathStep &st : p.path)
          ex(st.index);
    };
    std::function<void(const std::vector<const ir::Stmt *> &)> st = [&](const std::vector<const ir::Stmt *> &b) {
      for (const ir::Stmt *x : b) {
        ex(x->value);
        ex(x->cond);
        for (const ir::PathStep &p : x->lhs.path)
          ex(p.index);
        for (const ir::PathStep &p : x->src.path)
          ex(p.index);
        st(x->body);
        st(x->other);
      }
    };
    st(f->body);
    return out;
  };
  for (auto &[u, fns] : units) {
    std::set<std::string> needed = {u};
    for (const ir::Function *f : fns)
      for (const ir::Function *c : callees(f))
        if (unit_of_fn.count(c))
          needed.insert(unit_of_fn[c]);
    std::string all_headers;
    for (const std::string &n : needed)
      all_headers += "#include \"" + n + "_fx.h\"\n";
    std::ostringstream c, h, body;
    h << "/* " << u << "_fx.h: generated by fxscale emit; do not edit. */\n#ifndef FX_" << u
      << "_H\n#define FX_" << u << "_H\n\n#include \"fx_types.h\"\n\n#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
    // The runtime's rounding symbol (fx_runtime.h): a runtime built for another rounding
    // does not link with this unit.
    h << "/* the rounding this unit's runtime must be built with: links only with it */\nextern const int *const fx_rounding_"
      << u << ";\n\n";
    exp_tables_.clear();
    used_tables_.clear();
    used_globals_.clear();
    for (const ir::Function *f : fns)
      function(f, body, h);
    h << "\n#ifdef __cplusplus\n}\n#endif\n\n#endif\n";
    c << "/* " << u << "_fx.c: generated by fxscale emit from " << u << "; do not edit. */\n"
      << all_headers << "\n";
    for (const ir::Var *g : m_.globals)
      if (used_globals_.count(g))
        c << global_def(g);
    for (const std::string &t : used_tables_)
      c << exp_tables_[t];
    c << "const int *const fx_rounding_" << u << " = &FX_RUNTIME_ROUNDING; /* "
      << (opt_.rounding == scale::Rounding::Nearest ? kNearestNote : kTruncateNote)
      << " */\n";
    c << "\n" << body.str();
    if (fns.empty())
      c << "/* no function of " << u << " is emitted: none is a selected kernel or reached from one */\n";
    out.push_back({u + "_fx.h", h.str()});
    out.push_back({u + "_fx.c", c.str()});
    std::vector<const ir::Function *> kernels;
    for (const ir::Function *f : fns)
      if (f->is_kernel)
        kernels.push_back(f);
    if (!kernels.empty())
      out.push_back({u + "_eva.c", eva_driver(u, kernels)});
  }

  // The price sheet.
  std::ostringstream md, csv;
  md << "# Price sheet\n\nGenerated by fxscale emit; do not edit. Target " << opt_.target
     << ", 32-bit words. raw = round(value / price).\n\n| value | range | price | raw range | headroom (bits) | error bound |\n|---|---|---|---|---|---|\n";
  csv << "value,lo,hi,price,raw_lo,raw_hi,headroom_bits,error\n";
  std::vector<int> keys;
  for (size_t k = 0; k < r_.values.size(); ++k)
    if (r_.values[k].seen && r_.values[k].scalar == ir::Scalar::Real && !r_.values[k].global)
      keys.push_back(static_cast<int>(k));
  std::sort(keys.begin(), keys.end(),
            [&](int a, int b) { return ir::natural_less(r_.values[a].name, r_.values[b].name); });
  for (int k : keys) {
    const auto &v = r_.values[k];
    const auto &p = plan_.keys[k];
    const double rl = std::nearbyint(v.range.lo / p.price), rh = std::nearbyint(v.range.hi / p.price);
    md << "| `" << v.name << "` | [" << num(v.range.lo) << ", " << num(v.range.hi) << "] | " << scale::price_str(p)
       << (p.dictated ? " (dictated)" : "") << " | [" << num(rl) << ", " << num(rh) << "] | " << p.headroom_bits
       << " | " << num(v.err) << " |\n";
    csv << v.name << "," << num(v.range.lo) << "," << num(v.range.hi) << "," << num(p.price) << "," << num(rl)
        << "," << num(rh) << "," << p.headroom_bits << "," << num(v.err) << "\n";
  }
  out.push_back({"prices.md", md.str()});
  out.push_back({"prices.csv", csv.str()});
  if (failed_)
    return {};
  return out;
}

// A constant table, each element quantised at its own price.
std::string Emitter::global_def(const ir::Var *g) {
  std::vector<int64_t> dims;
  const ir::Type *t = g->type;
  for (; t->kind == ir::Type::ArrayT; t = t->elem)
    dims.push_back(t->length);
  std::vector<std::string> vals;
  for (size_t i = 0; i < g->init.size(); ++i) {
    const int k = key_of_cell(g, static_cast<int64_t>(i));
    const double p = k >= 0 && plan_.keys[k].price > 0 ? plan_.keys[k].price : 1.0;
    vals.push_back((g->annot.wide ? "INT64_C(" : "INT32_C(") + std::to_string(scale::quantise(g->init[i], p)) + ")");
  }
  return (g->annot.wide ? "static const int64_t " : "static const int32_t ") + g->name + [&] {
    std::string d;
    for (int64_t x : dims)
      d += "[" + std::to_string(x) + "]";
    return d;
  }() + " = " + (dims.empty() ? vals[0] : nested(vals, dims)) + ";\n";
}

// Frama_C_interval for every cell of an object, at its raw range: the value's range (from
// the analysis: proven, or the annotation it assumes) divided by its price.
std::string Emitter::cell_assignments(const std::string &lv, const ir::Type *t, const ir::Var *root, int64_t &cell) {
  std::string o;
  if (t->kind == ir::Type::ArrayT) {
    for (int64_t i = 0; i < t->length; ++i)
      o += cell_assignments(lv + "[" + std::to_string(i) + "]", t->elem, root, cell);
    return o;
  }
  if (t->kind == ir::Type::StructT) {
    for (const ir::Field &f : t->st->fields)
      o += cell_assignments(lv + "." + f.name, f.type, root, cell);
    return o;
  }
  const int k = key_of_cell(root, cell++);
  std::pair<long long, long long> raw{0, 0};
  if (k >= 0) {
    const double p = t->scalar == ir::Scalar::Real && plan_.keys[k].price > 0 ? plan_.keys[k].price : 1.0;
    raw = scale::raw_inside(r_.values[k].range.lo, r_.values[k].range.hi, p, wide_key(k));
  }
  if (wide_key(k))
    return "  " + lv + " = Frama_C_long_long_interval(" + std::to_string(raw.first) + "LL, " + std::to_string(raw.second) +
           "LL);\n";
  return "  " + lv + " = Frama_C_interval(" + std::to_string(raw.first) + ", " + std::to_string(raw.second) + ");\n";
}

// The EVA driver: every kernel of the unit once, from every input and state cell anywhere
// in its range (state restated from its range: the analysis proved, or assumed, it stays
// there across calls).
std::string Emitter::eva_driver(const std::string &unit, const std::vector<const ir::Function *> &kernels) {
  std::ostringstream o;
  o << "/* " << unit << "_eva.c: generated by fxscale emit; do not edit. The Frama-C EVA driver of " << unit
    << "_fx.c:\n * frama-c -eva -eva-precision 1 -warn-signed-overflow -warn-signed-downcast -eva-warn-key "
       "alarm=error\n *   -main fx_eva_main_" << unit
    << (opt_.rounding == scale::Rounding::Nearest ? "" : " -cpp-extra-args=-DFX_ROUNDING=FX_ROUND_TRUNCATE") << " fx_types.c *_fx.c "
    << unit << "_eva.c fx_runtime.c */\n"
    << "#include \"__fc_builtin.h\"\n#include \"" << unit << "_fx.h\"\n\n";
  for (const ir::Function *k : kernels) {
    o << "static void eva_" << k->name << "(void) {\n";
    std::string call = k->name + "(";
    for (size_t i = 0; i < k->params.size(); ++i) {
      const ir::Var *p = k->params[i];
      const std::string v = "p" + std::to_string(i);
      call += i ? ", " : "";
      int64_t cell = 0; // the next cell of p, counted by cell_assignments
      if (p->is_ref) {
        o << "  static " << type_decl(p->type, v, p->annot.wide) << ";\n" << cell_assignments(v, p->type, p, cell);
        call += p->type->kind == ir::Type::StructT ? "&" + v : v;
      } else {
        o << (p->annot.wide ? "  int64_t " : "  int32_t ") << v << ";\n" << cell_assignments(v, p->type, p, cell);
        call += v;
      }
    }
    o << "  (void)" << call << ");\n}\n\n";
  }
  o << "int fx_eva_main_" << unit << "(void);\nint fx_eva_main_" << unit << "(void) {\n";
  for (const ir::Function *k : kernels)
    o << "  eva_" << k->name << "();\n";
  o << "  return 0;\n}\n";
  return o.str();
}

llvm::Expected<std::vector<File>> emit(const ir::Module &m, const ranges::Result &r, const scale::Plan &plan,
                                       const Options &opt) {
  DiagList diags;
  Emitter e(m, r, plan, opt, diags);
  std::vector<File> files = e.run();
  if (files.empty())
    return llvm::make_error<FindingsError>(std::move(diags));
  return files;
}

} // namespace fx::emit
