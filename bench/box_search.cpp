// box_search.cpp: see box_search.h.
#include "box_search.h"
#include "ir/Values.h"

#include "exec/Exec.h"
#include "verify/Verify.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <random>

namespace boxsearch {

namespace {

// One input of a kernel the search moves: a cell of a reference argument or a scalar argument.
struct Slot {
  int obj = -1;      // index into the kernel's objects; -1: a scalar argument
  std::string path;  // the cell below its object
  std::string st;    // the object's struct
  size_t cell = 0;   // the cell's index in cells_of(st)
  int scalar = -1;   // index of the scalar argument
  double lo = 0, hi = 0;
  bool integer = false;
  bool fixed = false; // no entry range (written before read): held at 0
};

double pick_in(std::mt19937_64 &g, const Slot &s, int how, double from) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double x;
  switch (how) {
  case 0: x = s.lo; break;
  case 1: x = s.hi; break;
  case 2: x = s.lo <= 0 && 0 <= s.hi ? 0.0 : s.lo + u(g) * (s.hi - s.lo); break;
  case 3: { // a nudge from the current value: 1% .. 30% of the width
    const double w = (s.hi - s.lo) * std::pow(10.0, -2 + 1.5 * u(g));
    x = from + std::normal_distribution<double>(0.0, w)(g);
    break;
  }
  default: x = s.lo + u(g) * (s.hi - s.lo); break;
  }
  x = std::min(std::max(x, s.lo), s.hi);
  if (s.integer) {
    x = std::round(x);
    if (x < s.lo) x = std::ceil(s.lo);
    if (x > s.hi) x = std::floor(s.hi);
  }
  return x;
}

// The search of one kernel's entry box, in two phases: seeds and random points, then a climb
// per loose value (search() below runs it for every kernel, with one random stream).
class KernelSearch {
public:
  KernelSearch(const fx::driver::Analysis &a, const fx::verify::Analysed &va, const fx::ir::Function *fn,
               const Options &o, std::mt19937_64 &g, const std::vector<double> &smax, Result &res, KernelStats &ks)
      : a_(a), fn_(fn), o_(o), g_(g), smax_(smax), res_(res), ks_(ks), nkeys_(a.r.values.size()),
        m_(*a.m, a.r, fx::exec::Mode::Float), mag_(nkeys_, 0.0), hit_(nkeys_, 0), best_val_(nkeys_, -1.0),
        best_at_(nkeys_) {
    inputs(va);
    find_groups();
  }

  void run() {
    x_.assign(slots_.size(), 0.0);
    sample();
    const std::vector<size_t> order = loosest();
    find_moves(order);
    for (size_t k : order) {
      if (ks_.calls >= o_.max_calls || movable_.empty())
        break;
      if (slack(k) <= o_.loose_bits)
        continue; // reached meanwhile
      climb(k);
    }
  }

private:
  const fx::driver::Analysis &a_;
  const fx::ir::Function *fn_;
  const Options &o_;
  std::mt19937_64 &g_;
  const std::vector<double> &smax_; // the static max of a proven real value (0: not a target)
  Result &res_;
  KernelStats &ks_;
  const size_t nkeys_;
  fx::exec::Machine m_;
  std::vector<int> objs_;
  std::vector<Slot> slots_;
  int nscalars_ = 0;
  std::vector<size_t> movable_;
  std::vector<std::vector<size_t>> groups_;
  // the last call: every observed key's largest magnitude, and whether it was observed
  std::vector<double> mag_;
  std::vector<char> hit_;
  // per key, the best point this kernel reached
  std::vector<double> best_val_;
  std::vector<std::vector<double>> best_at_;
  std::vector<double> x_;                 // the point of phase 1
  std::vector<std::vector<size_t>> moves_; // per key, the inputs that move it

  double best_known(size_t k) const { return std::max(res_.max_mag[k], k < o_.known.size() ? o_.known[k] : 0.0); }
  double slack(size_t k) const {
    const double b = best_known(k);
    return smax_[k] > 0 && b > 0 ? std::log2(smax_[k] / b) : (smax_[k] > 0 ? INFINITY : 0.0);
  }

