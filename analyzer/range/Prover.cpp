// Prover.cpp: Z3 queries over the symbolic DAG (see Sym.h).
//
// Encoding (QF_NRA): a leaf is a real constant bounded by its interval; + - * are exact;
// a / b is a fresh q with q·b = a (b's interval excludes zero, else no query is made);
// sqrt(a) a fresh r ≥ 0 with r² = a; sin, cos, fabs, min, max a fresh value bounded by the
// node's interval (fabs, min, max also by their defining inequalities). Every node's own
// interval is added as a lemma, which is sound (the analysis proved it) and gives nlsat
// the box it needs. The query asks for a value outside [lo, hi]: unsat = proven.
//
// Relations (fx::assume, SymRelation) that share a node with the query are added as
// hypotheses. Such a query is encoded to depth 2, then 4 (not whole): a node at the depth is
// a leaf bounded by its interval (fewer facts than the whole DAG, so an unsat answer still
// holds), and a relation usually needs only the few nodes it names, where the whole DAG's
// nonlinear terms would use up the query's rlimit.
#include "range/Sym.h"

#include <z3++.h>

#include <llvm/ADT/ArrayRef.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <unordered_map>

namespace fx::ranges {

namespace {

// Nodes within `depth` steps of the roots, in increasing order; those at the depth are
// `cut` (encoded as leaves). False past limit.
bool collect_to(const SymGraph &g, const std::vector<int> &roots, int depth, unsigned limit, std::vector<int> &order,
                std::set<int> &cut) {
  std::map<int, int> at; // node -> its least depth
  std::vector<int> level;
  for (int r : roots)
    if (r >= 0 && at.emplace(r, 0).second)
      level.push_back(r);
  for (int d = 0; !level.empty(); ++d) {
    std::vector<int> next;
    for (int n : level) {
      if (d == depth) {
        if (g[n].a >= 0)
          cut.insert(n);
        continue;
      }
      for (int c : {g[n].a, g[n].b})
        if (c >= 0 && at.emplace(c, d + 1).second)
          next.push_back(c);
    }
    if (at.size() > limit)
      return false;
    level = std::move(next);
  }
  for (auto &p : at)
    order.push_back(p.first);
  return true;
}

z3::expr real_of(z3::context &c, double v) {
  int e = 0;
  const double m = std::frexp(v, &e);
  const long long mi = static_cast<long long>(std::ldexp(m, 53));
  e -= 53;
  z3::expr num = c.real_val(std::to_string(mi).c_str());
  z3::expr two = c.real_val(2);
  z3::expr p = c.real_val(1);
  // 2^|e| by squaring
  z3::expr base = two;
  unsigned k = static_cast<unsigned>(std::abs(e));
  while (k) {
    if (k & 1)
      p = p * base;
    base = base * base;
    k >>= 1;
  }
  return e >= 0 ? (num * p).simplify() : (num / p).simplify();
}


z3::expr compare(ir::Op op, const z3::expr &a, const z3::expr &b) {
  switch (op) {
  case ir::Op::Lt: return a < b;
  case ir::Op::Gt: return a > b;
  case ir::Op::Ge: return a >= b;
  default: return a <= b;
  }
}

struct Encoding {
  std::vector<int> order;
  std::set<int> cut;
  std::map<int, int> local;
  std::vector<SymRelation> facts; // those the query uses
  std::string key;
};

// The nodes of a query (the roots and the facts sharing a node with them), to a depth
// (-1: all), and its cache key. False past the node limit.
bool encoding(const SymGraph &g, std::vector<int> roots, const std::vector<SymRelation> &facts, int depth,
              unsigned limit, Encoding &en) {
  {
    std::vector<int> first;
    std::set<int> cut0;
    if (!collect_to(g, roots, depth, limit, first, cut0))
      return false;
    const std::set<int> in(first.begin(), first.end());
    auto touches = [&](const SymRelation &r) { // a node of the fact's own DAG is the query's
      std::vector<int> mine;
      std::set<int> ignored;
      if (!collect_to(g, {r.a, r.b}, depth, limit, mine, ignored))
        return in.count(r.a) || in.count(r.b);
      for (int n : mine)
        if (g[n].op != ir::Op::Const && in.count(n))
          return true;
      return false;
    };
    for (const SymRelation &r : facts)
      if (touches(r)) {
        en.facts.push_back(r);
        roots.push_back(r.a);
        roots.push_back(r.b);
      }
    if (en.facts.empty()) {
      en.order = std::move(first);
      en.cut = std::move(cut0);
    } else if (!collect_to(g, roots, depth, 2 * limit, en.order, en.cut)) {
      return false;
    }
  }
  std::ostringstream key;
  for (int n : en.order)
    en.local[n] = static_cast<int>(en.local.size());
  key.precision(17);
  for (int n : en.order) {
    const SymNode &s = g[n];
    if (en.cut.count(n))
      key << "c," << s.iv.lo << ',' << s.iv.hi << ';';
    else
      key << int(s.op) << ',' << (s.a >= 0 ? en.local[s.a] : -1) << ',' << (s.b >= 0 ? en.local[s.b] : -1) << ','
          << s.value << ',' << s.iv.lo << ',' << s.iv.hi << ';';
  }
  for (const SymRelation &r : en.facts)
    key << 'f' << int(r.op) << ',' << en.local[r.a] << ',' << en.local[r.b] << ';';
  en.key = key.str();
  return true;
}

} // namespace

struct Prover::Impl {
  ProverLimits lim;
  std::unordered_map<std::string, bool> cache;
  std::set<std::pair<int, bool>> failed_sites; // (site, with relations): asked with relations, a
                                                // site that failed without them is asked again
  // rlimit spent per (site, with relations) over all its instances: a site past its share is
  // not asked again (Sym.h)
  std::map<std::pair<int, bool>, unsigned long long> site_spent;
  std::unique_ptr<z3::context> ctx; // shared by the queries (unsat)
  unsigned long long ctx_count = 0; // its rlimit count after the last query

