// Analysis.cpp: the range stage's passes (see Analysis.h).
//
// Pass 1: every kernel from its annotations; collects the hull of the stores of each key
// and which annotations could not be proven. Pass 2 (the reported one): keys whose stores
// were all proven start from that hull instead of their annotation. Roundoff: pass 2
// again, with prices, computing error bounds.
#include "range/Analysis.h"
#include "range/Interp.h"

#include <cmath>
#include <cstdio>
#include <map>

namespace fx::ranges {
namespace {

void run_pass(const ir::Module &m, const Options &opt, DiagList &diags, Result &res, Prover *prover,
              PassState &ps, const ErrorTransfer *tr, unsigned long long &ops) {
  res.values.clear();
  res.key_of_value.clear();
  res.stores.clear();
  res.store_locs.clear();
  res.exprs.assign(m.expr_count(), ExprRange{});
  ops = 0;
  for (const ir::Function *k : m.kernels()) {
    Interp in(m, opt, diags, res, prover, ps, tr);
    in.run_kernel(k);
    ops += in.ops;
    if (ps.fatal)
      return;
  }
  hull_exit_values(ps, res, tr != nullptr);
}

// The name of a cell without its indices: "VsSplit::S[1][2][3]" -> "VsSplit::S".
std::string base_name(const std::string &n) { return n.substr(0, n.find('[')); }

// One finding per statement (or fx::range), however many cells it stores.
void report_violations(const PassState &ps, Result &res, DiagList &diags) {
  for (const auto &[id, rel] : ps.relations) {
    if (rel.contradicted > 0) {
      diags
          .add(FindingId::Annotation, rel.loc,
               "fx::assume contradicts the ranges (and the relations stated before it): Z3 shows that no values "
               "inside them satisfy this relation" +
                   std::string(rel.met > 1 ? " (at " + std::to_string(rel.contradicted) + " of the " +
                                                 std::to_string(rel.met) + " times the analysis meets it)"
                                           : ""))
          .fix = "correct the relation, or the ranges of the values it reads";
    } else if (rel.unusable > 0) {
      diags.add(FindingId::UnprovenRange, rel.loc,
                "fx::assume is not used: the analysis cannot tie it to the values it reads (Z3 is off, it reads "
                "a value before it is set, or an array element at an index the analysis does not know); it "
                "neither proves nor uses it");
    } else if (rel.proven < rel.met) {
      diags
          .add(FindingId::UnprovenRange, rel.loc,
               "fx::assume relation not proven" +
                   std::string(rel.met > 1 ? " (proven at " + std::to_string(rel.proven) + " of the " +
                                                 std::to_string(rel.met) + " times the analysis meets it)"
                                           : "") +
                   ": the analysis assumes it where it uses it (fxscale verify's reference run rejects and counts the trials "
                   "that break it: your own runs must show none)")
          .fix = "what it proves rests on it: the report names those values as assumed";
    }
  }
  std::map<int, std::vector<std::pair<int, PassState::Violation>>> by_node;
  for (auto &[k, v] : ps.violations)
    by_node[v.is_assume ? -2 - k.first : k.first].push_back({k.second, v});
  for (auto &[node, list] : by_node) {
    const PassState::Violation &v0 = list.front().second;
    Interval all = v0.value;
    for (auto &kv : list)
      all = hull(all, kv.second.value);
    if (v0.is_assume && (all.hi < v0.assumed.lo || all.lo > v0.assumed.hi)) {
      // no value the expression can take lies inside: an assumption nothing satisfies
      diags
          .add(FindingId::Annotation, v0.loc,
               "fx::range " + v0.assumed.str() + " contradicts the value's range " + all.str() +
                   ": no value it can take lies inside it, so every result resting on it would be priced for values "
                   "that never occur")
          .fix = "correct the bounds of the fx::range, or the ranges of the values it reads";
      continue;
    }
    if (v0.is_assume) {
      Diag &d = diags.add(FindingId::UnprovenRange, v0.loc,
                          "fx::range assumption not proven: the value's range is " + all.str() +
                              "; the analysis assumes it (checked at run time by the verification build)");
      d.fix = "a tighter range on the inputs it comes from would let the tool prove it";
      continue;
    }
    for (auto &kv : list) // what each store leaves the annotation with (refutation's sides)
      res.unproven_stored[{node, kv.first}] = kv.second.value;
    const ValueRange &vr = res.values[list.front().first];
    const std::string ann = "[" + Interval(vr.annot->lo, vr.annot->hi).str().substr(1);
    std::string what = list.size() == 1 ? "'" + vr.name + "' stays"
                                        : std::to_string(list.size()) + " cells of '" + base_name(vr.name) + "' stay";
    // A bound the values reach exactly (0.9 * 2 + 0.2 = 2) is lost to the analysis' own
    // outward rounding: the hull then prints as the annotation itself, so say by how much.
    const Interval a(vr.annot->lo, vr.annot->hi);
    const double over = std::max(a.lo - all.lo, all.hi - a.hi);
    std::string why;
    if (over > 0 && over <= 1e-9 * std::max(1.0, a.mag()) && vr.scalar == ir::Scalar::Real) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    " (above it by %.2g: the values reach the bound exactly, which the analysis' outward "
                    "rounding cannot prove; a bound with a margin may be)",
                    over);
      why = buf;
    }
    Diag &d = diags.add(FindingId::UnprovenRange, v0.loc,
                        "cannot prove " + what + " inside the annotation " + ann +
                            ": the stored values' range is " + all.str() + why + "; the range is assumed");
    d.notes.push_back({vr.annot->range_loc, "annotation of '" + base_name(vr.name) + "' here"});
    d.fix = "annotate the inputs it is computed from more tightly, saturate it where a physical "
            "bound holds, or restate the bound with fx::range";
  }
}