  // The kernel's inputs: every cell of its reference arguments and its scalar arguments.
  void inputs(const fx::verify::Analysed &va) {
    for (const fx::ir::Var *p : fn_->params) {
      if (p->is_ref) {
        const int oi = static_cast<int>(objs_.size());
        objs_.push_back(m_.object(p->type->st->name));
        const fx::verify::CellMap c = fx::verify::cells_of(va, p->type->st->name);
        for (size_t i = 0; i < c.path.size(); ++i) {
          Slot s;
          s.obj = oi;
          s.path = c.path[i];
          s.st = p->type->st->name;
          s.cell = i;
          s.integer = !c.real[i];
          s.fixed = !fx::verify::entry_range(va, c.key[i], s.lo, s.hi);
          slots_.push_back(s);
        }
      } else {
        Slot s;
        s.scalar = nscalars_++;
        s.integer = p->type->scalar != fx::ir::Scalar::Real;
        const int key = a_.r.key(a_.m->values().cell(p, 0));
        s.fixed = key < 0 || !fx::verify::entry_range(va, key, s.lo, s.hi);
        slots_.push_back(s);
      }
    }
    for (size_t i = 0; i < slots_.size(); ++i)
      if (!slots_[i].fixed)
        movable_.push_back(i);
  }

  // Groups of cells of one array that a joint move keeps related: all cells of a field, and
  // those along each one index (q_hist[*][c], S[k][*][j], ...). A constraint such as an
  // fx::range on a difference of neighbours survives a common shift or scaling. Also the
  // real cells of one argument that enter with the same range, values of one kind (two
  // sensors' sums of one rotation, W and Sig): a relation between them (|ix - Sig| small)
  // survives their common scaling, which moves no cell alone.
  void find_groups() {
    std::map<std::string, std::vector<size_t>> by;
    for (size_t i : movable_) {
      const Slot &sl = slots_[i];
      if (sl.obj < 0 || sl.integer)
        continue;
      {
        std::ostringstream kind;
        kind.precision(17);
        kind << sl.obj << ":range:" << sl.lo << ":" << sl.hi;
        by[kind.str()].push_back(i);
      }
      std::vector<std::pair<size_t, size_t>> idx; // [ ... ] spans
      for (size_t b = sl.path.find('['); b != std::string::npos; b = sl.path.find('[', b + 1))
        idx.push_back({b, sl.path.find(']', b)});
      if (idx.empty())
        continue;
      std::string all = sl.path;
      for (size_t j = idx.size(); j-- > 0;)
        all.replace(idx[j].first, idx[j].second - idx[j].first + 1, "[*]");
      by[std::to_string(sl.obj) + ":" + all].push_back(i);
      if (idx.size() > 1)
        for (const auto &sp : idx) {
          std::string one = sl.path;
          one.replace(sp.first, sp.second - sp.first + 1, "[*]");
          by[std::to_string(sl.obj) + ":" + one].push_back(i);
        }
    }
    for (auto &e : by)
      if (e.second.size() > 1)
        groups_.push_back(std::move(e.second));
  }

  // A joint move of group gi from point y: 0 shift up until a cell meets its hi, 1 down to a
  // lo, 2 scale until a cell meets its bound, 3 scale by -1 (where the ranges allow), 4 a
  // random common shift.
  void group_move(std::vector<double> &y, size_t gi, int how) {
    const std::vector<size_t> &gr = groups_[gi];
    double room = INFINITY;
    switch (how) {
    case 0:
    case 1:
      for (size_t i : gr)
        room = std::min(room, how == 0 ? slots_[i].hi - y[i] : y[i] - slots_[i].lo);
      for (size_t i : gr)
        y[i] += how == 0 ? room : -room;
      break;
    case 2:
      for (size_t i : gr)
        if (y[i] != 0)
          room = std::min(room, (y[i] > 0 ? slots_[i].hi : slots_[i].lo) / y[i]);
      if (std::isfinite(room) && room > 0)
        for (size_t i : gr)
          y[i] *= room;
      break;
    case 3:
      for (size_t i : gr)
        y[i] = -y[i];
      break;
    default: {
      double w = INFINITY;
      for (size_t i : gr)
        w = std::min(w, slots_[i].hi - slots_[i].lo);
      const double d = std::normal_distribution<double>(0.0, 0.1 * w)(g_);
      for (size_t i : gr)
        y[i] += d;
    }
    }
    for (size_t i : gr)
      y[i] = std::min(std::max(y[i], slots_[i].lo), slots_[i].hi);
  }

