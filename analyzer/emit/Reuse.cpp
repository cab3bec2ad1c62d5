// Reuse.cpp: values the emitted code computes once (see Emitter.h, "reuse").
//
// Two kinds, both decided on the texts of the first pass (a text is a node's C expression:
// equal texts over the same variables are the same integer computation):
//   common subexpression  a text several statements of one block (or one statement twice)
//                         evaluate, with no write between them to any variable it reads:
//                         a temp declared before the first of them;
//   loop-invariant value  a text a loop's body evaluates on every iteration (not under an if,
//                         a ?: arm or the right of && ||) that reads nothing the loop
//                         writes: a temp declared before the loop (the loop runs at least
//                         once and has no return, so the value is computed anyway).
// A write through a reference parameter counts as a write to every reference parameter whose
// type holds its type or is held by it: the caller may bind the two to overlapping objects,
// and the emitted pointers then alias.
#include "emit/Emitter.h"

#include <algorithm>
#include <functional>

namespace fx::emit {

namespace {

using VarSet = std::set<const ir::Var *>;

// What the calls inside an expression may write: the places bound to non-const references.
void call_writes(const ir::Expr *e, VarSet &out) {
  if (!e)
    return;
  for (const ir::Expr *a : e->args)
    call_writes(a, out);
  if (e->op != ir::Op::Call)
    return;
  size_t ri = 0;
  for (const ir::Var *p : e->callee->params)
    if (p->is_ref) {
      if (!p->is_const && ri < e->ref_args.size())
        out.insert(e->ref_args[ri].root);
      ++ri;
    }
}

void writes(const std::vector<const ir::Stmt *> &body, VarSet &out);
void writes(const ir::Stmt *s, VarSet &out) {
  switch (s->kind) {
  case ir::Stmt::Assign:
  case ir::Stmt::Copy: out.insert(s->lhs.root); break;
  case ir::Stmt::Decl: out.insert(s->var); break;
  case ir::Stmt::For: out.insert(s->var); break;
  default: break;
  }
  call_writes(s->value, out);
  call_writes(s->cond, out);
  for (const ir::PathStep &st : s->lhs.path)
    call_writes(st.index, out);
  writes(s->body, out);
  writes(s->other, out);
}
void writes(const std::vector<const ir::Stmt *> &body, VarSet &out) {
  for (const ir::Stmt *s : body)
    writes(s, out);
}

bool is_ref_param(const ir::Var *v) { return v->kind == ir::Var::Param && v->is_ref; }

bool same_type(const ir::Type *a, const ir::Type *b) {
  if (a == b)
    return true;
  if (a->kind != b->kind)
    return false;
  switch (a->kind) {
  case ir::Type::ScalarT: return a->scalar == b->scalar;
  case ir::Type::ArrayT: return a->length == b->length && same_type(a->elem, b->elem);
  case ir::Type::StructT: return a->st == b->st;
  }
  return false;
}
// An object of type a has a subobject of type b (or is one).
bool contains(const ir::Type *a, const ir::Type *b) {
  if (same_type(a, b))
    return true;
  if (a->kind == ir::Type::ArrayT)
    return contains(a->elem, b);
  if (a->kind == ir::Type::StructT)
    for (const ir::Field &f : a->st->fields)
      if (contains(f.type, b))
        return true;
  return false;
}
// Two reference parameters may name overlapping objects when one's type holds the other's
// (a VsParams& may be bound to the xhat of a const VsState&).
bool may_alias(const ir::Var *a, const ir::Var *b) {
  return a == b || (is_ref_param(a) && is_ref_param(b) && (contains(a->type, b->type) || contains(b->type, a->type)));
}

bool conflict(const VarSet &r, const VarSet &w) {
  for (const ir::Var *x : r)
    for (const ir::Var *y : w)
      if (may_alias(x, y))
        return true;
  return false;
}

bool has_return(const std::vector<const ir::Stmt *> &body) {
  for (const ir::Stmt *s : body)
    if (s->kind == ir::Stmt::Return || has_return(s->body) || has_return(s->other))
      return true;
  return false;
}

bool runs(const ir::Stmt *s) { return s->step > 0 ? s->from < s->to : s->from > s->to; }

bool contains_call(const ir::Expr *e) {
  if (e->op == ir::Op::Call)
    return true;
  for (const ir::Expr *a : e->args)
    if (contains_call(a))
      return true;
  return false;
}

struct Access {
  const ir::Place *p;
  bool write;
  bool whole; // a copy or a reference binding: any cell of the root
};
void accesses(const ir::Place &p, bool write, bool whole, std::vector<Access> &out);
void accesses(const ir::Expr *e, std::vector<Access> &out) {
  if (!e)
    return;
  if (e->op == ir::Op::Load)
    accesses(e->place, false, false, out);
  for (const ir::Expr *a : e->args)
    accesses(a, out);
  for (const ir::Place &p : e->ref_args)
    accesses(p, true, true, out);
}
void accesses(const ir::Place &p, bool write, bool whole, std::vector<Access> &out) {
  for (const ir::PathStep &st : p.path)
    if (st.index)
      accesses(st.index, out);
  out.push_back({&p, write, whole});
}
// In evaluation order: a statement's reads before its store.
void accesses(const std::vector<const ir::Stmt *> &body, std::vector<Access> &out, VarSet &declared) {
  for (const ir::Stmt *s : body) {
    switch (s->kind) {
    case ir::Stmt::Assign:
      accesses(s->value, out);
      accesses(s->lhs, true, false, out);
      break;
    case ir::Stmt::Copy:
      accesses(s->src, false, true, out);
      accesses(s->lhs, true, true, out);
      break;
    case ir::Stmt::Decl:
      declared.insert(s->var);
      accesses(s->value, out);
      break;
    case ir::Stmt::For: declared.insert(s->var); break;
    default:
      accesses(s->value, out);
      accesses(s->cond, out);
      break;
    }
    accesses(s->body, out, declared);
    accesses(s->other, out, declared);
  }
}

} // namespace

void reads(const ir::Expr *e, std::set<const ir::Var *> &out) {
  if (!e)
    return;
  if (e->op == ir::Op::Load) {
    out.insert(e->place.root);
    reads(e->place, out);
  }
  for (const ir::Expr *a : e->args)
    reads(a, out);
  for (const ir::Place &p : e->ref_args) {
    out.insert(p.root);
    reads(p, out);
  }
}
void reads(const ir::Place &p, std::set<const ir::Var *> &out) {
  for (const ir::PathStep &st : p.path)
    if (st.index)
      reads(st.index, out);
}

bool writes_by_calls(const ir::Stmt *s) {
  VarSet w;
  call_writes(s->value, w);
  call_writes(s->cond, w);
  for (const ir::PathStep &st : s->lhs.path)
    call_writes(st.index, w);
  return !w.empty();
}

// The nodes a block's statements evaluate on every pass through them: simple statements'
// recorded nodes, if-conditions, and (through loops that run) the same in loop bodies.
static void always_evaluated(const std::vector<const ir::Stmt *> &body,
                             const std::map<int, std::vector<const ir::Expr *>> &recs,
                             std::vector<const ir::Expr *> &out) {
  for (const ir::Stmt *s : body) {
    if (const auto it = recs.find(s->id); it != recs.end())
      out.insert(out.end(), it->second.begin(), it->second.end());
    if (s->kind == ir::Stmt::For && runs(s))
      always_evaluated(s->body, recs, out);
    if (s->kind == ir::Stmt::Block)
      always_evaluated(s->body, recs, out);
  }
}

// A node's text and the variables it reads: the same text over other variables (a local of
// an inner scope with the name of an outer one) is another value.
std::string Emitter::reuse_key(const ir::Expr *e, const std::string &text) const {
  VarSet r;
  reads(e, r);
  std::string k = text + "\x1f";
  for (const ir::Var *v : r)
    k += std::to_string(v->id) + (v->owner ? ":" + v->owner->name : std::string("g")) + ",";
  return k;
}

void Emitter::plan_reuse(const ir::Function *f) {
  promotions_.clear();
  promoting_.clear();
  promoted_.clear();
  temps_before_.clear();
  temps_after_.clear();
  active_.clear();
  temp_count_ = 0;
  plan_block(f->body, {});
}

void Emitter::plan_block(const std::vector<const ir::Stmt *> &blk, std::set<std::string> active) {
  // A node worth a temp: it computes something (not a constant or a local scalar), in
  // statements whose calls write nothing (recorded that way), and no call of the user's.
  auto key_of_node = [&](const ir::Expr *e) { return key_.at(e->id); };
  // A node inside one whose value a temp of an enclosing region already holds is never
  // emitted there: a temp for it would be declared and not read.
  auto under = [&](const ir::Expr *e, const std::set<std::string> &held) {
    for (int p = parent_.at(e->id); p >= 0; p = parent_.at(p))
      if (held.count(key_.at(p)))
        return true;
    return false;
  };
  auto worth = [&](const ir::Expr *e) {
    if (e->op == ir::Op::Const || !r_.exprs[e->id].seen || contains_call(e))
      return false;
    if (e->op == ir::Op::Load && e->place.path.empty() && !is_ref_param(e->place.root))
      return false;
    const std::string &t = text_.at(e->id);
    return t.find('(') != std::string::npos || t.find('[') != std::string::npos ||
           t.find("->") != std::string::npos;
  };
  struct Cand {
    std::vector<const ir::Expr *> nodes;
    VarSet reads;
  };
  // Drop a candidate all of whose nodes sit inside nodes of another chosen one: it would be
  // computed once anyway, inside that one's declaration.
  auto prune = [&](std::map<std::string, Cand> &chosen) {
    std::set<std::string> drop;
    for (const auto &[k, c] : chosen) {
      bool all_inside = true;
      for (const ir::Expr *n : c.nodes) {
        bool inside = false;
        for (int p = parent_.at(n->id); p >= 0 && !inside; p = parent_.at(p))
          for (const auto &[k2, c2] : chosen)
            if (k2 != k && std::find_if(c2.nodes.begin(), c2.nodes.end(),
                                        [&](const ir::Expr *x) { return x->id == p; }) != c2.nodes.end())
              inside = true;
        all_inside &= inside;
      }
      if (all_inside)
        drop.insert(k);
    }
    for (const std::string &k : drop)
      chosen.erase(k);
  };
  auto lines = [&](const std::vector<const ir::Expr *> &nodes) {
    std::set<unsigned> ls;
    for (const ir::Expr *n : nodes)
      if (n->loc.valid())
        ls.insert(n->loc.line);
    std::string s;
    for (unsigned l : ls)
      s += (s.empty() ? "" : ", ") + std::to_string(l);
    return s;
  };
  auto declare = [&](const ir::Stmt *before, const ir::Stmt *after, const std::string &key, const Cand &c,
                     const std::string &what) {
    Temp t;
    t.text = key;
    t.rep = c.nodes.front();
    const std::string ls = lines(c.nodes);
    t.note = what + (ls.empty() ? std::string(" the statements below") : (ls.find(',') == std::string::npos ? " line " : " lines ") + ls);
    temps_before_[before->id].push_back(t);
    temps_after_[after->id].push_back(key);
  };

  std::vector<VarSet> w(blk.size());
  for (size_t i = 0; i < blk.size(); ++i) {
    writes(blk[i], w[i]);
  }
  std::vector<std::set<std::string>> inside(blk.size(), active); // texts with a temp inside statement i

  // A sine and a cosine of one angle (fx_sin(a, ea, ...) and fx_cos(a, ea, ...)) in the
  // block's statements, with no write to what the angle reads between them: one fx_sincos.
  std::set<std::string> paired;
  {
    auto angle_of = [&](const ir::Expr *n) { // "a, ea" of the text, or "" if not a call of its own
      const std::string &t = text_.at(n->id);
      const char *pre = n->op == ir::Op::Sin ? "fx_sin(" : "fx_cos(";
      const size_t last = t.rfind(", ");
      if (t.rfind(pre, 0) != 0 || last == std::string::npos || t.back() != ')')
        return std::string();
      return t.substr(7, last - 7) + "\x1f" + key_.at(n->args[0]->id);
    };
    std::vector<std::pair<size_t, const ir::Expr *>> sins, coss;
    for (size_t i = 0; i < blk.size(); ++i)
      if (const auto it = recs_.find(blk[i]->id); it != recs_.end())
        for (const ir::Expr *n : it->second)
          if ((n->op == ir::Op::Sin || n->op == ir::Op::Cos) && r_.exprs[n->id].seen && !active.count(key_.at(n->id)) &&
              !under(n, active))
            (n->op == ir::Op::Sin ? sins : coss).push_back({i, n});
    std::set<const ir::Expr *> used;
    for (const auto &[si, sn] : sins) {
      const std::string a = angle_of(sn);
      if (a.empty() || paired.count(key_.at(sn->id)))
        continue;
      for (const auto &[ci, cn] : coss) {
        if (used.count(cn) || angle_of(cn) != a || paired.count(key_.at(cn->id)))
          continue;
        VarSet r;
        reads(sn->args[0], r);
        const size_t lo = std::min(si, ci), hi = std::max(si, ci);
        bool clean = true;
        for (size_t k = lo; k < hi && clean; ++k)
          clean = !conflict(r, w[k]);
        if (!clean)
          continue;
        Temp t;
        t.text = key_.at(sn->id);
        t.rep = sn;
        t.cos_rep = cn;
        t.cos_text = key_.at(cn->id);
        const std::string ls = lines({sn, cn});
        t.note = "sine and cosine of one angle: line" + std::string(ls.find(',') == std::string::npos ? " " : "s ") + ls;
        temps_before_[blk[lo]->id].push_back(t);
        temps_after_[blk[hi]->id].push_back(t.text);
        temps_after_[blk[hi]->id].push_back(t.cos_text);
        paired.insert(t.text);
        paired.insert(t.cos_text);
        for (size_t k = lo; k <= hi; ++k) {
          inside[k].insert(t.text);
          inside[k].insert(t.cos_text);
        }
        used.insert(cn);
        break;
      }
    }
  }

  // Common subexpressions among the block's statements.
  std::map<std::string, std::vector<std::pair<size_t, const ir::Expr *>>> occ;
  std::vector<std::string> order;
  for (size_t i = 0; i < blk.size(); ++i)
    if (const auto it = recs_.find(blk[i]->id); it != recs_.end())
      for (const ir::Expr *n : it->second) {
        if (!worth(n))
          continue;
        const std::string k = key_of_node(n);
        if (active.count(k) || paired.count(k) || under(n, active))
          continue;
        if (!occ.count(k))
          order.push_back(k);
        occ[k].push_back({i, n});
      }
  struct Group {
    size_t first, last;
    Cand c;
  };
  std::vector<std::pair<std::string, Group>> groups;
  for (const std::string &k : order) {
    const auto &list = occ[k];
    VarSet r;
    reads(list.front().second, r);
    Group g{list.front().first, list.front().first, {{list.front().second}, r}};
    auto close = [&]() {
      if (g.c.nodes.size() >= 2)
        groups.push_back({k, g});
    };
    for (size_t j = 1; j < list.size(); ++j) {
      bool clean = true;
      for (size_t s = g.last; s < list[j].first && clean; ++s)
        clean = !conflict(r, w[s]);
      if (!clean) {
        close();
        g = Group{list[j].first, list[j].first, {{list[j].second}, r}};
        continue;
      }
      g.last = list[j].first;
      g.c.nodes.push_back(list[j].second);
    }
    close();
  }
  {
    // prune nested ones among all groups of the block (by key: a key's groups are disjoint)
    std::map<std::string, Cand> all;
    for (const auto &[k, g] : groups)
      for (const ir::Expr *n : g.c.nodes)
        all[k].nodes.push_back(n);
    prune(all);
    for (const auto &[k, g] : groups) {
      if (!all.count(k))
        continue;
      declare(blk[g.first], blk[g.last], k, g.c, "common subexpression of");
      for (size_t i = g.first; i <= g.last; ++i)
        inside[i].insert(k);
    }
  }

  // Loop-invariant values, hoisted before each loop that runs and has no return; cells the
  // loop reads and writes at one place, held in a local across it.
  for (size_t i = 0; i < blk.size(); ++i) {
    const ir::Stmt *L = blk[i];
    if (L->kind != ir::Stmt::For || !runs(L) || has_return(L->body))
      continue;
    plan_promotions(L);
    std::vector<const ir::Expr *> nodes;
    always_evaluated(L->body, recs_, nodes);
    std::map<std::string, Cand> chosen;
    for (const ir::Expr *n : nodes) {
      if (!worth(n))
        continue;
      const std::string k = key_of_node(n);
      if (inside[i].count(k) || under(n, inside[i]))
        continue;
      auto it = chosen.find(k);
      if (it == chosen.end()) {
        VarSet r;
        reads(n, r);
        if (conflict(r, w[i]))
          continue;
        it = chosen.emplace(k, Cand{{}, r}).first;
      }
      it->second.nodes.push_back(n);
    }
    prune(chosen);
    for (const auto &[k, c] : chosen) {
      declare(L, L, k, c, "loop-invariant, from");
      inside[i].insert(k);
    }
  }

  for (size_t i = 0; i < blk.size(); ++i) {
    std::vector<std::string> mine; // a cell an enclosing loop holds is not held again inside
    if (const auto it = promotions_.find(blk[i]->id); it != promotions_.end())
      for (const Promotion &p : it->second)
        if (promoting_.insert(p.text).second)
          mine.push_back(p.text);
    plan_block(blk[i]->body, inside[i]);
    plan_block(blk[i]->other, inside[i]);
    for (const std::string &t : mine)
      promoting_.erase(t);
  }
}

void Emitter::plan_promotions(const ir::Stmt *L) {
  std::vector<Access> acc;
  VarSet declared;
  accesses(L->body, acc, declared);
  VarSet w;
  writes(L, w);
  std::map<const ir::Var *, std::vector<const Access *>> by_root;
  for (const Access &a : acc)
    by_root[a.p->root].push_back(&a);
  for (const auto &[root, list] : by_root) {
    if (root->kind != ir::Var::Local || declared.count(root) || !w.count(root))
      continue;
    const ir::Place *rep = list.front()->p;
    const auto t0 = place_text_.find(rep);
    if (rep->path.empty() || rep->type->kind != ir::Type::ScalarT || rep->type->scalar == ir::Scalar::Bool ||
        t0 == place_text_.end() || promoting_.count(t0->second))
      continue;
    bool ok = true;
    for (const Access *a : list) {
      const auto t = place_text_.find(a->p);
      VarSet r;
      reads(*a->p, r);
      ok &= !a->whole && t != place_text_.end() && t->second == t0->second && !conflict(r, w);
    }
    if (!ok)
      continue;
    // The first access, in the order the loop's body runs: a read the statement always makes
    // (the cell is loaded before the loop), or a store the statement always makes (no load).
    int first = 0; // 1: read, 2: written, -1: neither decidable
    std::function<void(const std::vector<const ir::Stmt *> &)> walk = [&](const std::vector<const ir::Stmt *> &body) {
      for (const ir::Stmt *st : body) {
        if (first)
          return;
        std::vector<Access> mine;
        VarSet d;
        accesses({st}, mine, d);
        const bool touches =
            std::any_of(mine.begin(), mine.end(), [&](const Access &a) { return a.p->root == root; });
        if (!touches)
          continue;
        if (st->kind == ir::Stmt::Block || (st->kind == ir::Stmt::For && runs(st))) {
          walk(st->body);
          if (!first)
            first = -1;
          return;
        }
        if (st->kind == ir::Stmt::For || st->kind == ir::Stmt::If) {
          first = -1;
          return;
        }
        bool read_always = false;
        if (const auto it = recs_.find(st->id); it != recs_.end())
          for (const ir::Expr *n : it->second)
            read_always |= n->op == ir::Op::Load && n->place.root == root;
        if (read_always)
          first = 1;
        else if (st->kind == ir::Stmt::Assign && st->lhs.root == root &&
                 std::none_of(mine.begin(), mine.end(), [&](const Access &a) { return a.p->root == root && !a.write; }))
          first = 2;
        else
          first = -1;
        return;
      }
    };
    walk(L->body);
    if (first <= 0)
      continue;
    promotions_[L->id].push_back({rep, t0->second, first == 1, ""});
  }
}

void Emitter::promote_before(const ir::Stmt *s, const std::string &ind, std::ostringstream &o) {
  auto it = promotions_.find(s->id);
  if (it == promotions_.end())
    return;
  for (Promotion &p : it->second) {
    const std::string lv = lvalue(*p.rep);
    p.name = "fxt_" + std::to_string(++temp_count_);
    o << ind << (place_wide(*p.rep) ? "int64_t " : "int32_t ") << p.name << (p.load ? " = " + lv : std::string()) << "; /* " << lv
      << " held in a local over the loop below */\n";
    promoted_[p.text] = p.name;
  }
}

void Emitter::promote_after(const ir::Stmt *s, const std::string &ind, std::ostringstream &o) {
  auto it = promotions_.find(s->id);
  if (it == promotions_.end())
    return;
  for (const Promotion &p : it->second)
    promoted_.erase(p.text);
  for (const Promotion &p : it->second)
    o << ind << lvalue(*p.rep) << " = " << p.name << ";\n";
}

void Emitter::reuse_before(const ir::Stmt *s, const std::string &ind, std::ostringstream &o) {
  auto it = temps_before_.find(s->id);
  if (it == temps_before_.end())
    return;
  std::vector<Temp> ts = it->second;
  // inner ones first: a temp's text may contain another's
  std::stable_sort(ts.begin(), ts.end(), [](const Temp &a, const Temp &b) { return a.text.size() < b.text.size(); });
  for (Temp &t : ts) {
    if (t.cos_rep) { // fx_sin(a, ea, es) -> fx_sincos(a, ea, es, ec, &s, &c)
      const std::string sn = "fxt_" + std::to_string(++temp_count_), cn = "fxt_" + std::to_string(++temp_count_);
      const std::string st = expr_node(t.rep);
      o << ind << "int32_t " << sn << ", " << cn << "; /* " << t.note << " */\n"
        << ind << "fx_sincos(" << st.substr(7, st.size() - 8) << ", " << expr_exp(t.cos_rep) << ", &" << sn << ", &"
        << cn << ");\n";
      active_[t.text] = sn;
      active_[t.cos_text] = cn;
      continue;
    }
    t.name = "fxt_" + std::to_string(++temp_count_); // numbered in the order of the code
    o << ind << (wide(t.rep) ? "const int64_t " : "const int32_t ") << t.name << " = " << expr_node(t.rep) << "; /* "
      << t.note << " */\n";
    active_[t.text] = t.name;
  }
}

void Emitter::reuse_after(const ir::Stmt *s) {
  if (const auto it = temps_after_.find(s->id); it != temps_after_.end())
    for (const std::string &k : it->second)
      active_.erase(k);
}

} // namespace fx::emit
