// Refute.cpp: see Refute.h.
#include "exec/Refute.h"
#include "ir/Values.h"

#include <chrono>
#include <cmath>
#include <random>

namespace fx::exec {
namespace {

struct Input {
  int obj = -1;       // object handle (reference parameter), or -1 for a scalar parameter
  size_t scalar = 0;  // index among the scalar arguments
  std::string path;   // cell path below the object
  std::string name;   // the value's name, as in the JSON
  double lo = 0, hi = 0;
  bool integer = false;
  int64_t cell = -1;  // the object's cell (Machine::cell_of_path), found once
};

// A value left its annotation on one side (high: above it) beyond outside_tolerance.
bool outside(const Observed &o, const ir::Annot &a, bool integer, bool high, double &worst) {
  if (!o.seen)
    return false;
  const double tol = outside_tolerance(a, integer);
  if (!high && o.lo < a.lo - tol) {
    worst = o.lo;
    return true;
  }
  if (high && o.hi > a.hi + tol) {
    worst = o.hi;
    return true;
  }
  return false;
}

} // namespace

double outside_tolerance(const ir::Annot &a, bool integer) {
  return integer ? 0.0 : 1e-9 * std::max({std::fabs(a.lo), std::fabs(a.hi), a.hi - a.lo, 1e-300});
}

std::map<Side, Witness> refute(const ir::Module &m, const ranges::Result &r, const std::set<Side> &wanted,
                               int max_calls, unsigned long long max_ops) {
  std::map<Side, Witness> found;
  if (wanted.empty())
    return found;
  // The budget is counted in operations the interpreter evaluates, not in time, so that
  // the same input finds the same witnesses on any machine at any load.
  // Each kernel gets an equal share of what is left when its turn comes (a kernel that needs
  // less leaves the rest to those after it), so that a dispatcher calling every block does not
  // use up the budget before the blocks after it in the module are searched at all.
  unsigned long long spent = 0;
  const Machine *current = nullptr;
  const std::vector<const ir::Function *> kernels = m.kernels();
  unsigned long long share = max_ops;
  auto out_of_share = [&] { return current && current->ops() > share; };
  for (size_t ki = 0; ki < kernels.size(); ++ki) {
    const ir::Function *k = kernels[ki];
    if (spent >= max_ops)
      break;
    share = (max_ops - spent) / (kernels.size() - ki);
    Machine mc(m, r, Mode::Exact);
    current = &mc;
    struct Account { // this kernel's operations into the total, whichever way the body ends
      unsigned long long &spent;
      const Machine *&current;
      ~Account() {
        spent += current->ops();
        current = nullptr;
      }
    } account{spent, current};
    std::vector<Input> in;
    std::vector<int> objects;
    size_t scalars = 0;
    for (const ir::Var *p : k->params) {
      if (p->is_ref) {
        // a struct, or a scalar or array the kernel reads and writes through (`double &o`)
        const int obj = mc.object(p);
        objects.push_back(obj);
        for (int64_t c = 0; c < p->type->cells(); ++c) {
          const ir::CellInfo ci = ir::describe_cell(p, c);
          Input x;
          x.obj = obj;
          x.path = cell_path(p->type, c);
          x.name = ci.name;
          x.integer = ci.scalar != ir::Scalar::Real;
          if (ci.annot && ci.annot->has_range) {
            x.lo = ci.annot->lo;
            x.hi = ci.annot->hi;
          }
          // State the analysis re-entered from the proven hull of its stores (an inductive
          // invariant, range/Analysis.h): the claim under test is relative to that box.
          const int key = r.key(m.values().cell(p, c));
          if (key >= 0) {
            auto re = r.refined_entry.find(key);
            if (re != r.refined_entry.end() && re->second.bounded()) {
              x.lo = re->second.lo;
              x.hi = re->second.hi;
            }
          }
          in.push_back(x);
        }
      } else {
        Input x;
        x.scalar = scalars++;
        x.name = m.values().info(m.values().cell(p, 0)).name;
        x.integer = p->type->scalar != ir::Scalar::Real;
        if (p->annot.has_range) {
          x.lo = p->annot.lo;
          x.hi = p->annot.hi;
        }
        in.push_back(x);
      }
    }
    std::mt19937_64 g(1);
    const size_t n = in.size();
    for (Input &q : in)
      if (q.obj >= 0)
        q.cell = mc.cell_of_path(q.obj, q.path);
    for (int call = 0; call < max_calls; ++call) {
      // 0: all low, 1: all high, then one input flipped from all-low / all-high, then random
      // corners, then uniform interior points.
      std::vector<double> x(n);
      for (size_t i = 0; i < n; ++i) {
        const Input &q = in[i];
        double v;
        if (call == 0)
          v = q.lo;
        else if (call == 1)
          v = q.hi;
        else if (call < 2 + 2 * static_cast<int>(n)) {
          const size_t flip = static_cast<size_t>(call - 2) / 2;
          const bool low = (call - 2) % 2 == 0;
          v = (i == flip) == low ? q.hi : q.lo;
        } else if (call < max_calls / 2) {
          v = (g() & 1) ? q.hi : q.lo;
        } else {
          v = q.lo + (q.hi - q.lo) * std::uniform_real_distribution<double>(0, 1)(g);
        }
        if (q.integer)
          v = std::trunc(v);
        x[i] = v;
      }
      std::vector<double> sv(scalars, 0.0);
      for (size_t i = 0; i < n; ++i) {
        if (in[i].obj >= 0)
          mc.set_cell(in[i].cell, x[i]);
        else
          sv[in[i].scalar] = x[i];
      }
      mc.reset_observed();
      const long long assumed_before = mc.assumption_violations();
      if (llvm::Expected<double> r = mc.call(k->name, objects, sv); !r) {
        llvm::consumeError(r.takeError());
        break; // the kernel cannot be run here (a limit of the interpreter): no witness from it
      }
      // Inputs that break an fx::range or fx::assume are outside what the analysis claims
      // anything for: no witness.
      if (mc.assumption_violations() != assumed_before)
        continue;
      for (const Side &side : wanted) {
        if (found.count(side))
          continue;
        const int key = side.first;
        const ranges::ValueRange &v = r.values[key];
        double worst = 0;
        if (key < static_cast<int>(mc.observed().size()) && v.annot && v.annot->has_range &&
            outside(mc.observed()[key], *v.annot, v.scalar != ir::Scalar::Real, side.second, worst)) {
          Witness w;
          w.found = true;
          w.kernel = k->name;
          w.key = key;
          w.call = call;
          w.value = worst;
          for (size_t i = 0; i < n; ++i)
            w.inputs.push_back({in[i].name, x[i]});
          if (call == 0)
            w.pattern = "every input at the low end of its range";
          else if (call == 1)
            w.pattern = "every input at the high end of its range";
          else if (call < 2 + 2 * static_cast<int>(n)) {
            const size_t flip = static_cast<size_t>(call - 2) / 2;
            const bool low = (call - 2) % 2 == 0;
            w.pattern = std::string("every input at the ") + (low ? "low" : "high") + " end of its range but " +
                        in[flip].name + " at its " + (low ? "high" : "low") + " end";
          }
          found[side] = std::move(w);
        }
      }
      if (found.size() == wanted.size())
        return found;
      if (out_of_share())
        break;
    }
  }
  return found;
}

} // namespace fx::exec
