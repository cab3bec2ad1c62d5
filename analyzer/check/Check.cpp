// Check.cpp: precision-loss, operand-lost and dynamic-range findings (see Check.h).
#include "check/Check.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

namespace fx::check {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// A place as the source spells it: s.x1, t[i], v[2].y ("[...]" for an index that is neither
// a constant nor one variable).
std::string spelled(const ir::Place &p) {
  std::string out = p.root->name;
  const ir::Type *t = p.root->type;
  for (const ir::PathStep &st : p.path) {
    if (!t)
      return out + "...";
    if (st.field >= 0 && t->kind == ir::Type::StructT) {
      const ir::Field &f = t->st->fields[static_cast<size_t>(st.field)];
      out += "." + f.name;
      t = f.type;
    } else if (t->kind == ir::Type::ArrayT) {
      const ir::Expr *i = st.index;
      out += !i ? "[...]"
             : i->op == ir::Op::Const ? "[" + std::to_string(static_cast<long long>(i->value)) + "]"
             : i->op == ir::Op::Load && i->place.path.empty() ? "[" + i->place.root->name + "]"
                                                              : "[...]";
      t = t->elem;
    } else {
      return out + "...";
    }
  }
  return out;
}

std::string describe(const ir::Expr *e) {
  switch (e->op) {
  case ir::Op::Load: return "'" + spelled(e->place) + "'";
  case ir::Op::Const: return "the constant " + num(e->value);
  case ir::Op::Mul: return "the product";
  case ir::Op::Div: return "the quotient";
  case ir::Op::Call: return "the result of '" + e->callee->name + "'";
  default: return std::string("the ") + ir::op_name(e->op);
  }
}

void additions(const ir::Module &m, const ranges::Result &r, const scale::Plan &plan,
               const Options &opt, DiagList &diags) {
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    if ((e->op != ir::Op::Add && e->op != ir::Op::Sub) || e->type != ir::Scalar::Real ||
        !r.exprs[i].seen)
      continue;
    const scale::Price &pr = plan.exprs[i];
    // what each addend's alignment loses is the plan's (scale::Align): check only reports it
    for (int side = 0; side < 2; ++side) {
      const ir::Expr *x = e->args[side];
      const scale::Operand &op = plan.align[i].ops[side];
      if (op.lost <= 0 || (!op.vanishes && op.lost < opt.min_lost_bits))
        continue;
      const ranges::ExprRange &xr = r.exprs[x->id];
      const scale::Price &px = plan.exprs[x->id];
      const double lost = op.lost;
      const double err = opt.rounding == scale::Rounding::Nearest ? 0.5 * pr.price : pr.price;
      const std::string side_s = side == 0 ? "left" : "right";
      if (op.vanishes) {
        Diag &d = diags.add(FindingId::OperandLost, x->loc,
                            "the " + side_s + " operand of '" + (e->op == ir::Op::Add ? "+" : "-") +
                                "' is lost: its range " + xr.range.str() +
                                " is entirely below the result's LSB " + scale::price_str(pr) +
                                " (" + num(pr.price) + "), so it always aligns to 0");
        d.notes.push_back({e->loc, "the result's range " + r.exprs[i].range.str() +
                                       " sets its price to " + scale::price_str(pr)});
        d.fix = "accumulate the small terms separately before adding them, or keep the sum in a "
                "wider (64-bit) accumulator";
      } else {
        Diag &d = diags.add(FindingId::PrecisionLoss, x->loc,
                            "the " + side_s + " operand of '" + (e->op == ir::Op::Add ? "+" : "-") +
                                "' loses " + std::to_string(static_cast<int>(std::floor(lost + 1e-9))) +
                                " bits to alignment (price " + scale::price_str(px) + " -> " +
                                scale::price_str(pr) + "), adding up to " + num(err) + " of error");
        d.notes.push_back({x->loc, describe(x) + " has range " + xr.range.str() + " at price " +
                                       scale::price_str(px)});
        d.notes.push_back({e->loc, "the result's range " + r.exprs[i].range.str() +
                                       " needs the coarser price " + scale::price_str(pr)});
        d.fix = pr.wide ? "narrow the larger operand's range (a tighter annotation of its inputs), or reorder to add "
                          "small terms first (the sum is already a double word)"
                        : "narrow the larger operand's range (a tighter annotation of its inputs), reorder "
                          "to add small terms first, or hold the sum in a double word (FX_WIDE on its variable)";
      }
    }
  }
}

