// Prover.cpp: Z3 queries over the symbolic DAG (see Sym.h).
//
// Encoding (QF_NRA): a leaf is a real constant bounded by its interval; + - * are exact;
// a / b is a fresh q with q·b = a (b's interval excludes zero, else no query is made);
// sqrt(a) a fresh r ≥ 0 with r² = a; sin, cos, fabs, min, max a fresh value bounded by the
// node's interval (fabs, min, max also by their defining inequalities). Every node's own
// interval is added as a lemma, which is sound (the analysis proved it) and gives nlsat
// the box it needs. The query asks for a value outside [lo, hi]: unsat = proven.
#include "range/Sym.h"

#include <z3++.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <map>
#include <sstream>
#include <unordered_map>

namespace fx::ranges {

struct Prover::Impl {
  ProverLimits lim;
  std::unordered_map<std::string, bool> cache;
  std::set<int> failed_sites;
};

Prover::Prover(const ProverLimits &limits) : impl_(new Impl{limits, {}, {}}) {}
Prover::~Prover() { delete impl_; }

namespace {

// Nodes reachable from root, in increasing order (children before parents).
bool collect(const SymGraph &g, int root, unsigned limit, std::vector<int> &order) {
  std::map<int, bool> seen;
  std::vector<int> stack{root};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (n < 0 || seen.count(n))
      continue;
    seen[n] = true;
    if (seen.size() > limit)
      return false;
    stack.push_back(g[n].a);
    stack.push_back(g[n].b);
  }
  for (auto &p : seen)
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

} // namespace

bool Prover::proves_within(const SymGraph &g, int root, double lo, double hi, int site) {
  if (root < 0 || !std::isfinite(lo) || !std::isfinite(hi))
    return false;
  if (impl_->failed_sites.count(site) || rlimit_spent >= impl_->lim.budget_rlimit) {
    ++skipped;
    return false;
  }
  std::vector<int> order;
  if (!collect(g, root, impl_->lim.max_nodes, order))
    return false;
  // Cache key: the DAG relative to its nodes (ids renumbered), the leaves' boxes, [lo, hi].
  std::ostringstream key;
  std::map<int, int> local;
  for (int n : order)
    local[n] = static_cast<int>(local.size());
  key.precision(17);
  for (int n : order) {
    const SymNode &s = g[n];
    key << int(s.op) << ',' << (s.a >= 0 ? local[s.a] : -1) << ',' << (s.b >= 0 ? local[s.b] : -1)
        << ',' << s.value << ',' << s.iv.lo << ',' << s.iv.hi << ';';
  }
  key << lo << ',' << hi << '@' << local[root];
  auto it = impl_->cache.find(key.str());
  if (it != impl_->cache.end()) {
    ++cached;
    return it->second;
  }
  ++queries;
  bool ok = false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    z3::context c;
    z3::solver s(c, "QF_NRA");
    z3::params p(c);
    p.set("rlimit", static_cast<unsigned>(std::min<unsigned long long>(
                        impl_->lim.rlimit, impl_->lim.budget_rlimit - rlimit_spent)));
    s.set(p);
    std::map<int, z3::expr> ex;
    for (int n : order) {
      const SymNode &sn = g[n];
      z3::expr v = c.real_const(("n" + std::to_string(local[n])).c_str());
      auto arg = [&](int i) { return ex.at(i); };
      switch (sn.op) {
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
      default: break; // leaf, sin, cos, assume: bounded by the interval below
      }
      if (sn.op != ir::Op::Const && std::isfinite(sn.iv.lo) && std::isfinite(sn.iv.hi))
        s.add(v >= real_of(c, sn.iv.lo) && v <= real_of(c, sn.iv.hi));
      ex.emplace(n, v);
    }
    const z3::expr r = ex.at(root);
    s.add(r < real_of(c, lo) || r > real_of(c, hi));
    ok = s.check() == z3::unsat;
    const z3::stats st = s.statistics();
    unsigned long long used = 0;
    for (unsigned i = 0; i < st.size(); ++i)
      if (st.key(i) == "rlimit count")
        used = st.uint_value(i);
    rlimit_spent += used;
  } catch (const z3::exception &) {
    ok = false;
  }
  spent_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (ok)
    ++proved;
  else
    impl_->failed_sites.insert(site);
  impl_->cache[key.str()] = ok;
  return ok;
}

} // namespace fx::ranges