// FX_WIDE stands on a real value (a scalar, or an array of them) or on a function returning
// one, and an integer's range has integer bounds; anything else is the input's error, at the
// annotation.
bool annotations_hold(const ir::Module &m, DiagList &diags) {
  bool ok = true;
  auto check = [&](const ir::Annot &a, const ir::Type *t, const std::string &what, bool constant = false) {
    while (t && t->kind == ir::Type::ArrayT)
      t = t->elem;
    if (t && t->kind == ir::Type::ScalarT && t->scalar == ir::Scalar::Int && a.has_range &&
        (a.lo != std::floor(a.lo) || a.hi != std::floor(a.hi))) {
      const std::string in = "[" + ir::shortest(std::ceil(a.lo)) + ", " + ir::shortest(std::floor(a.hi)) + "]";
      diags.add(FindingId::Annotation, a.range_loc,
                "the integer " + what + " has the range [" + ir::shortest(a.lo) + ", " + ir::shortest(a.hi) +
                    "], whose bounds are not integers: its values lie in " + in)
          .fix = "write the range with integer bounds";
      ok = false;
    }
    if (!a.wide)
      return;
    std::string why, fix = "remove FX_WIDE here";
    const std::string only = ": only a real value can be held in a double word";
    if (!t) {
      why = ", a function returning nothing" + only;
    } else if (t->kind == ir::Type::StructT) {
      why = ", a struct" + only;
      fix = "put FX_WIDE on the struct's real fields that need it";
    } else if (t->scalar != ir::Scalar::Real) {
      why = (t->scalar == ir::Scalar::Int ? ", an integer" : ", a bool") + only;
    } else if (a.has_price) {
      why = ", which has a dictated price: FX_PRICE fixes a 32-bit interface, and a double word takes the price "
            "fxscale chooses";
      fix = "keep one of FX_WIDE and FX_PRICE";
    } else if (constant) {
      why = ", a constant: constants are emitted in one word; a double word holds a value computed at run time";
      fix = "remove FX_WIDE here (an expression or variable it feeds can be held in a double word)";
    }
    if (why.empty())
      return;
    diags.add(FindingId::Annotation, a.wide_loc, "FX_WIDE on " + what + why).fix = fix;
    ok = false;
  };
  for (const auto &st : m.structs)
    for (const ir::Field &f : st->fields)
      check(f.annot, f.type, "'" + st->name + "::" + f.name + "'");
  for (const ir::Var *g : m.globals) // a constant (a table at its price) is emitted in one word
    check(g->annot, g->type, "'" + g->name + "'", true);
  for (const auto &fn : m.functions) {
    check(fn->ret_annot, fn->ret, "'" + fn->name + "'");
    for (const ir::Var *p : fn->params)
      check(p->annot, p->type, "'" + fn->name + "::" + p->name + "'");
    std::vector<const ir::Var *> locals;
    ir::collect_locals(fn->body, locals);
    for (const ir::Var *v : locals)
      check(v->annot, v->type, "'" + fn->name + "::" + v->name + "'");
  }
  return ok;
}
} // namespace