  // One call from point x: false if rejected (an assumption violated, an error, a value that
  // is not finite); else mag_ holds every observed key's largest magnitude.
  bool eval(const std::vector<double> &x) {
    std::vector<double> scal(nscalars_, 0.0);
    for (size_t i = 0; i < slots_.size(); ++i) {
      const Slot &s = slots_[i];
      const double v = s.fixed ? 0.0 : x[i];
      if (s.obj >= 0)
        m_.set(objs_[s.obj], s.path, v);
      else
        scal[s.scalar] = v;
    }
    m_.reset_observed();
    const long long before = m_.assumption_violations();
    ++ks_.calls;
    if (llvm::Expected<double> r = m_.call(fn_->name, objs_, scal); !r) {
      llvm::consumeError(r.takeError());
      ++ks_.errors;
      return false;
    }
    if (m_.assumption_violations() != before) {
      ++ks_.rejected;
      return false;
    }
    const auto &obs = m_.observed();
    for (size_t k = 0; k < nkeys_ && k < obs.size(); ++k) {
      hit_[k] = obs[k].seen;
      if (!obs[k].seen)
        continue;
      if (!std::isfinite(obs[k].lo) || !std::isfinite(obs[k].hi)) {
        ++ks_.errors;
        return false;
      }
      mag_[k] = std::max(std::fabs(obs[k].lo), std::fabs(obs[k].hi));
    }
    for (size_t k = 0; k < nkeys_ && k < obs.size(); ++k)
      if (hit_[k]) {
        res_.seen[k] = true;
        res_.max_mag[k] = std::max(res_.max_mag[k], mag_[k]);
      }
    return true;
  }

  void note_best() {
    for (size_t k = 0; k < nkeys_; ++k)
      if (hit_[k] && smax_[k] > 0 && mag_[k] > best_val_[k]) {
        best_val_[k] = mag_[k];
        best_at_[k] = x_;
      }
  }

  void random_point() {
    std::uniform_int_distribution<int> how(0, 19);
    for (size_t i : movable_) {
      const int h = how(g_); // lo 25%, hi 25%, 0 10%, uniform 40%
      x_[i] = pick_in(g_, slots_[i], h < 5 ? 0 : h < 10 ? 1 : h < 12 ? 2 : 4, 0.0);
    }
  }

  // Phase 1: the seeds, then random points of the box.
  void sample() {
    long seeds_used = 0;
    for (const Seed &sd : o_.seeds) {
      if (seeds_used >= o_.max_calls / 4)
        break;
      random_point(); // cells of structs the seed does not hold
      bool any = false;
      for (size_t i : movable_) {
        const Slot &sl = slots_[i];
        if (sl.obj < 0)
          continue;
        auto c = sd.cells.find(sl.st);
        if (c == sd.cells.end() || sl.cell >= c->second.size())
          continue;
        x_[i] = std::min(std::max(c->second[sl.cell], sl.lo), sl.hi);
        any = true;
      }
      if (!any)
        continue;
      ++seeds_used;
      if (eval(x_))
        note_best();
    }
    ks_.seeded = seeds_used;
    const long random_points = std::min(o_.random_points, o_.max_calls / 3);
    for (long t = 0; t < random_points; ++t) {
      random_point();
      if (eval(x_))
        note_best();
    }
  }

  // Phase 2's order: the values still loose, loosest first.
  std::vector<size_t> loosest() const {
    std::vector<size_t> order;
    for (size_t k = 0; k < nkeys_; ++k)
      if (best_val_[k] >= 0 && slack(k) > o_.loose_bits)
        order.push_back(k);
    std::sort(order.begin(), order.end(), [&](size_t p, size_t q) { return slack(p) > slack(q); });
    return order;
  }

  // Which inputs move which values: each input flipped to the other end of its range from one
  // feasible point (the best point of the loosest value). The climb first tries the ends of a
  // value's own inputs one by one (coordinate ascent: a multilinear form, as most of these
  // are, peaks at a corner), then random moves.
  void find_moves(const std::vector<size_t> &order) {
    moves_.assign(nkeys_, {});
    if (order.empty() || movable_.empty())
      return;
    const std::vector<double> base = best_at_[order.front()];
    if (!eval(base))
      return;
    const std::vector<double> base_mag = mag_;
    const std::vector<char> base_hit = hit_;
    for (size_t i : movable_) {
      if (ks_.calls >= o_.max_calls / 2)
        break;
      std::vector<double> y = base;
      const Slot &sl = slots_[i];
      y[i] = base[i] - sl.lo < sl.hi - base[i] ? sl.hi : sl.lo;
      if (!eval(y)) {
        y[i] = pick_in(g_, sl, 3, base[i]); // too far: a nudge
        if (!eval(y))
          continue;
      }
      for (size_t k = 0; k < nkeys_; ++k)
        if (smax_[k] > 0 && (hit_[k] != base_hit[k] || (hit_[k] && mag_[k] != base_mag[k])))
          moves_[k].push_back(i);
    }
  }