// fmin / fmax: an operand that can win but whose whole range lies below the result's LSB is
// brought to the result's price as 0 wherever it wins (a clamp whose bound is far larger
// than the value, fmax(tiny, huge)): the source selects a value the fixed code drops.
void selections(const ir::Module &m, const ranges::Result &r, const scale::Plan &plan, DiagList &diags) {
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    if ((e->op != ir::Op::Min && e->op != ir::Op::Max) || e->type != ir::Scalar::Real || !r.exprs[i].seen)
      continue;
    const scale::Price &pr = plan.exprs[i];
    if (pr.unbounded || pr.zero || pr.price <= 0)
      continue;
    const bool mn = e->op == ir::Op::Min;
    for (int side = 0; side < 2; ++side) {
      const ir::Expr *x = e->args[side], *y = e->args[1 - side];
      const ranges::ExprRange &xr = r.exprs[x->id], &yr = r.exprs[y->id];
      if (!xr.seen || !yr.seen || !xr.range.bounded() || !(xr.range.mag() > 0) || xr.range.mag() >= pr.price)
        continue;
      const bool can_win = mn ? xr.range.lo <= yr.range.hi : xr.range.hi >= yr.range.lo;
      if (!can_win)
        continue;
      const std::string name = mn ? "fmin" : "fmax";
      Diag &d = diags.add(FindingId::OperandLost, x->loc,
                          "the " + std::string(side == 0 ? "left" : "right") + " operand of '" + name +
                              "' is lost where it wins: its range " + xr.range.str() +
                              " is entirely below the result's LSB " + scale::price_str(pr) + " (" +
                              num(pr.price) + "), so the result is 0 there");
      d.notes.push_back({e->loc, "the result's range " + r.exprs[i].range.str() + " sets its price to " +
                                     scale::price_str(pr)});
      d.fix = "clamp with bounds of the value's own magnitude, or keep the selection of values of one "
              "magnitude in its own variable";
    }
  }
}

int significant_bits(double mig, double price) {
  return mig < price ? 0 : static_cast<int>(std::floor(std::log2(mig / price))) + 1;
}

void dynamic_range(const ir::Module &m, const ranges::Result &r, const scale::Plan &plan,
                   const Options &opt, DiagList &diags) {
  (void)m;
  for (size_t k = 0; k < r.values.size(); ++k) {
    const ranges::ValueRange &v = r.values[k];
    const scale::Price &p = plan.keys[k];
    if (!v.seen || v.scalar != ir::Scalar::Real || p.price <= 0 || p.unbounded || v.global)
      continue;
    // Below every price fxscale uses: held at the finest (2^kMinExp), its largest values keep
    // few bits or none (an input of range +-1e-300 was always 0, and nothing said so).
    if (p.pow2 && !p.zero && !p.dictated && p.exp == scale::kMinExp && v.range.mag() > 0 &&
        p.raw_max < std::ldexp(1.0, p.word_bits - 2)) {
      const int kept = significant_bits(v.range.mag(), p.price);
      diags.add(FindingId::DynamicRange, v.decl_loc,
                "'" + v.name + "' ranges over " + v.range.str() + ", below the finest price fxscale uses (" +
                    scale::price_str(p) + "): held at it, its largest values keep " + std::to_string(kept) +
                    " significant bits" + (kept == 0 ? " (it is always 0)" : ""))
          .fix = "state the value in a unit that brings it near unit size (scale by a known factor)";
      continue;
    }
    if (v.range.contains_zero())
      continue;
    const int bits = significant_bits(v.range.mig(), p.price);
    if (bits < opt.min_significant_bits)
      diags.add(FindingId::DynamicRange, v.decl_loc,
                "'" + v.name + "' spans " + v.range.str() + " (" +
                    num(std::log2(v.range.mag() / v.range.mig())) + " bits of magnitude): at price " +
                    scale::price_str(p) + " its smallest values keep " + std::to_string(bits) +
                    " significant bits");
  }
  // Stores: per statement, the worst cell.
  struct Worst {
    int bits = 1 << 30;
    int key = -1;
    ranges::Interval value;
    int cells = 0;
  };
  std::map<int, Worst> per_stmt;
  for (auto &[sk, hullv] : r.stores) {
    const ranges::ValueRange &v = r.values[sk.second];
    const scale::Price &p = plan.keys[sk.second];
    if (v.scalar != ir::Scalar::Real || hullv.contains_zero() || p.price <= 0 || p.unbounded)
      continue;
    const int bits = significant_bits(hullv.mig(), p.price);
    if (bits >= opt.min_significant_bits)
      continue;
    Worst &w = per_stmt[sk.first];
    ++w.cells;
    if (bits < w.bits) {
      w.bits = bits;
      w.key = sk.second;
      w.value = hullv;
    }
  }
  // Locations of statements: find them through the stores' keys (statement ids are dense
  // in the module, but the IR keeps no table of statements: use the first expr location).
  for (auto &[sid, w] : per_stmt) {
    const ranges::ValueRange &v = r.values[w.key];
    const scale::Price &p = plan.keys[w.key];
    ir::SrcLoc loc = r.store_locs.count(sid) ? r.store_locs.at(sid) : v.decl_loc;
    Diag &d = diags.add(FindingId::DynamicRange, loc,
                        "value stored into '" + v.name + "' ranges over " + w.value.str() +
                            ", but the price of '" + v.name + "' (" + scale::price_str(p) +
                            ", set by its range " + v.range.str() + ") keeps only " +
                            std::to_string(w.bits) + " significant bits of its smallest values" +
                            (w.bits == 0 ? " (they round to zero)" : "") +
                            (w.cells > 1 ? "; " + std::to_string(w.cells) + " cells affected" : ""));
    d.notes.push_back({v.decl_loc, "'" + v.name + "' is declared here; one price holds all its values"});
    d.fix = "normalise the value (scale by a known factor, e.g. a prior sigma) so its range "
            "is near unit size, or use a square-root / normalised form";
  }
}