  // Is the goal's negation, with the encoded nodes and facts, unsatisfiable? `negated`
  // builds it. Out of budget: no.
  template <class Negated>
  bool unsat(Prover &pr, const SymGraph &g, const Encoding &en, const std::string &goal_key, Negated negated);
};

Prover::Prover(const ProverLimits &limits) : impl_(new Impl{limits, {}, {}, {}, nullptr, 0}) {}
Prover::~Prover() { delete impl_; }

template <class Negated>
bool Prover::Impl::unsat(Prover &pr, const SymGraph &g, const Encoding &en, const std::string &goal_key,
                         Negated negated) {
  if (pr.rlimit_spent >= lim.budget_rlimit)
    return false;
  const std::string key = en.key + goal_key;
  auto it = cache.find(key);
  if (it != cache.end()) {
    ++pr.cached;
    return it->second;
  }
  ++pr.queries;
  bool ok = false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    // One context for every query of the run: creating one cost about 10 ms, more than most
    // queries take (37 queries on the VS algorithm: 2.1 s of Z3 time with a context each,
    // 0.7 s with one). Its resource count runs on over the queries: each is charged the
    // difference. Each query has its own solver, so no assertion carries over.
    if (!ctx)
      ctx = std::make_unique<z3::context>();
    z3::context &c = *ctx;
    z3::solver s(c, "QF_NRA");
    z3::params p(c);
    // A query with relations gets at most 50,000: the relations' proofs on the VS algorithm
    // take under 25,000; the ones that fail spend all they are given.
    const unsigned long long per = en.facts.empty() ? lim.rlimit : std::min<unsigned long long>(lim.rlimit, 50000);
    p.set("rlimit", static_cast<unsigned>(std::min<unsigned long long>(per, lim.budget_rlimit - pr.rlimit_spent)));
    s.set(p);
    std::map<int, z3::expr> ex;
    for (int n : en.order) {
      const SymNode &sn = g[n];
      z3::expr v = c.real_const(("n" + std::to_string(en.local.at(n))).c_str());
      auto arg = [&](int i) { return ex.at(i); };
      switch (en.cut.count(n) ? ir::Op::Load : sn.op) {
      case ir::Op::Const: v = real_of(c, sn.value); break;
      case ir::Op::Add: v = arg(sn.a) + arg(sn.b); break;
      case ir::Op::Sub: v = arg(sn.a) - arg(sn.b); break;
      case ir::Op::Mul: v = arg(sn.a) * arg(sn.b); break;
      case ir::Op::Neg: v = -arg(sn.a); break;
      case ir::Op::Div:
        if (!g[sn.b].iv.contains_zero())
          s.add(v * arg(sn.b) == arg(sn.a));
        break;
      case ir::Op::Sqrt:
        if (g[sn.a].iv.lo >= 0)
          s.add(v >= 0 && v * v == arg(sn.a));
        break;
      case ir::Op::Fabs: s.add(v >= arg(sn.a) && v >= -arg(sn.a) && (v == arg(sn.a) || v == -arg(sn.a))); break;
      case ir::Op::Min: s.add(v <= arg(sn.a) && v <= arg(sn.b) && (v == arg(sn.a) || v == arg(sn.b))); break;
      case ir::Op::Max: s.add(v >= arg(sn.a) && v >= arg(sn.b) && (v == arg(sn.a) || v == arg(sn.b))); break;
      default: break; // leaf, cut node, sin, cos, assume: bounded by the interval below
      }
      if (sn.op != ir::Op::Const && std::isfinite(sn.iv.lo) && std::isfinite(sn.iv.hi))
        s.add(v >= real_of(c, sn.iv.lo) && v <= real_of(c, sn.iv.hi));
      ex.emplace(n, v);
    }
    for (const SymRelation &r : en.facts)
      s.add(compare(r.op, ex.at(r.a), ex.at(r.b)));
    s.add(negated(c, ex));
    ok = s.check() == z3::unsat;
    const z3::stats st = s.statistics();
    unsigned long long used = 0;
    for (unsigned i = 0; i < st.size(); ++i)
      if (st.key(i) == "rlimit count")
        used = st.uint_value(i) - ctx_count; // the context's count, over all its queries
    ctx_count += used;
    pr.rlimit_spent += used;
  } catch (const z3::exception &) {
    ok = false;
  }
  pr.spent_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  cache[key] = ok;
  return ok;
}

