// Parts.cpp: an integer truncated from a real, analysed value by value (see Interp.h).
//
// `int i = (int)s;` (a declaration or an assignment) with s one real cell: intervals relate
// neither s - i nor a table's cells around i to the segment s lies in, so a table's linear
// interpolation between kTab[i] and kTab[i + 1] would be bounded by the whole table's spread.
// Where i takes at most kMaxIntParts values, the statements after it (to the end of their
// block) are analysed once per value v, with i = v and s within the reals that truncate to v
// ([v, v + 1] for v > 0, [v - 1, v] for v < 0, [-1, 1] for 0); the parts' memories are joined.
//
// The roundoff pass: in each part the fixed-point i is v too (the part's fixed-point s
// truncates to v), so an index made of it is exact there. Where rounding moves s across the
// boundary b between v and v + 1 (s within its error bound e of b), the fixed-point code takes
// the neighbouring part: both are analysed again with s in [b - e, b + e], and every cell they
// leave different, and the value returned, carries the spread between the two as its error
// (as a branch the fixed-point code may decide otherwise does, Interp::exec_if). So a
// continuous interpolation costs its slope times the window, a table with a jump the jump.
// Parts are not nested. Where s's error reaches half a unit (the windows would overlap), the
// two sides of a boundary end differently (one returns, the other goes on), or a part raises
// a finding (its message would describe that part alone), the statements are analysed as a
// whole as before (an index made of i is then fx-domain).
#include "range/Interp.h"

#include <cmath>
#include <set>