Result analyze(const ir::Module &m, const Options &opt, DiagList &diags) {
  Result res;
  if (!annotations_hold(m, diags))
    return res;
  Prover prover(opt.z3);
  DiagList scratch;
  PassState p1;
  unsigned long long ops = 0;
  run_pass(m, opt, scratch, res, &prover, p1, nullptr, ops);
  if (p1.fatal) { // nothing after this is meaningful: the input is outside the subset
    diags.add(FindingId::Unsupported, p1.fatal_loc, p1.fatal_msg);
    return res;
  }

  // Pass 2: state from the proven hull of pass 1's stores; entry values of keys pass 1
  // could not prove are assumed.
  PassState p2;
  p2.entry_assumed = p1.unproven;
  // A key whose cells some kernel reads with the host's value, without a kernel that
  // initialises that cell, keeps its annotation (PassState::read_entry).
  auto from_outside = [&](int key) {
    auto it = p1.key_cells.find(key);
    if (it == p1.key_cells.end())
      return false;
    for (const auto &cell : it->second)
      if (p1.read_entry.count(cell) && !p1.initialised.count(cell))
        return true;
    return false;
  };
  if (opt.refine_state)
    for (auto &[key, hull] : p1.store_hull) {
      const ValueRange &vr = res.values[key];
      if (vr.annot && vr.annot->has_range && !p1.unproven.count(key) && !vr.global && !p1.input_keys.count(key) &&
          !from_outside(key))
        p2.entry[key] = hull;
    }
  run_pass(m, opt, scratch, res, &prover, p2, nullptr, ops);
  // Pass 3 (reported): the same entry; only keys pass 2 still could not prove are assumed
  // (the others are kept inside their annotation from this entry: an inductive invariant).
  PassState p3;
  p3.emit = true;
  p3.entry = p2.entry;
  p3.entry_assumed = p2.unproven;
  run_pass(m, opt, diags, res, &prover, p3, nullptr, ops);
  report_violations(p3, res, diags);
  PassState &p2ref = p3;
  res.stats.ops = ops;
  res.stats.z3_queries = prover.queries;
  res.stats.z3_proved = prover.proved;
  res.stats.z3_cached = prover.cached;
  res.stats.z3_skipped = prover.skipped;
  res.stats.z3_ms = prover.spent_ms;
  res.stats.z3_rlimit = prover.rlimit_spent;
  // The value of an assignment holds only what it stores: where a store narrows it (to its
  // variable's annotation, proven or assumed), so is the expression's range, which its price
  // and the reports then follow. A store of many magnitudes (a loop over elements) keeps
  // their hull.
  for (const auto &[id, st] : stored_by_value(m, res)) {
    ExprRange &er = res.exprs[id];
    const ir::Expr *e = m.expr(id);
    if (e->op == ir::Op::Load || e->type != ir::Scalar::Real || !er.seen || !st.hull.bounded() ||
        !er.range.bounded() || !(st.hull.mag() < er.range.mag()))
      continue;
    er.range = meet(er.range, st.hull);
    er.assumed = er.assumed || st.assumed;
  }
  // Keep the pass-2 entry configuration for the roundoff pass.
  res.refined_entry = p2ref.entry;
  res.unproven_entry = p2ref.entry_assumed;
  return res;
}