// Stores: a value rounded to a much coarser price by its destination (one variable used for
// values of very different sizes) loses bits like an aligned addend does.
void stores(const ir::Module &m, const ranges::Result &r, const scale::Plan &plan, const Options &opt,
            DiagList &diags) {
  const std::map<int, const ir::Expr *> value_of = ir::assigned_values(m); // stmt id -> its value
  struct Worst {
    double bits = 0;
    int key = -1;
    scale::Price from; // the price the bits are counted from
  };
  std::map<int, Worst> per_stmt;
  // The other way round: a destination finer than the stored expression, whose one price the
  // expression's other values set (a loop body's product over elements of very different
  // sizes, a helper called with them): the value was rounded to that price before the store.
  std::map<int, Worst> shared;
  // A double word (an FX_WIDE operand's sum, formed in 64 bits) stored into a one-word
  // variable that feeds a double word again: the bits below the variable's price are gone,
  // whatever the variable's range
  // (d = n.dist + v * dt, n.dist FX_WIDE, d not: the accumulation the annotation asked for is
  // rounded to one word every step, and stored back into the double word).
  std::map<int, Worst> narrowed;
  // ... only where the one word flows back into a double word (the accumulation round trip):
  // the keys whose values some store into a double word reads, directly or through other
  // variables. A double word narrowed into an interface (an estimate handed on in one word)
  // is the design, not a loss.
  std::set<int> feeds_wide;
  {
    auto loads = [&](const ir::Expr *e, std::set<int> &into) {
      std::vector<const ir::Expr *> todo{e};
      while (!todo.empty()) {
        const ir::Expr *x = todo.back();
        todo.pop_back();
        if (x->op == ir::Op::Load && x->id < static_cast<int>(r.exprs.size()))
          into.insert(r.exprs[x->id].keys.begin(), r.exprs[x->id].keys.end());
        for (const ir::Expr *a : x->args)
          todo.push_back(a);
      }
    };
    for (bool grew = true; grew;) {
      grew = false;
      for (auto &[sk, hull_] : r.stores) {
        auto it = value_of.find(sk.first);
        if (it == value_of.end() || !(plan.keys[sk.second].wide || feeds_wide.count(sk.second)))
          continue;
        const size_t before = feeds_wide.size();
        loads(it->second, feeds_wide);
        grew = grew || feeds_wide.size() != before;
      }
    }
  }
  auto note = [](std::map<int, Worst> &worst, int sid, double bits, int key, const scale::Price &from) {
    Worst &w = worst[sid];
    if (bits > w.bits)
      w = {bits, key, from};
  };
  for (auto &[sk, hullv] : r.stores) {
    auto it = value_of.find(sk.first);
    if (it == value_of.end() || it->second->type != ir::Scalar::Real)
      continue;
    const scale::Price &pv = plan.exprs[it->second->id], &pk = plan.keys[sk.second];
    if (pv.price <= 0 || pk.price <= 0 || pv.unbounded || pk.unbounded || hullv.mag() == 0 || pk.price == pv.price)
      continue;
    // Bits are counted from the finest price the destination's word would give the stored
    // values themselves: bits below that no variable of this word could keep (a quotient
    // formed in 64 bits, at a price far finer than any word holds, stored into the variable
    // its own range prices) are not lost to the variable's other sizes.
    const scale::Price own = scale::pow2_price(hullv.mag(), pk.wide ? scale::kWideBits : plan.word_bits);
    const bool own_priced = !own.unbounded && own.price > 0;
    // (sums, negations, min and max: a product's or a quotient's 64-bit intermediate is how
    // any product is formed, not a double word the source asked for)
    const ir::Op op = it->second->op;
    if (pv.wide && !pk.wide && pk.price > pv.price && feeds_wide.count(sk.second) &&
        (op == ir::Op::Add || op == ir::Op::Sub || op == ir::Op::Neg || op == ir::Op::Min || op == ir::Op::Max))
      note(narrowed, sk.first, scale::shift_bits(pv.price, pk.price), sk.second, pv);
    if (pk.price < pv.price) {
      // a load carries its variable's price: where that lost bits, the store into the
      // variable is the finding
      if (it->second->op != ir::Op::Load && own_priced)
        note(shared, sk.first, scale::shift_bits(std::max(own.price, pk.price), pv.price), sk.second, pv);
    } else if (hullv.contains_zero()) { // a range away from zero is fx-dynamic-range's finding
      const scale::Price &from = own_priced && own.price > pv.price ? own : pv;
      note(per_stmt, sk.first, scale::shift_bits(from.price, pk.price), sk.second, from);
    }
  }
  // One finding per statement: its value, its worst destination, where the store is.
  auto report = [&](const std::map<int, Worst> &worst, bool at_destination) {
    for (auto &[sid, w] : worst) {
      if (w.bits < opt.min_lost_bits || (&worst != &narrowed && narrowed.count(sid) &&
                                          narrowed.at(sid).bits >= opt.min_lost_bits))
        continue;
      const ir::Expr *v = value_of.at(sid);
      const ranges::ValueRange &dst = r.values[w.key];
      const scale::Price &pk = plan.keys[w.key];
      const ir::SrcLoc loc = r.store_locs.count(sid) ? r.store_locs.at(sid) : v->loc;
      const std::string lost = "the value stored into '" + dst.name + "' loses " +
                               std::to_string(static_cast<int>(std::floor(w.bits + 1e-9))) + " bits";
      if (&worst == &narrowed) {
        Diag &d = diags.add(FindingId::PrecisionLoss, loc,
                            lost + ": a double word at price " + scale::price_str(w.from) + " is narrowed to '" +
                                dst.name + "''s one word at " + scale::price_str(pk));
        d.notes.push_back({dst.decl_loc, "'" + dst.name + "' is one word"});
        d.fix = "put FX_WIDE on '" + dst.name + "' to keep the double word";
        continue;
      }
      if (at_destination) {
        Diag &d = diags.add(FindingId::PrecisionLoss, loc,
                            lost + " (price " + scale::price_str(w.from) + " -> " + scale::price_str(pk) +
                                "): its range " + r.exprs[v->id].range.str() + " is stored at the price set by '" +
                                dst.name + "''s whole range " + dst.range.str());
        d.notes.push_back({dst.decl_loc, "'" + dst.name + "' holds values of very different sizes"});
        d.fix = "use a separate variable for each magnitude (a variable per meaning), so each gets its own price";
        continue;
      }
      const auto st = r.stores.find({sid, w.key});
      Diag &d = diags.add(FindingId::PrecisionLoss, loc,
                          lost + ": it is formed at price " + scale::price_str(w.from) +
                              ", which the expression's whole range " + r.exprs[v->id].range.str() +
                              " sets (one price for every iteration or call), while its own values " +
                              (st != r.stores.end() ? st->second.str() : dst.range.str()) + " would keep them ('" +
                              dst.name + "' is at " + scale::price_str(pk) + ")");
      d.notes.push_back({v->loc, "one expression computes values of very different sizes here"});
      d.fix = "compute each magnitude in its own expression (a statement per element instead of a loop over "
              "elements of different sizes, or a variable per meaning), so each gets its own price";
    }
  };
  report(narrowed, false);
  report(per_stmt, true);
  report(shared, false);
}

} // namespace

