// box_search.cpp: see box_search.h.
#include "box_search.h"
#include "ir/Values.h"

#include "exec/Exec.h"
#include "verify/Verify.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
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

} // namespace

Result search(const fx::driver::Analysis &a, const Options &o) {
  const fx::verify::Analysed va{a.m.get(), a.r, a.plan, a.pricing};
  const auto t0 = std::chrono::steady_clock::now();
  const size_t nkeys = a.r.values.size();
  Result res;
  res.max_mag.assign(nkeys, 0.0);
  res.seen.assign(nkeys, false);
  std::mt19937_64 g(o.seed);

  // The static max of a proven real value (0: not a target of the search).
  std::vector<double> smax(nkeys, 0.0);
  for (size_t k = 0; k < nkeys; ++k) {
    const auto &v = a.r.values[k];
    if (v.seen && !v.assumed && !v.global && v.scalar == fx::ir::Scalar::Real && std::isfinite(v.range.mag()))
      smax[k] = v.range.mag();
  }
  auto best_known = [&](size_t k) {
    return std::max(res.max_mag[k], k < o.known.size() ? o.known[k] : 0.0);
  };
  auto slack = [&](size_t k) {
    const double b = best_known(k);
    return smax[k] > 0 && b > 0 ? std::log2(smax[k] / b) : (smax[k] > 0 ? INFINITY : 0.0);
  };

  for (auto &fp : a.m->functions) {
    const fx::ir::Function *fn = fp.get();
    if (!fn->is_kernel || !fn->defined)
      continue;
    KernelStats ks;
    ks.name = fn->name;
    ks.skipped = fx::verify::unsupported_params(*fn);
    if (!ks.skipped.empty()) {
      res.kernels.push_back(ks);
      continue;
    }
    fx::exec::Machine m(*a.m, a.r, fx::exec::Mode::Float);
    std::vector<int> objs;
    std::vector<Slot> slots;
    int nscalars = 0;
    for (const fx::ir::Var *p : fn->params) {
      if (p->is_ref) {
        const int oi = static_cast<int>(objs.size());
        objs.push_back(m.object(p->type->st->name));
        const fx::verify::CellMap c = fx::verify::cells_of(va, p->type->st->name);
        for (size_t i = 0; i < c.path.size(); ++i) {
          Slot s;
          s.obj = oi;
          s.path = c.path[i];
          s.st = p->type->st->name;
          s.cell = i;
          s.integer = !c.real[i];
          s.fixed = !fx::verify::entry_range(va, c.key[i], s.lo, s.hi);
          slots.push_back(s);
        }
      } else {
        Slot s;
        s.scalar = nscalars++;
        s.integer = p->type->scalar != fx::ir::Scalar::Real;
        const int key = a.r.key(a.m->values().cell(p, 0));
        s.fixed = key < 0 || !fx::verify::entry_range(va, key, s.lo, s.hi);
        slots.push_back(s);
      }
    }
    std::vector<size_t> movable;
    for (size_t i = 0; i < slots.size(); ++i)
      if (!slots[i].fixed)
        movable.push_back(i);
    // Groups of cells of one array that a joint move keeps related: all cells of a field,
    // and those along each one index (q_hist[*][c], S[k][*][j], ...). A constraint such as an
    // fx::range on a difference of neighbours survives a common shift or scaling.
    std::vector<std::vector<size_t>> groups;
    {
      std::map<std::string, std::vector<size_t>> by;
      for (size_t i : movable) {
        const Slot &sl = slots[i];
        if (sl.obj < 0 || sl.integer)
          continue;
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
          groups.push_back(std::move(e.second));
    }
    // A joint move of group gi from point x: 0 shift up until a cell meets its hi, 1 down to
    // a lo, 2 scale until a cell meets its bound, 3 scale by -1 (where the ranges allow),
    // 4 a random common shift.
    auto group_move = [&](std::vector<double> &y, size_t gi, int how) {
      const std::vector<size_t> &gr = groups[gi];
      double room = INFINITY;
      switch (how) {
      case 0:
      case 1:
        for (size_t i : gr)
          room = std::min(room, how == 0 ? slots[i].hi - y[i] : y[i] - slots[i].lo);
        for (size_t i : gr)
          y[i] += how == 0 ? room : -room;
        break;
      case 2:
        for (size_t i : gr)
          if (y[i] != 0)
            room = std::min(room, (y[i] > 0 ? slots[i].hi : slots[i].lo) / y[i]);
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
          w = std::min(w, slots[i].hi - slots[i].lo);
        const double d = std::normal_distribution<double>(0.0, 0.1 * w)(g);
        for (size_t i : gr)
          y[i] += d;
      }
      }
      for (size_t i : gr)
        y[i] = std::min(std::max(y[i], slots[i].lo), slots[i].hi);
    };

    // One call from point x: false if rejected (an assumption violated, an error, a value
    // that is not finite); else mag holds every observed key's largest magnitude.
    std::vector<double> mag(nkeys, 0.0);
    std::vector<char> hit(nkeys, 0);
    auto eval = [&](const std::vector<double> &x) {
      std::vector<double> scal(nscalars, 0.0);
      for (size_t i = 0; i < slots.size(); ++i) {
        const Slot &s = slots[i];
        const double v = s.fixed ? 0.0 : x[i];
        if (s.obj >= 0)
          m.set(objs[s.obj], s.path, v);
        else
          scal[s.scalar] = v;
      }
      m.reset_observed();
      const long long before = m.assumption_violations();
      ++ks.calls;
      try {
        m.call(fn->name, objs, scal);
      } catch (const std::exception &) {
        ++ks.errors;
        return false;
      }
      if (m.assumption_violations() != before) {
        ++ks.rejected;
        return false;
      }
      const auto &obs = m.observed();
      for (size_t k = 0; k < nkeys && k < obs.size(); ++k) {
        hit[k] = obs[k].seen;
        if (!obs[k].seen)
          continue;
        if (!std::isfinite(obs[k].lo) || !std::isfinite(obs[k].hi)) {
          ++ks.errors;
          return false;
        }
        mag[k] = std::max(std::fabs(obs[k].lo), std::fabs(obs[k].hi));
      }
      for (size_t k = 0; k < nkeys && k < obs.size(); ++k)
        if (hit[k]) {
          res.seen[k] = true;
          res.max_mag[k] = std::max(res.max_mag[k], mag[k]);
        }
      return true;
    };

    // Phase 1: the seeds, then random points of the box. Per key, the best point this kernel
    // reached.
    std::vector<double> best_val(nkeys, -1.0);
    std::vector<std::vector<double>> best_at(nkeys);
    std::vector<double> x(slots.size(), 0.0);
    auto note_best = [&] {
      for (size_t k = 0; k < nkeys; ++k)
        if (hit[k] && smax[k] > 0 && mag[k] > best_val[k]) {
          best_val[k] = mag[k];
          best_at[k] = x;
        }
    };
    std::uniform_int_distribution<int> how(0, 19);
    auto random_point = [&] {
      for (size_t i : movable) {
        const int h = how(g); // lo 25%, hi 25%, 0 10%, uniform 40%
        x[i] = pick_in(g, slots[i], h < 5 ? 0 : h < 10 ? 1 : h < 12 ? 2 : 4, 0.0);
      }
    };
    long seeds_used = 0;
    for (const Seed &sd : o.seeds) {
      if (seeds_used >= o.max_calls / 4)
        break;
      random_point(); // cells of structs the seed does not hold
      bool any = false;
      for (size_t i : movable) {
        const Slot &sl = slots[i];
        if (sl.obj < 0)
          continue;
        auto c = sd.cells.find(sl.st);
        if (c == sd.cells.end() || sl.cell >= c->second.size())
          continue;
        x[i] = std::min(std::max(c->second[sl.cell], sl.lo), sl.hi);
        any = true;
      }
      if (!any)
        continue;
      ++seeds_used;
      if (eval(x))
        note_best();
    }
    ks.seeded = seeds_used;
    const long random_points = std::min(o.random_points, o.max_calls / 3);
    for (long t = 0; t < random_points; ++t) {
      random_point();
      if (eval(x))
        note_best();
    }

    // Phase 2: hill climbing, loosest values first, from the best point of each.
    std::vector<size_t> order;
    for (size_t k = 0; k < nkeys; ++k)
      if (best_val[k] >= 0 && slack(k) > o.loose_bits)
        order.push_back(k);
    std::sort(order.begin(), order.end(), [&](size_t p, size_t q) { return slack(p) > slack(q); });
    // Which inputs move which values: each input flipped to the other end of its range from
    // one feasible point (the best point of the loosest value). The climb first tries the
    // ends of a value's own inputs one by one (coordinate ascent: a multilinear form, as most
    // of these are, peaks at a corner), then random moves.
    std::vector<std::vector<size_t>> moves(nkeys);
    if (!order.empty() && !movable.empty()) {
      const std::vector<double> base = best_at[order.front()];
      if (eval(base)) {
        const std::vector<double> base_mag = mag;
        const std::vector<char> base_hit = hit;
        for (size_t i : movable) {
          if (ks.calls >= o.max_calls / 2)
            break;
          std::vector<double> y = base;
          const Slot &sl = slots[i];
          y[i] = base[i] - sl.lo < sl.hi - base[i] ? sl.hi : sl.lo;
          if (!eval(y)) {
            y[i] = pick_in(g, sl, 3, base[i]); // too far: a nudge
            if (!eval(y))
              continue;
          }
          for (size_t k = 0; k < nkeys; ++k)
            if (smax[k] > 0 && (hit[k] != base_hit[k] || (hit[k] && mag[k] != base_mag[k])))
              moves[k].push_back(i);
        }
      }
    }
    for (size_t k : order) {
      if (ks.calls >= o.max_calls || movable.empty())
        break;
      if (slack(k) <= o.loose_bits)
        continue; // reached meanwhile
      std::vector<double> cur = best_at[k];
      double cur_val = best_val[k];
      std::vector<size_t> rel_groups; // the groups holding an input that moves k
      {
        std::vector<char> in_moves(slots.size(), 0);
        for (size_t i : moves[k])
          in_moves[i] = 1;
        for (size_t gi = 0; gi < groups.size(); ++gi)
          for (size_t i : groups[gi])
            if (in_moves[i]) {
              rel_groups.push_back(gi);
              break;
            }
      }
      // Move to y if k is larger there (strict) or no smaller (a plateau is crossed).
      auto take = [&](std::vector<double> &y, bool strict) {
        if (!eval(y) || !hit[k] || (strict ? mag[k] <= cur_val : mag[k] < cur_val))
          return false;
        cur_val = mag[k];
        cur = std::move(y);
        return true;
      };
      for (int sweep = 0; sweep < 2; ++sweep) {
        bool better = false;
        for (size_t i : moves[k]) {
          for (int end = 0; end < 2 && ks.calls < o.max_calls; ++end) {
            std::vector<double> y = cur;
            y[i] = pick_in(g, slots[i], end, cur[i]);
            if (y[i] != cur[i] && take(y, true))
              better = true;
          }
        }
        for (size_t gi : rel_groups) {
          for (int how = 0; how < 4 && ks.calls < o.max_calls; ++how) {
            std::vector<double> y = cur;
            group_move(y, gi, how);
            if (y != cur && take(y, true))
              better = true;
          }
        }
        if (!better)
          break;
      }
      for (int s = 0; s < o.climb_steps && ks.calls < o.max_calls; ++s) {
        std::vector<double> y = cur;
        if (!rel_groups.empty() && g() % 3 == 0) { // a joint move of one related group
          group_move(y, rel_groups[g() % rel_groups.size()], static_cast<int>(g() % 5));
          take(y, false);
          continue;
        }
        const int n = 1 + static_cast<int>(g() % 3);
        for (int j = 0; j < n; ++j) {
          const size_t i = movable[g() % movable.size()];
          const int h = static_cast<int>(g() % 6); // lo, hi, 0 or uniform, nudge (half)
          y[i] = pick_in(g, slots[i], h == 2 ? static_cast<int>(2 + 2 * (g() % 2)) : h > 3 ? 3 : h, cur[i]);
        }
        take(y, false);
      }
    }
    res.kernels.push_back(ks);
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

} // namespace boxsearch