std::map<int, Stored> stored_by_value(const ir::Module &m, const Result &r) {
  const std::map<int, const ir::Expr *> value_of = ir::assigned_values(m);
  std::map<int, Stored> out;
  for (const auto &[sk, hullv] : r.stores) {
    auto it = value_of.find(sk.first);
    if (it == value_of.end())
      continue;
    const bool assumed = sk.second >= 0 && sk.second < static_cast<int>(r.values.size()) && r.values[sk.second].assumed;
    auto [at, fresh] = out.emplace(it->second->id, Stored{hullv, assumed});
    if (!fresh)
      at->second = {hull(at->second.hull, hullv), at->second.assumed || assumed};
  }
  return out;
}

bool with_errors(const ir::Module &m, const Options &opt, const ErrorTransfer &t, Result &r, DiagList &diags) {
  Result res;
  DiagList scratch;
  PassState ps;
  ps.entry = r.refined_entry;
  ps.entry_assumed = r.unproven_entry;
  Options o = opt;
  o.use_z3 = false; // ranges are the same as pass 2; clamps reproduce them
  unsigned long long ops = 0;
  Prover prover(opt.z3);
  run_pass(m, o, scratch, res, &prover, ps, &t, ops);
  for (const auto &[id, found] : ps.fixed_domain)
    diags.add(FindingId::Domain, found.first, found.second);
  for (size_t fk = 0; fk < res.values.size(); ++fk) {
    const int key = r.key(res.values[fk].value);
    if (key < 0)
      continue;
    const ValueRange &fv = res.values[fk];
    if (!r.values[key].seen && fv.seen) { // read or written only where a branch flips
      r.values[key].seen = true;
      r.values[key].range = fv.range;
      r.values[key].written = r.values[key].written || fv.written;
    }
    r.values[key].err = fv.err;
    r.values[key].taylor = fv.taylor;
    r.values[key].fixed = fv.fixed;
    r.values[key].has_fixed = fv.has_fixed;
  }
  // Stores only the fixed-point code may execute (a branch flip), so that they are emitted.
  for (const auto &[at, hull_] : res.stores) {
    const int key = r.key(res.values[at.second].value);
    if (key < 0 || r.stores.count({at.first, key}))
      continue;
    r.stores[{at.first, key}] = hull_;
    if (res.store_locs.count(at.first))
      r.store_locs[at.first] = res.store_locs.at(at.first);
  }
  for (size_t i = 0; i < r.exprs.size() && i < res.exprs.size(); ++i) {
    // An arm the exact values never take but the fixed-point code may (a branch flip):
    // its values as the roundoff pass saw them, so that it gets a price and is emitted.
    if (!r.exprs[i].seen && res.exprs[i].seen) {
      r.exprs[i].seen = true;
      r.exprs[i].range = res.exprs[i].range;
      r.exprs[i].assumed = res.exprs[i].assumed;
      r.exprs[i].keys.clear();
      for (int k : res.exprs[i].keys)
        if (const int key = r.key(res.values[k].value); key >= 0)
          r.exprs[i].keys.push_back(key);
    } else if (r.exprs[i].seen && res.exprs[i].has_flip) {
      // an expression the exact values reach, and the fixed-point code also through a flipped
      // arm (a helper called from both arms): its price must hold those values too (the
      // plan narrows a stored value's fixed hull to its range)
      r.exprs[i].range = hull(r.exprs[i].range, res.exprs[i].flip_range);
    }
    r.exprs[i].err = res.exprs[i].err;
    r.exprs[i].taylor = res.exprs[i].taylor;
    r.exprs[i].fixed = res.exprs[i].fixed;
    r.exprs[i].has_fixed = res.exprs[i].has_fixed;
  }
  return !ps.fatal;
}

} // namespace fx::ranges