namespace {
// A divisor whose exact range excludes zero but whose fixed-point value can be zero (its
// price is too coarse for its smallest magnitudes): the emitted division may divide by 0.
void fixed_divisors(const ir::Module &m, const ranges::Result &r, const scale::Plan &plan, DiagList &diags) {
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    if (e->op != ir::Op::Div || !r.exprs[i].seen)
      continue;
    const ir::Expr *d = e->args[1];
    const ranges::ExprRange &dr = r.exprs[d->id];
    if (dr.range.contains_zero())
      continue;
    if (d->type == ir::Scalar::Int) {
      // an integer made from a rounded real (n = (int)(y * 3)) carries that real's error: the
      // fixed-point code's integer can be another, 0 among them
      const ranges::Interval fixed =
          dr.has_fixed ? dr.fixed
                       : ranges::Interval(std::ceil(dr.range.lo - dr.err), std::floor(dr.range.hi + dr.err));
      if (!(dr.err > 0) || !fixed.contains_zero())
        continue;
      Diag &g = diags.add(FindingId::Domain, d->loc,
                          "the integer divisor's range " + dr.range.str() +
                              " excludes zero, but it is made from a rounded real and the fixed-point code's "
                              "integer can differ from it by " + num(dr.err) + ": it can be zero " +
                              fixed.str());
      g.fix = "keep the real the divisor is truncated from away from the integer boundary next to zero (or "
              "divide by a saturated value)";
      continue;
    }
    if (!dr.has_fixed || !dr.fixed.contains_zero())
      continue;
    Diag &g = diags.add(FindingId::Domain, d->loc,
                        "the divisor's range " + dr.range.str() + " excludes zero, but at its price " +
                            scale::price_str(plan.exprs[d->id]) + " its fixed-point value can be zero " +
                            dr.fixed.str());
    g.fix = "keep the divisor's range narrow enough for a price finer than its smallest magnitude (or "
            "divide by a saturated value)";
  }
}
} // namespace