  // Phase 2 for value k: hill climbing from its best point.
  void climb(size_t k) {
    std::vector<double> cur = best_at_[k];
    double cur_val = best_val_[k];
    std::vector<size_t> rel_groups; // the groups holding an input that moves k
    {
      std::vector<char> in_moves(slots_.size(), 0);
      for (size_t i : moves_[k])
        in_moves[i] = 1;
      for (size_t gi = 0; gi < groups_.size(); ++gi)
        for (size_t i : groups_[gi])
          if (in_moves[i]) {
            rel_groups.push_back(gi);
            break;
          }
    }
    // Move to y if k is larger there (strict) or no smaller (a plateau is crossed).
    auto take = [&](std::vector<double> &y, bool strict) {
      if (!eval(y) || !hit_[k] || (strict ? mag_[k] <= cur_val : mag_[k] < cur_val))
        return false;
      cur_val = mag_[k];
      cur = std::move(y);
      return true;
    };
    for (int sweep = 0; sweep < 2; ++sweep) {
      bool better = false;
      for (size_t i : moves_[k]) {
        for (int end = 0; end < 2 && ks_.calls < o_.max_calls; ++end) {
          std::vector<double> y = cur;
          y[i] = pick_in(g_, slots_[i], end, cur[i]);
          if (y[i] != cur[i] && take(y, true))
            better = true;
        }
      }
      for (size_t gi : rel_groups) {
        for (int how = 0; how < 4 && ks_.calls < o_.max_calls; ++how) {
          std::vector<double> y = cur;
          group_move(y, gi, how);
          if (y != cur && take(y, true))
            better = true;
        }
      }
      if (!better)
        break;
    }
    for (int s = 0; s < o_.climb_steps && ks_.calls < o_.max_calls; ++s) {
      std::vector<double> y = cur;
      if (!rel_groups.empty() && g_() % 3 == 0) { // a joint move of one related group
        group_move(y, rel_groups[g_() % rel_groups.size()], static_cast<int>(g_() % 5));
        take(y, false);
        continue;
      }
      const int n = 1 + static_cast<int>(g_() % 3);
      for (int j = 0; j < n; ++j) {
        const size_t i = movable_[g_() % movable_.size()];
        const int h = static_cast<int>(g_() % 6); // lo, hi, 0 or uniform, nudge (half)
        y[i] = pick_in(g_, slots_[i], h == 2 ? static_cast<int>(2 + 2 * (g_() % 2)) : h > 3 ? 3 : h, cur[i]);
      }
      take(y, false);
    }
  }
};

} // namespace

Result search(const fx::driver::Analysis &a, const Options &o) {
  const fx::verify::Analysed va{a.m.get(), a.r, a.plan, a.pricing};
  const auto t0 = std::chrono::steady_clock::now();
  const size_t nkeys = a.r.values.size();
  Result res;
  res.max_mag.assign(nkeys, 0.0);
  res.seen.assign(nkeys, false);
  std::mt19937_64 g(o.seed);
  std::vector<double> smax(nkeys, 0.0);
  for (size_t k = 0; k < nkeys; ++k) {
    const auto &v = a.r.values[k];
    if (v.seen && !v.assumed && !v.global && v.scalar == fx::ir::Scalar::Real && std::isfinite(v.range.mag()))
      smax[k] = v.range.mag();
  }
  for (auto &fp : a.m->functions) {
    const fx::ir::Function *fn = fp.get();
    if (!fn->is_kernel || !fn->defined)
      continue;
    KernelStats ks;
    ks.name = fn->name;
    ks.skipped = fx::verify::unsupported_params(*fn);
    if (ks.skipped.empty())
      KernelSearch(a, va, fn, o, g, smax, res, ks).run();
    res.kernels.push_back(ks);
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

} // namespace boxsearch
