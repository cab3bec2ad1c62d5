// Relate.cpp: fx::assume statements in the abstract interpreter (see Interp.h): a relation's
// nodes over the current symbolic values, its judgement by Z3, the facts later Z3 queries
// get, and the narrowing of a value compared with a bound.
#include "range/Interp.h"

namespace fx::ranges {

int Interp::relation_node(const ir::Expr *e, Frame &f) {
  switch (e->op) {
  case ir::Op::Const: return syms_.constant(e->value);
  case ir::Op::Load: {
    const std::vector<int64_t> cells = resolve(e->place, f, e->loc);
    if (cells.size() != 1 || !mem_[cells[0]].init)
      return -1;
    AVal &v = mem_[cells[0]];
    if (v.sym < 0)
      v.sym = syms_.leaf(v.range());
    return v.sym;
  }
  case ir::Op::ToReal: return relation_node(e->args[0], f);
  case ir::Op::Neg: {
    const int a = relation_node(e->args[0], f);
    return a < 0 ? -1 : syms_.op(ir::Op::Neg, a, -1, -syms_[a].iv);
  }
  default: { // + - *
    const int a = relation_node(e->args[0], f), b = relation_node(e->args[1], f);
    if (a < 0 || b < 0)
      return -1;
    const Interval &x = syms_[a].iv, &y = syms_[b].iv;
    const Interval iv = e->op == ir::Op::Add   ? x + y
                        : e->op == ir::Op::Sub ? x - y
                        : a == b               ? sqr(x)
                                               : x * y;
    return syms_.op(e->op, a, b, iv);
  }
  }
}

bool Interp::relation_atoms(const ir::Expr *e, Frame &f, std::vector<SymRelation> &out,
                            std::vector<const ir::Expr *> &atoms) {
  if (e->op == ir::Op::And) {
    const bool a = relation_atoms(e->args[0], f, out, atoms);
    return relation_atoms(e->args[1], f, out, atoms) && a;
  }
  SymRelation r;
  r.op = e->op;
  r.a = relation_node(e->args[0], f);
  r.b = relation_node(e->args[1], f);
  out.push_back(r);
  atoms.push_back(e);
  return r.a >= 0 && r.b >= 0;
}

// x OP y with x one cell's value: x's range is met with the bound y's range gives (as a
// branch's condition refines it); narrowed bounds rest on the relation unless it is proven.
bool Interp::relation_bound(const ir::Expr *atom, const SymRelation &r, Frame &f, int assumed_by) {
  bool narrowed = false;
  for (int side = 0; side < 2; ++side) {
    const ir::Expr *x = atom->args[side];
    const int other = side == 0 ? r.b : r.a;
    const ir::Op o = side == 1 ? mirrored(r.op) : r.op;
    // x * x <= y (or <): |x| <= sqrt(y), for x one value read twice
    const bool square = x->op == ir::Op::Mul && x->args[0]->op == ir::Op::Load && x->args[1]->op == ir::Op::Load &&
                        (o == ir::Op::Le || o == ir::Op::Lt);
    if (square)
      x = x->args[0];
    if (x->op != ir::Op::Load || other < 0)
      continue;
    const std::vector<int64_t> cells = resolve(x->place, f, x->loc);
    if (cells.size() != 1 || !mem_[cells[0]].init)
      continue;
    if (square) {
      const std::vector<int64_t> second = resolve(atom->args[side]->args[1]->place, f, x->loc);
      if (second.size() != 1 || second[0] != cells[0])
        continue;
    }
    const Interval yr = syms_[other].iv;
    AVal &v = mem_[cells[0]];
    const Interval before = v.range();
    Interval b = bound_of(o, yr, x->type);
    if (square) {
      if (!(yr.hi >= 0))
        continue;
      const double root = sqrt(Interval(0.0, yr.hi)).hi; // outward rounded
      b = Interval(-root, root);
    }
    const Interval after = meet(before, b);
    if (after == before)
      continue;
    v.iv = after;
    v.vid = next_vid_++;
    if (assumed_by >= 0) {
      v.assumed_lo = v.assumed_lo || after.lo > before.lo;
      v.assumed_hi = v.assumed_hi || after.hi < before.hi;
      v.why = assumed_by;
    }
    narrowed = true;
  }
  return narrowed;
}

void Interp::relate(const ir::Stmt *s, Frame &f) {
  PassState::RelationSeen &seen = ps_.relations[s->id];
  seen.loc = s->loc;
  ++seen.met;
  std::vector<SymRelation> atoms;
  std::vector<const ir::Expr *> exprs;
  const bool tied = relation_atoms(s->relation, f, atoms, exprs);
  const bool z3 = tied && prover_ && opt_.use_z3;
  // The reported pass judges it (the earlier ones use it as an assumption: what they find
  // is not reported); the roundoff passes (which use no Z3, and run over input boxes too,
  // where a relation may exclude a whole box) take it as it stands.
  Verdict v = Verdict::Unknown;
  if (z3 && !tr_ && ps_.emit) {
    v = prover_->judge(syms_, atoms, known_facts(), 3000000 + s->id);
    seen.proven += v == Verdict::Proven;
    seen.contradicted += v == Verdict::Contradicted;
    if (v == Verdict::Contradicted)
      return;
  }
  const int assumed_by = !tr_ && ps_.emit && v != Verdict::Proven ? s->relation->id : -1;
  bool bounded = false;
  for (size_t i = 0; i < atoms.size(); ++i)
    bounded = relation_bound(exprs[i], atoms[i], f, assumed_by) || bounded;
  if (z3)
    for (const SymRelation &a : atoms)
      facts_.push_back({a, v == Verdict::Proven ? -1 : s->relation->id});
  else if (!bounded)
    ++seen.unusable;
}

std::vector<SymRelation> Interp::known_facts() const {
  std::vector<SymRelation> known;
  for (const Fact &k : facts_)
    known.push_back(k.rel);
  return known;
}

bool Interp::prove_within(int sym, double lo, double hi, int site, int &assumed_by) {
  assumed_by = -1;
  // Relations are Z3's hypotheses in the reported pass only: the earlier passes (which find
  // the state's entry) prove without them, so a state annotation that only a relation proves
  // stays assumed there, never the other way round; their Z3 queries are what made relations
  // cost time.
  std::vector<SymRelation> used;
  if (!prover_->proves_within(syms_, sym, lo, hi, site, ps_.emit ? known_facts() : std::vector<SymRelation>{},
                              &used))
    return false;
  for (const SymRelation &u : used)
    for (const Fact &k : facts_)
      if (k.assumed_by >= 0 && k.rel.op == u.op && k.rel.a == u.a && k.rel.b == u.b)
        assumed_by = k.assumed_by;
  return true;
}

std::string Interp::resting_on(int why) const {
  return std::string(m_.expr(why)->type == ir::Scalar::Bool ? "rests on the fx::assume relation at "
                                                            : "rests on the fx::range assumption at ") +
         m_.loc_str(m_.expr(why)->loc);
}

ir::Op mirrored(ir::Op o) { // y OP x  ==  x OP' y
  return o == ir::Op::Lt ? ir::Op::Gt : o == ir::Op::Le ? ir::Op::Ge : o == ir::Op::Gt ? ir::Op::Lt : ir::Op::Le;
}

Interval bound_of(ir::Op o, const Interval &y, ir::Scalar x_type) {
  const double gap = x_type == ir::Scalar::Int ? 1.0 : 0.0; // x < y for integers: x <= y - 1
  Interval b = Interval::top();
  if (o == ir::Op::Lt) b.hi = y.hi - gap;
  if (o == ir::Op::Le) b.hi = y.hi;
  if (o == ir::Op::Gt) b.lo = y.lo + gap;
  if (o == ir::Op::Ge) b.lo = y.lo;
  return b;
}

} // namespace fx::ranges