namespace {
// An array index made from a rounded real (a truncation that rounding can move): the
// emitted code may read or write another cell than the exact program, which no error bound
// of a value describes.
void moving_indices(const ir::Module &m, const ranges::Result &r, DiagList &diags) {
  std::set<int> seen;
  auto place = [&](const ir::Place &p) {
    for (const ir::PathStep &st : p.path) {
      if (st.field >= 0 || !seen.insert(st.index->id).second)
        continue;
      const ranges::ExprRange &ir_ = r.exprs[st.index->id];
      if (!ir_.seen || !(ir_.err > 0))
        continue;
      Diag &d = diags.add(FindingId::Domain, st.index->loc,
                          "the array index's fixed-point value can differ from the exact one by up to " +
                              num(ir_.err) + " (it is truncated from a rounded real): the emitted code may " +
                              "use another element");
      d.fix = "index with an integer that does not come from a real (a loop counter, an input), or round the "
              "real away from the integer boundaries before truncating";
    }
  };
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    if (e->op == ir::Op::Load)
      place(e->place);
    for (const ir::Place &p : e->ref_args)
      place(p);
  }
  ir::each_stmt(m, [&](const ir::Stmt *s) {
    if (s->kind == ir::Stmt::Assign || s->kind == ir::Stmt::Copy)
      place(s->lhs);
    if (s->kind == ir::Stmt::Copy)
      place(s->src);
  });
}
} // namespace

void run(const ir::Module &m, const ranges::Result &r, const scale::Plan &plan, const Options &opt,
         DiagList &diags) {
  moving_indices(m, r, diags);
  additions(m, r, plan, opt, diags);
  selections(m, r, plan, diags);
  stores(m, r, plan, opt, diags);
  dynamic_range(m, r, plan, opt, diags);
  fixed_divisors(m, r, plan, diags);
}

} // namespace fx::check
