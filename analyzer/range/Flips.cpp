// Flips.cpp: a branch the fixed-point code may decide otherwise than exact arithmetic (the
// roundoff pass; see Interp.h): both arms, the jump between them, and the returns it may
// move (Interp::exec_flip, end_flips).
#include "range/Interp.h"

#include <algorithm>

namespace fx::ranges {

void Interp::exec_flip(const ir::Stmt *s, Frame &f, size_t facts_before) {
  // The fixed-point code may take the other arm (roundoff pass): both arms from the same
  // state, each refined by its condition relaxed by the operands' error bounds (the values
  // of either code that can reach it; unrefined, a saturation's arms held the whole range
  // of what it saturates: the seventh newcomer's trial, [-32, 32] for out in [-1, 1]), and
  // every cell they leave different carries the jump between them.
  std::vector<AVal> before = mem_;
  const int returns_before = f.returns;
  // one arm from the memory there, its refined cells given back where it did not store
  auto arm = [&](const std::vector<const ir::Stmt *> &body, const Touched &t) {
    ++flipping_;
    exec(body, f);
    --flipping_;
    untouch(mem_, before, t);
    facts_.resize(facts_before);
  };
  Touched touched;
  refine(s->cond, true, f, true, &touched);
  arm(s->body, touched);
  const bool dead_then = f.dead;
  std::vector<AVal> after_then = std::move(mem_);
  mem_ = before;
  f.dead = false;
  touched.clear();
  refine(s->cond, false, f, true, &touched);
  arm(s->other, touched);
  const bool dead_else = f.dead;
  if (f.returns != returns_before) {
    // a return in a flipping branch: the fixed-point code may leave the function here while
    // the exact one goes on (or the other way round): bounded at the function's end
    f.flip_ret = true;
    if (f.exit_mem)
      f.flip_exits.push_back(*f.exit_mem);
  }
  if (dead_then || dead_else) {
    if (dead_then && dead_else) {
      f.dead = true;
      return;
    }
    if (dead_else)
      mem_ = std::move(after_then);
    f.dead = false;
    return;
  }
  std::vector<double> spread = flip_spreads(mem_, after_then);
  // The two codes take different arms only where the exact values are within the error
  // bounds of the comparison's boundary: the arms run again from that band (both relaxed
  // refinements) bound the jump between them, where the whole arms' hulls did (a saturation
  // at 1 jumped by the width of its range, not by its error). Only where the band narrows a
  // cell and no arm returns.
  if (f.returns == returns_before) {
    std::vector<AVal> full_else = std::move(mem_);
    mem_ = before;
    Touched band;
    refine(s->cond, true, f, true, &band);
    refine(s->cond, false, f, true, &band);
    if (!band.empty()) {
      const std::vector<AVal> band_before = mem_;
      arm(s->body, band);
      const bool band_dead = f.dead;
      std::vector<AVal> band_then = std::move(mem_);
      mem_ = band_before;
      f.dead = false;
      arm(s->other, band);
      if (!band_dead && !f.dead && f.returns == returns_before) {
        const std::vector<double> narrow = flip_spreads(mem_, band_then);
        for (size_t c = 0; c < spread.size() && c < narrow.size(); ++c)
          spread[c] = std::min(spread[c], narrow[c]);
      }
      f.dead = false;
    }
    mem_ = std::move(full_else);
  }
  join_into(mem_, after_then);
  carry_spreads(mem_, spread);
}

// Where a flipping branch's arm returned (exec_if), the fixed-point and the exact code may
// leave the function at different returns: the result may be any returned value, a cell any
// value some path leaves in it. Each holds both within the hull of its values, so the width of
// that hull bounds its error: for the result, and for every cell the paths after such a
// branch change (its value at the end differs from the one in the exit memory there).
void Interp::end_flips(Frame &f, std::vector<AVal> &exit) {
  if (!tr_ || !f.flip_ret)
    return;
  if (f.ret)
    f.ret->err = std::max(f.ret->err, tr_->flip_spread(*f.ret, *f.ret));
  for (const std::vector<AVal> &at : f.flip_exits)
    for (size_t c = 0; c < exit.size() && c < at.size(); ++c)
      if (exit[c].init && at[c].init && exit[c].vid != at[c].vid)
        carry_spread(exit, c, tr_->flip_spread(exit[c], exit[c]));
}

// Per cell, the jump between two memories the fixed-point and the exact code may end in
// (0 where they hold one value).
std::vector<double> Interp::flip_spreads(const std::vector<AVal> &a, const std::vector<AVal> &b) const {
  std::vector<double> spread(std::max(a.size(), b.size()), 0.0);
  for (size_t c = 0; c < a.size() && c < b.size(); ++c)
    if (a[c].vid != b[c].vid && a[c].init && b[c].init)
      spread[c] = tr_->flip_spread(a[c], b[c]);
  return spread;
}

void Interp::carry_spreads(std::vector<AVal> &mem, const std::vector<double> &spread) {
  for (size_t c = 0; c < mem.size() && c < spread.size(); ++c)
    carry_spread(mem, c, spread[c]);
}

// A cell's error raised by the walk itself (a flipped branch's spread, a split's boundary):
// the value it holds from here carries it, so its value's bound does too (as a store's would).
void Interp::carry_spread(std::vector<AVal> &mem, size_t cell, double spread) {
  if (!(spread > mem[cell].err))
    return;
  mem[cell].err = spread;
  if (cell < cell_key_.size() && cell_key_[cell] >= 0 && res_.values[cell_key_[cell]].scalar == ir::Scalar::Real)
    tr_->note(res_.values[cell_key_[cell]], mem[cell]);
}

void Interp::untouch(std::vector<AVal> &mem, const std::vector<AVal> &before, const Touched &t) {
  for (auto it = t.rbegin(); it != t.rend(); ++it)
    if (it->first < static_cast<int64_t>(mem.size()) && it->first < static_cast<int64_t>(before.size()) &&
        mem[it->first].vid == it->second)
      mem[it->first] = before[it->first];
}


} // namespace fx::ranges
