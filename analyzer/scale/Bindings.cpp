// Bindings.cpp: the cells a reference parameter stands for (see Scale.h, bound_cells).
#include "scale/Scale.h"

#include "ir/Values.h"

#include <algorithm>
#include <cmath>

namespace fx::scale {

namespace {
// The base of a place (its innermost struct field, or its root) and the index steps below it.
struct Base {
  const ir::StructType *st = nullptr;
  int field = -1;
  std::vector<const ir::PathStep *> tail;
  std::vector<int64_t> dims; // the arrays below the base, outermost first
};

Base base_of(const ir::Place &p) {
  Base b;
  const ir::Type *t = p.root->type, *below = p.root->type;
  for (const ir::PathStep &st : p.path) {
    if (st.field >= 0) {
      b.st = t->st;
      b.field = st.field;
      t = t->st->fields[st.field].type;
      below = t;
      b.tail.clear();
    } else {
      b.tail.push_back(&st);
      t = t->elem;
    }
  }
  for (const ir::Type *x = below; x->kind == ir::Type::ArrayT; x = x->elem)
    b.dims.push_back(x->length);
  return b;
}

} // namespace

std::vector<int64_t> base_dims(const ir::Place &p) { return base_of(p).dims; }

namespace {
bool keyless(const ir::Var *v) { return v->kind == ir::Var::Param && v->is_ref; }

bool bound(const ir::Module &m, const ranges::Result &r, const ir::Var *param, int64_t n,
           std::vector<std::set<int>> &out, int depth) {
  if (depth > 16) // a chain of helpers this deep is a recursion (which the analysis refuses)
    return false;
  out.assign(static_cast<size_t>(n), {});
  // A kernel's own reference parameter: the host binds it, and its cells are the
  // parameter's (f(const double (&in)[2], double (&out)[2]), out[0] and out[1] at their prices).
  for (const auto &fn : m.functions)
    if (fn->is_kernel && std::find(fn->params.begin(), fn->params.end(), param) != fn->params.end())
      for (int64_t j = 0; j < n; ++j) {
        const int v = m.values().cell(param, j);
        const int k = v >= 0 ? r.key(v) : -1;
        if (k >= 0 && r.values[k].seen)
          out[j].insert(k);
      }
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    if (e->op != ir::Op::Call || !e->callee)
      continue;
    size_t ri = 0;
    for (const ir::Var *p : e->callee->params) {
      if (!p->is_ref)
        continue;
      if (ri >= e->ref_args.size())
        return false;
      const ir::Place &b = e->ref_args[ri++];
      if (p != param)
        continue;
      const Base base = base_of(b);
      if (base.tail.size() > base.dims.size())
        return false;
      // every row the binding's indices can name: a constant as it is, any other any row
      std::vector<int64_t> offsets = {0};
      for (size_t k = 0; k < base.tail.size(); ++k) {
        const ir::Expr *ix = base.tail[k]->index;
        const int64_t d = base.dims[k];
        std::vector<int64_t> next;
        const bool constant = ix && ix->op == ir::Op::Const && ix->value >= 0 && ix->value < static_cast<double>(d);
        for (int64_t o : offsets)
          for (int64_t row = constant ? static_cast<int64_t>(ix->value) : 0;
               row < (constant ? static_cast<int64_t>(ix->value) + 1 : d); ++row)
            next.push_back(o * d + row);
        if (next.size() > 4096)
          return false;
        offsets = std::move(next);
      }
      int64_t below = 1;
      for (size_t k = base.tail.size(); k < base.dims.size(); ++k)
        below *= base.dims[k];
      if (below != n)
        return false;
      if (!base.st && keyless(b.root)) {
        int64_t total = 1;
        for (int64_t d : base.dims)
          total *= d;
        std::vector<std::set<int>> outer;
        if (!bound(m, r, b.root, total, outer, depth + 1))
          return false;
        for (int64_t o : offsets)
          for (int64_t j = 0; j < n; ++j)
            out[j].insert(outer[o * n + j].begin(), outer[o * n + j].end());
        continue;
      }
      for (int64_t o : offsets)
        for (int64_t j = 0; j < n; ++j) {
          const int v = base.st ? m.values().field(base.st, base.field, o * n + j) : m.values().cell(b.root, o * n + j);
          const int k = v >= 0 ? r.key(v) : -1;
          if (k >= 0 && r.values[k].seen) // (a call no execution reaches binds nothing)
            out[j].insert(k);
        }
    }
  }
  return true;
}
} // namespace

bool bound_cells(const ir::Module &m, const ranges::Result &r, const ir::Var *param, int64_t n,
                 std::vector<std::set<int>> &out) {
  return bound(m, r, param, n, out, 0);
}

int64_t real_ref_elements(const ir::Var *p) {
  if (p->kind != ir::Var::Param || !p->is_ref)
    return 0;
  int64_t n = 1;
  const ir::Type *t = p->type;
  for (; t->kind == ir::Type::ArrayT; t = t->elem)
    n *= t->length;
  return t->kind == ir::Type::ScalarT && t->scalar == ir::Scalar::Real ? n : 0;
}

void unify_bound(const ir::Module &m, const ranges::Result &r, Plan &plan, const Locks *locks, DiagList &diags) {
  // each reference parameter of a real scalar or array type: its elements' cells
  std::vector<std::vector<std::set<int>>> groups;
  for (const auto &fn : m.functions)
    for (const ir::Var *p : fn->params) {
      const int64_t n = real_ref_elements(p);
      if (n == 0)
        continue;
      std::vector<std::set<int>> cells;
      if (bound_cells(m, r, p, n, cells))
        groups.push_back(std::move(cells));
    }
  // the coarsest price of each element's cells for all of them, until nothing moves (a cell
  // bound to two parameters joins both groups); only powers of two the plan chose itself
  for (bool moved = true; moved;) {
    moved = false;
    for (const auto &g : groups)
      for (const std::set<int> &cells : g) {
        if (cells.size() < 2)
          continue;
        bool free = true;
        int coarsest = kMinExp;
        for (int k : cells) {
          const Price &p = plan.keys[k];
          free = free && r.values[k].scalar == ir::Scalar::Real && p.pow2 && !p.dictated && !p.wide && !p.unbounded &&
                 p.price > 0;
          coarsest = std::max(coarsest, p.exp);
        }
        if (!free)
          continue; // emit refuses what one price cannot serve (emit/Emit.cpp)
        for (int k : cells) {
          if (plan.keys[k].exp == coarsest)
            continue;
          const ranges::ValueRange &v = r.values[k];
          Price p = dictated_price(std::ldexp(1.0, coarsest), held_mag(v.range, v.has_fixed, v.fixed), plan.word_bits);
          p.dictated = false;
          if (const auto lock = locks ? locks->find(v.name) : Locks::const_iterator(); locks && lock != locks->end()) {
            // a locked price that the binding moves: named, as every price that must move is
            std::string others;
            for (int o : cells)
              if (o != k)
                others += (others.empty() ? "" : ", ") + r.values[o].name;
            Diag &d = diags.add(FindingId::LockMoved, v.decl_loc,
                                "the price of '" + v.name + "' must move from its locked " + price_str(plan.keys[k]) +
                                    " to " + price_str(p) + ": a helper's reference parameter is bound to it and to " +
                                    others + ", and the one emitted helper reads them at one price");
            d.fix = "accept the new price (analyze --baseline FILE --accept, and lock that), or call the helper "
                    "with arguments of one size";
          }
          plan.keys[k] = p;
          moved = true;
        }
      }
  }
}

} // namespace fx::scale
