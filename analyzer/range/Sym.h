// Sym.h: the symbolic expression DAG the range stage keeps beside each abstract value, so
// Z3 can be asked about a value in terms of the entry values it came from.
//
// A node is a leaf (an entry cell, a join of two branches, a clamped assumption: any value
// known only by its interval) or an operation on earlier nodes. Every node also records
// the interval the analysis found for it, which the Z3 encoding adds as a (sound) lemma.
#ifndef FX_RANGE_SYM_H
#define FX_RANGE_SYM_H

#include "ir/IR.h"
#include "range/Interval.h"

#include <vector>

namespace fx::ranges {

struct SymNode {
  ir::Op op = ir::Op::Const; // Const: a constant; Load: a leaf; others: the operation
  int a = -1, b = -1;
  double value = 0;
  Interval iv;
};

class SymGraph {
public:
  int leaf(const Interval &iv) { return push({ir::Op::Load, -1, -1, 0, iv}); }
  int constant(double v) { return push({ir::Op::Const, -1, -1, v, Interval::point(v)}); }
  int op(ir::Op o, int a, int b, const Interval &iv) { return push({o, a, b, 0, iv}); }
  const SymNode &operator[](int i) const { return nodes_[i]; }
  void clear() { nodes_.clear(); }
  size_t size() const { return nodes_.size(); }

private:
  int push(const SymNode &n) {
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }
  std::vector<SymNode> nodes_;
};

// Z3 (nonlinear real arithmetic): is the value of node `root` provably inside [lo, hi]
// for every assignment of the leaves within their intervals? Returns false on "no",
// "unknown", timeout, or a DAG above max_nodes. Answers are cached by the DAG's shape.
//
// Cost control: a site (the IR node asking) whose query failed is not asked again (its other
// unrolled instances would fail the same way); a site whose instances together have spent 4
// per-query rlimits is not asked again either (many instances, each provable but costly:
// the dense VS update's gain bound); and all queries together stop after budget_rlimit.
// All three only make the analysis report more assumptions, never fewer.
// Determinism (same input, same output on any machine at any load): the limits are Z3's
// resource counts (rlimit), not time. No wall-clock timeout is set: Z3 4.8.12's timer
// (scoped_timer's thread pool) can deadlock (Z3Prover/z3#5371, #5990; seen here in a verify
// run), and a timed answer would differ between machines.
// A relation among two nodes, `a op b` (op one of Lt, Le, Gt, Ge): a fact fx::assume states
// (proven or assumed), which later queries may use.
struct SymRelation {
  ir::Op op = ir::Op::Le;
  int a = -1, b = -1;
};

// What Z3 says of an fx::assume relation, given the relations before it.
enum class Verdict { Proven, Contradicted, Unknown };

struct ProverLimits {
  unsigned long long rlimit = 60000;          // per query
  unsigned long long budget_rlimit = 2000000; // all queries of one run together
  unsigned max_nodes = 400;
};
class Prover {
public:
  explicit Prover(const ProverLimits &limits);
  ~Prover();
  // facts: relations that hold where the query is asked (fx::assume). Those that share a
  // node with root's DAG are added as hypotheses; then the DAG is encoded to a few depths
  // (nodes deeper than the depth are leaves bounded by their interval: fewer facts, so still
  // sound), shallow first (2, then 4; without facts the whole DAG), since a relation usually
  // needs only the nodes it names.
  // used: the facts the proof was given (on success).
  bool proves_within(const SymGraph &g, int root, double lo, double hi, int site,
                     const std::vector<SymRelation> &facts = {}, std::vector<SymRelation> *used = nullptr);
  // Whether the conjunction `rel` holds for every assignment (Proven), for none
  // (Contradicted: no values inside their ranges satisfy it), or neither is shown.
  Verdict judge(const SymGraph &g, const std::vector<SymRelation> &rel, const std::vector<SymRelation> &facts,
                int site);
  unsigned queries = 0, proved = 0, cached = 0, skipped = 0;
  unsigned long long rlimit_spent = 0;
  double spent_ms = 0;

private:
  struct Impl;
  Impl *impl_;
};

} // namespace fx::ranges

#endif // FX_RANGE_SYM_H