namespace {
// The depths a query with facts is encoded to, shallow first (without facts: the whole DAG,
// as it was asked in the earlier passes). Deeper queries with relations spent their whole
// rlimit on the VS algorithm without proving anything the shallow ones did not. Depth 4
// rather than 6: the dense VS update's gain bound takes 34,000 there, 57,000 at 6, so its
// site's share proves 7 instances, not 5 (all kernels analysed together); what 6 proved
// there 4 proves too; the dense analysis spends 393,172 instead of 520,236.
constexpr int kDepths[] = {2, 4};
// The share of one site (an IR node: every unrolled instance of one fx::range or store) in
// per-query rlimits: the dense VS update's 64 instances of one gain bound, each provable
// for about 57,000, took the whole run's budget and a third of its time.
constexpr unsigned long long kSiteShare = 4;
} // namespace

bool Prover::proves_within(const SymGraph &g, int root, double lo, double hi, int site,
                           const std::vector<SymRelation> &facts, std::vector<SymRelation> *used) {
  if (root < 0 || !std::isfinite(lo) || !std::isfinite(hi))
    return false;
  std::ostringstream gk;
  gk.precision(17);
  gk << lo << ',' << hi << '@';
  const std::pair<int, bool> at{site, !facts.empty()};
  unsigned long long &site_spent = impl_->site_spent[at];
  if (impl_->failed_sites.count(at) || rlimit_spent >= impl_->lim.budget_rlimit ||
      site_spent >= kSiteShare * impl_->lim.rlimit) {
    ++skipped;
    return false;
  }
  const unsigned long long spent_before = rlimit_spent;
  bool ok = false, tried = false;
  const unsigned cached_before = cached;
  static const int kWhole[] = {-1};
  for (int depth : facts.empty() ? llvm::ArrayRef<int>(kWhole) : llvm::ArrayRef<int>(kDepths)) {
    Encoding en;
    if (!encoding(g, {root}, facts, depth, impl_->lim.max_nodes, en))
      continue;
    if (depth >= 0 && en.facts.empty())
      continue; // no fact touches it: the whole-DAG query decides
    tried = true;
    ok = impl_->unsat(*this, g, en, gk.str() + std::to_string(en.local.at(root)), [&](z3::context &c, auto &ex) {
      const z3::expr r = ex.at(root);
      return r < real_of(c, lo) || r > real_of(c, hi);
    });
    if (ok) {
      if (used)
        *used = en.facts;
      break;
    }
  }
  site_spent += rlimit_spent - spent_before;
  if (ok && cached == cached_before) // a cached answer is counted once, when asked
    ++proved;
  else if (!ok && tried)
    impl_->failed_sites.insert(at);
  return ok;
}

Verdict Prover::judge(const SymGraph &g, const std::vector<SymRelation> &rel, const std::vector<SymRelation> &facts,
                      int site) {
  if (impl_->failed_sites.count({site, true}) || rlimit_spent >= impl_->lim.budget_rlimit) {
    ++skipped;
    return Verdict::Unknown;
  }
  std::vector<int> roots;
  for (const SymRelation &r : rel) {
    roots.push_back(r.a);
    roots.push_back(r.b);
  }
  // At depth 2 only: a relation that depth cannot show usually needs what the ranges cannot
  // state (an assumption by design), and deeper queries spent their rlimit without an answer.
  Encoding en;
  if (encoding(g, roots, facts, 2, impl_->lim.max_nodes, en)) {
    std::ostringstream k;
    for (const SymRelation &r : rel)
      k << 'r' << int(r.op) << ',' << en.local.at(r.a) << ',' << en.local.at(r.b) << ';';
    auto all = [&](z3::context &c, auto &ex) {
      z3::expr e = c.bool_val(true);
      for (const SymRelation &r : rel)
        e = e && compare(r.op, ex.at(r.a), ex.at(r.b));
      return e;
    };
    if (impl_->unsat(*this, g, en, k.str() + "!", [&](z3::context &c, auto &ex) { return !all(c, ex); }))
      return Verdict::Proven;
    // A contradiction shows with few nodes (the ranges alone exclude it), and an unsat answer
    // on this relaxation holds for the whole DAG too.
    if (impl_->unsat(*this, g, en, k.str(), [&](z3::context &c, auto &ex) { return all(c, ex); }))
      return Verdict::Contradicted;
  }
  impl_->failed_sites.insert({site, true}); // its other unrolled instances would fail the same way
  return Verdict::Unknown;
}

} // namespace fx::ranges