namespace fx::ranges {

struct Interp::PartRun {
  bool alive = false;
  std::vector<AVal> mem;
  std::optional<AVal> ret;
  std::optional<std::vector<AVal>> exit_mem;
};

namespace {
// the reals that truncate to v (closed: every real of the part)
Interval truncating_to(double v) {
  if (v > 0)
    return Interval(v, v + 1);
  if (v < 0)
    return Interval(v - 1, v);
  return Interval(-1, 1);
}
bool overlap(const Interval &a, const Interval &b) { return a.lo <= b.hi && b.lo <= a.hi; }
} // namespace

Interp::PartRun Interp::run_part(const std::vector<const ir::Stmt *> &rest, const std::vector<AVal> &at,
                                 int64_t icell, int64_t scell, double v, const Interval &exact_s,
                                 const Interval &fixed_s, Frame &f) {
  mem_ = at;
  AVal &i = mem_[icell];
  i.iv = Interval::point(v);
  i.has_af = false;
  i.sym = -1;
  i.vid = next_vid_++;
  if (tr_) {
    i.err = 0;
    i.form.reset();
    i.form_err = -1;
    i.taylor = false;
    if (i.has_fx)
      i.fx = Interval::point(v);
  }
  AVal &s = mem_[scell];
  s.iv = meet(s.range(), exact_s);
  s.sym = -1;
  s.vid = next_vid_++;
  if (tr_ && s.has_fx)
    s.fx = meet(s.fx, fixed_s);
  const long long narrowed = s.vid;
  const size_t facts_before = facts_.size();
  PartRun r;
  std::swap(r.ret, f.ret);
  std::swap(r.exit_mem, f.exit_mem);
  f.dead = false;
  exec(rest, f);
  facts_.resize(facts_before);
  r.alive = !f.dead;
  if (r.alive)
    r.mem = std::move(mem_);
  std::swap(r.ret, f.ret);
  std::swap(r.exit_mem, f.exit_mem);
  f.dead = false;
  // s untouched by the statements: its value is the one before the part narrowed it (its
  // parts differ only in what the analysis knew of it, not in what the codes hold)
  if (r.alive && r.mem[scell].vid == narrowed)
    r.mem[scell] = at[scell];
  if (r.exit_mem && (*r.exit_mem)[scell].vid == narrowed)
    (*r.exit_mem)[scell] = at[scell];
  return r;
}

bool Interp::split_on_int(const std::vector<const ir::Stmt *> &body, size_t at, Frame &f) {
  const ir::Stmt *st = body[at];
  if (parts_depth_ > 0 || (st->kind != ir::Stmt::Decl && st->kind != ir::Stmt::Assign) || !st->value ||
      st->value->op != ir::Op::ToInt || st->value->args[0]->op != ir::Op::Load)
    return false;
  int64_t icell = -1;
  if (st->kind == ir::Stmt::Decl) {
    if (st->var->type->cells() != 1)
      return false;
    icell = f.base.at(st->var->id);
  } else {
    const std::vector<int64_t> cells = resolve(st->lhs, f, st->loc);
    if (cells.size() != 1)
      return false;
    icell = cells[0];
  }
  const std::vector<int64_t> scells = resolve(st->value->args[0]->place, f, st->loc);
  if (scells.size() != 1 || scells[0] == icell || !mem_[icell].init || !mem_[scells[0]].init)
    return false;
  const int64_t scell = scells[0];
  const Interval ir_ = mem_[icell].range(), sr = mem_[scell].range();
  if (!ir_.bounded() || !sr.bounded() || !(ir_.hi > ir_.lo) || ir_.hi - ir_.lo + 1 > kMaxIntParts)
    return false;
  const double e = tr_ ? mem_[scell].err : 0.0;
  if (!(e < 0.5))
    return false;
  const std::vector<AVal> before = mem_;
  const std::optional<AVal> ret_before = f.ret;
  const std::optional<std::vector<AVal>> exit_before = f.exit_mem;
  const std::vector<const ir::Stmt *> rest(body.begin() + static_cast<long>(at) + 1, body.end());
  const size_t diags_before = diags_.items.size();
  const std::set<std::pair<int, int>> reported_before = reported_;
  ++parts_depth_;
  std::vector<PartRun> runs;
  // spreads between the two sides of each boundary (roundoff pass), applied after the join
  std::vector<std::pair<size_t, size_t>> sides;
  for (double v = ir_.lo; v <= ir_.hi && !abort_; ++v) {
    const Interval part = truncating_to(v);
    if (overlap(sr, part))
      runs.push_back(run_part(rest, before, icell, scell, v, meet(sr, part), part, f));
  }
  if (tr_ && e > 0)
    for (double v = ir_.lo; v < ir_.hi && !abort_; ++v) {
      const double b = v >= 0 ? v + 1 : v;
      const Interval near(b - e, b + e);
      if (!overlap(sr, near))
        continue;
      const Interval window = meet(sr, near);
      const Interval fixed_window = widen(window, e);
      runs.push_back(run_part(rest, before, icell, scell, v, window, fixed_window, f));
      runs.push_back(run_part(rest, before, icell, scell, v + 1, window, fixed_window, f));
      sides.emplace_back(runs.size() - 2, runs.size() - 1);
    }
  --parts_depth_;
  // A finding raised in a part would describe that part's ranges only: where the parts
  // raise one, the statements are analysed as a whole, and their findings with them.
  bool same_ends = !abort_ && diags_.items.size() == diags_before;
  for (const auto &[a, b] : sides)
    same_ends = same_ends && runs[a].alive == runs[b].alive && runs[a].ret.has_value() == runs[b].ret.has_value() &&
                runs[a].exit_mem.has_value() == runs[b].exit_mem.has_value();
  if (!same_ends) { // analysed as a whole (the parts' records stand: each is sound for its part)
    diags_.items.resize(diags_before);
    reported_ = reported_before;
    mem_ = before;
    f.ret = ret_before;
    f.exit_mem = exit_before;
    f.dead = false;
    exec(rest, f);
    return true;
  }
  // the join of every part
  std::optional<std::vector<AVal>> joined;
  f.ret = ret_before;
  f.exit_mem = exit_before;
  for (PartRun &r : runs) {
    if (r.alive) {
      if (joined)
        join_into(*joined, r.mem);
      else
        joined = r.mem;
    }
    if (r.ret)
      f.ret = f.ret ? join(*f.ret, *r.ret) : *r.ret;
    if (r.exit_mem) {
      if (f.exit_mem)
        join_into(*f.exit_mem, *r.exit_mem);
      else
        f.exit_mem = r.exit_mem;
    }
  }
  // across a boundary the fixed-point code may take the other part: the spread between them
  for (const auto &[a, b] : sides) {
    if (runs[a].alive)
      carry_spreads(*joined, flip_spreads(runs[a].mem, runs[b].mem));
    if (runs[a].exit_mem)
      carry_spreads(*f.exit_mem, flip_spreads(*runs[a].exit_mem, *runs[b].exit_mem));
    if (runs[a].ret)
      f.ret->err = std::max(f.ret->err, tr_->flip_spread(*runs[a].ret, *runs[b].ret));
  }
  if (joined)
    mem_ = std::move(*joined);
  else
    f.dead = true;
  return true;
}

} // namespace fx::ranges
