// Interp.cpp: memory, statements and calls of the abstract interpreter (see Interp.h).
#include "range/Interp.h"
#include "ir/Values.h"

#include <set>

#include <cmath>

namespace fx::ranges {

Interp::Interp(const ir::Module &m, const Options &opt, DiagList &diags, Result &res,
               Prover *prover, PassState &ps, const ErrorTransfer *tr)
    : m_(m), opt_(opt), diags_(diags), res_(res), prover_(prover), ps_(ps), tr_(tr) {}

int Interp::key_for(const ir::Var *root, int64_t cell) {
  auto ck = std::make_pair(root->id, cell);
  auto it = key_cache_.find(ck);
  if (it != key_cache_.end())
    return it->second;
  const int key = value_key(m_.values().cell(root, cell));
  key_cache_[ck] = key;
  return key;
}

// The key of a value (ir::Values id): made when a kernel first reaches it.
int Interp::value_key(int value) {
  const ir::Values &vals = m_.values();
  if (res_.key_of_value.size() < static_cast<size_t>(vals.size()))
    res_.key_of_value.resize(vals.size(), -1);
  int &slot = res_.key_of_value.at(value);
  if (slot < 0) {
    const ir::ValueInfo &info = vals.info(value);
    slot = static_cast<int>(res_.values.size());
    ValueRange v;
    v.value = value;
    v.name = info.name;
    v.annot = info.annot;
    v.scalar = info.scalar;
    v.decl_loc = info.decl_loc;
    v.global = info.global;
    res_.values.push_back(v);
  }
  return slot;
}

int64_t Interp::alloc(const ir::Var *v) {
  const int64_t base = static_cast<int64_t>(mem_.size());
  const int64_t n = v->type->cells();
  for (int64_t i = 0; i < n; ++i) {
    AVal a;
    a.init = false;
    a.iv = Interval::top();
    mem_.push_back(a);
    cell_key_.push_back(key_for(v, i));
  }
  return base;
}

AVal Interp::make(const Interval &iv, bool assumed) {
  AVal a;
  a.iv = iv;
  a.set_assumed(assumed);
  a.vid = next_vid_++;
  if (iv.bounded()) {
    a.af = Affine::fresh(iv, next_symbol_++);
    a.has_af = true;
  }
  a.sym = syms_.leaf(iv);
  return a;
}

void Interp::init_entry(const ir::Var *v, int64_t base, bool input) {
  const int64_t n = v->type->cells();
  for (int64_t i = 0; i < n; ++i) {
    const int key = cell_key_[base + i];
    const ValueRange &vr = res_.values[key];
    if (!vr.annot || !vr.annot->has_range) {
      if (input && ps_.emit && reported_.insert({-1, key}).second)
        diags_.add(FindingId::Annotation, vr.decl_loc,
                   "input '" + vr.name + "' has no range: annotate it with FX_RANGE(lo, hi)");
      continue; // stays uninitialised: a read reports it
    }
    Interval iv(vr.annot->lo, vr.annot->hi);
    auto e = ps_.entry.find(key);
    if (e != ps_.entry.end())
      iv = e->second;
    AVal a = make(iv, ps_.entry_assumed.count(key) > 0);
    if (tr_ && vr.scalar == ir::Scalar::Real) // quantised to its price on entry
      tr_->entry(a, key, iv);
    mem_[base + i] = a;
  }
}

std::vector<int64_t> Interp::resolve(const ir::Place &p, Frame &f, ir::SrcLoc loc) {
  int64_t base;
  if (p.root->kind == ir::Var::Global) {
    auto it = global_base_.find(p.root->id);
    if (it == global_base_.end()) {
      base = alloc(p.root);
      for (size_t i = 0; i < p.root->init.size(); ++i) {
        AVal a;
        a.iv = Interval::point(p.root->init[i]);
        a.af = Affine::constant(p.root->init[i]);
        a.has_af = true;
        a.vid = next_vid_++;
        a.sym = syms_.constant(p.root->init[i]);
        const int key = cell_key_[base + i];
        if (tr_ && res_.values[key].scalar == ir::Scalar::Real) // the table as emitted
          tr_->table(a, key, p.root->init[i]);
        mem_[base + i] = a;
      }
      global_base_[p.root->id] = base;
    } else {
      base = it->second;
    }
  } else {
    auto it = f.base.find(p.root->id);
    if (it == f.base.end()) { // the frontend gives every variable a frame: never silently
      fatal(loc, "internal: '" + p.root->name + "' has no storage here; please report this input");
      return {};
    }
    base = it->second;
  }
  std::vector<int64_t> offs{0};
  const ir::Type *t = p.root->type;
  for (const ir::PathStep &st : p.path) {
    if (st.field >= 0) {
      const ir::Field &fd = t->st->fields[st.field];
      for (auto &o : offs)
        o += fd.offset;
      t = fd.type;
      continue;
    }
    const AVal iv = eval(st.index, f);
    // the cells the fixed-point index can select (check reports it)
    const Interval ix = tr_ ? tr_->index_cells(iv) : iv.range();
    const int64_t per = t->elem->cells();
    int64_t lo = static_cast<int64_t>(std::ceil(std::max(ix.lo, -1e15)));
    int64_t hi = static_cast<int64_t>(std::floor(std::min(ix.hi, 1e15)));
    if (lo < 0 || hi >= t->length) {
      if (ps_.emit && reported_.insert({-2, st.index->id}).second)
        diags_.add(FindingId::Domain, st.index->loc,
                   "array index may be out of bounds: its range " + ix.str() +
                       " exceeds [0, " + std::to_string(t->length - 1) + "]");
      lo = std::max<int64_t>(lo, 0);
      hi = std::min<int64_t>(hi, t->length - 1);
    }
    std::vector<int64_t> next;
    for (int64_t o : offs)
      for (int64_t i = lo; i <= hi; ++i)
        next.push_back(o + i * per);
    offs = std::move(next);
    t = t->elem;
  }
  (void)loc;
  for (auto &o : offs)
    o += base;
  return offs;
}

AVal Interp::load(int64_t cell, const ir::Expr * /*at*/) {
  AVal v = mem_[cell];
  const int key = cell_key_[cell];
  if (v.entry && cell < static_cast<int64_t>(read_entry_.size()))
    read_entry_[cell] = true;
  v.entry = false; // what it holds flows on as a value, not as this cell's entry
  ValueRange &vr = res_.values[key];
  if (!v.init) {
    if (ps_.emit && !reported_.count({-1, key}) && reported_.insert({-3, key}).second)
      diags_.add(FindingId::Annotation, vr.decl_loc,
                 "'" + vr.name + "' is read but has no range and is not written first: annotate "
                 "it with FX_RANGE(lo, hi)");
    v = make(Interval::top(), true);
    v.init = true;
  }
  vr.range = vr.seen ? hull(vr.range, v.range()) : v.range();
  vr.seen = true;
  if (v.assumed() && !vr.assumed) {
    vr.assumed = true;
    vr.origin_reason = v.why >= 0 && m_.expr(v.why)->type == ir::Scalar::Bool // narrowed by an fx::assume
                           ? resting_on(v.why)
                           : "its entry range is an annotation the kernels could not be shown to keep";
  }
  if (tr_)
    tr_->note(vr, v);
  return v;
}

void Interp::store(int64_t cell, AVal v, const ir::Stmt *at, bool weak) {
  const int key = cell_key_[cell];
  ValueRange &vr = res_.values[key];
  const ir::SrcLoc loc = at ? at->loc : vr.decl_loc;
  if (tr_ && vr.scalar == ir::Scalar::Real) // rescaled to the cell's price on the store
    tr_->store(v, key);
  if (vr.annot && vr.annot->has_range) {
    const Interval ann(vr.annot->lo, vr.annot->hi);
    Interval r = v.range();
    if (!ann.contains(r)) {
      bool proven = false;
      int assumed_by = -1;
      if (prover_ && opt_.use_z3 && v.sym >= 0 && r.bounded())
        proven = prove_within(v.sym, ann.lo, ann.hi, at ? at->id : -1, assumed_by);
      if (proven) {
        v.iv = meet(r, ann);
        if (assumed_by >= 0) { // proven from an fx::assume that is itself assumed
          v.set_assumed(true);
          v.why = assumed_by;
        }
      } else {
        ps_.unproven.insert(key);
        auto &viol = ps_.violations[{at ? at->id : -1, key}];
        viol.loc = loc;
        viol.value = viol.set ? hull(viol.value, r) : r;
        viol.set = true;
        const Interval clamped = meet(r, ann);
        AVal c = make(clamped, true);
        if (tr_)
          tr_->clamped(c, v, clamped);
        v = c;
        if (!vr.assumed) {
          vr.assumed = true;
          vr.origin_reason = "its annotation could not be proven (line " +
                             std::to_string(loc.line) + "): the range is assumed";
        }
      }
    }
  }
  v.entry = false;
  if (weak)
    v = join(mem_[cell], v);
  mem_[cell] = v;
  if (cell < static_cast<int64_t>(stored_.size()))
    stored_[cell] = true;
  const Interval r = v.range();
  vr.range = vr.seen ? hull(vr.range, r) : r;
  vr.seen = true;
  vr.written = true;
  if (v.assumed() && !vr.assumed) {
    vr.assumed = true;
    vr.origin_reason = v.why >= 0 ? resting_on(v.why) : "computed from assumed ranges";
  }
  if (tr_)
    tr_->note(vr, v);
  auto sh = ps_.store_hull.find(key);
  if (sh == ps_.store_hull.end())
    ps_.store_hull[key] = r;
  else
    sh->second = hull(sh->second, r);
  if (at) {
    res_.store_locs[at->id] = at->loc;
    auto sk = std::make_pair(at->id, key);
    auto it = res_.stores.find(sk);
    if (it == res_.stores.end())
      res_.stores[sk] = r;
    else
      it->second = hull(it->second, r);
  }
}

AVal Interp::join(const AVal &a, const AVal &b) {
  if (a.vid == b.vid && a.init == b.init) {
    AVal u = a.err >= b.err ? a : b;
    u.entry = a.entry || b.entry;
    return u;
  }
  if (!a.init || !b.init) {
    AVal u = a.init ? b : a;
    u.entry = a.entry || b.entry;
    return u;
  }
  AVal j = make(hull(a.range(), b.range()), false);
  j.entry = a.entry || b.entry;
  j.why = a.why >= 0 ? a.why : b.why;
  j.assumed_lo = a.assumed_lo || b.assumed_lo;
  j.assumed_hi = a.assumed_hi || b.assumed_hi;
  if (tr_)
    tr_->join(j, a, b);
  return j;
}

void Interp::join_into(std::vector<AVal> &into, const std::vector<AVal> &other) {
  const size_t n = std::min(into.size(), other.size());
  for (size_t i = 0; i < n; ++i)
    if (into[i].vid != other[i].vid || into[i].init != other[i].init || into[i].entry != other[i].entry)
      into[i] = join(into[i], other[i]);
}


void Interp::exec(const std::vector<const ir::Stmt *> &body, Frame &f) {
  for (size_t i = 0; i < body.size(); ++i) {
    if (f.dead || abort_)
      return;
    exec(body[i], f);
    if (i + 1 < body.size() && !f.dead && !abort_ && split_on_int(body, i, f))
      return;
  }
}

void Interp::exec(const ir::Stmt *s, Frame &f) {
  switch (s->kind) {
  case ir::Stmt::Assign: {
    AVal v = eval(s->value, f);
    std::vector<int64_t> cells = resolve(s->lhs, f, s->loc);
    for (int64_t c : cells)
      store(c, v, s, cells.size() > 1);
    return;
  }
  case ir::Stmt::Copy: {
    std::vector<int64_t> dst = resolve(s->lhs, f, s->loc), src = resolve(s->src, f, s->loc);
    if (dst.size() > 1 || src.size() > 1)
      fatal(s->loc, "a copy of a whole struct or array whose index can name several places: a copy names one "
                    "(index it by a constant, or branch on the index)");
    if (dst.size() != 1 || src.size() != 1) {
      abort_ = true;
      return;
    }
    for (int64_t i = 0; i < s->lhs.type->cells(); ++i) {
      if (!mem_[src[0] + i].init) {
        mem_[dst[0] + i] = mem_[src[0] + i];
        continue;
      }
      store(dst[0] + i, load(src[0] + i, nullptr), s, false);
    }
    return;
  }
  case ir::Stmt::Decl: {
    const int64_t base = f.base.at(s->var->id);
    for (int64_t i = 0; i < s->var->type->cells(); ++i) {
      mem_[base + i].init = false;
      mem_[base + i].vid = next_vid_++;
    }
    if (s->value)
      store(base, eval(s->value, f), s, false);
    return;
  }
  case ir::Stmt::For: {
    const int64_t cell = f.base.at(s->var->id);
    for (int64_t i = s->from; s->step > 0 ? i < s->to : i > s->to; i += s->step) {
      AVal iv;
      iv.iv = Interval::point(static_cast<double>(i));
      iv.vid = next_vid_++;
      mem_[cell] = iv;
      exec(s->body, f);
      if (f.dead || abort_)
        return;
      if (ops > kMaxOps) {
        fatal(s->loc, "this loop unrolls beyond " + std::to_string(kMaxOps) +
                          " operations of analysis (fxscale unrolls every loop; " +
                          std::to_string((s->to - s->from) / s->step) + " trips here); "
                          "loops this long are outside the subset fxscale supports");
        return;
      }
    }
    return;
  }
  case ir::Stmt::If: return exec_if(s, f);
  case ir::Stmt::Return: {
    if (s->value) {
      AVal v = eval(s->value, f);
      f.ret = f.ret ? join(*f.ret, v) : v;
    }
    if (f.exit_mem)
      join_into(*f.exit_mem, mem_);
    else
      f.exit_mem = mem_;
    f.dead = true;
    ++f.returns;
    return;
  }
  case ir::Stmt::CallStmt: eval(s->value, f); return; // eval records the call node
  case ir::Stmt::Block: exec(s->body, f); return;
  case ir::Stmt::Relate: relate(s, f); return;
  }
}

void Interp::exec_if(const ir::Stmt *s, Frame &f) {
  const AVal cv = eval(s->cond, f);
  const Interval c = cv.range();
  const size_t facts_before = facts_.size();
  if (tr_ && cv.flip)
    return exec_flip(s, f, facts_before);
  if (c.lo > 0 || c.hi < 0)
    return exec(s->body, f);
  if (c.lo == 0 && c.hi == 0)
    return exec(s->other, f);
  std::vector<AVal> before = mem_;
  refine(s->cond, true, f);
  exec(s->body, f);
  facts_.resize(facts_before);
  const bool dead_then = f.dead;
  std::vector<AVal> after_then = std::move(mem_);
  mem_ = std::move(before);
  f.dead = false;
  refine(s->cond, false, f);
  exec(s->other, f);
  facts_.resize(facts_before);
  const bool dead_else = f.dead;
  if (dead_then && dead_else) {
    f.dead = true;
  } else if (dead_else) {
    f.dead = false;
    mem_ = std::move(after_then);
  } else if (!dead_then) {
    join_into(mem_, after_then);
  }
}

// Refine the cell a comparison reads: in the arm where `x OP y` holds, x is bounded by y's
// range (for integers, strictly). Only a load of a single cell is refined.
void Interp::refine(const ir::Expr *cond, bool truth, Frame &f, bool relax, Touched *touched) {
  if (cond->op == ir::Op::Not)
    return refine(cond->args[0], !truth, f, relax, touched);
  if ((cond->op == ir::Op::And && truth) || (cond->op == ir::Op::Or && !truth)) {
    refine(cond->args[0], truth, f, relax, touched);
    refine(cond->args[1], truth, f, relax, touched);
    return;
  }
  ir::Op op = cond->op;
  if (op != ir::Op::Lt && op != ir::Op::Le && op != ir::Op::Gt && op != ir::Op::Ge)
    return;
  if (!truth)
    op = op == ir::Op::Lt ? ir::Op::Ge : op == ir::Op::Le ? ir::Op::Gt : op == ir::Op::Gt ? ir::Op::Le : ir::Op::Lt;
  for (int side = 0; side < 2; ++side) {
    const ir::Expr *x = cond->args[side], *y = cond->args[1 - side];
    // fabs(x) below a bound: x between its negation and it (fabs(e) < 0.001)
    const bool absolute = x->op == ir::Op::Fabs && x->args[0]->op == ir::Op::Load;
    if (absolute)
      x = x->args[0];
    if (x->op != ir::Op::Load || y->op == ir::Op::Call)
      continue;
    std::vector<int64_t> cells = resolve(x->place, f, x->loc);
    if (cells.size() != 1 || !mem_[cells[0]].init)
      continue;
    const ir::Op o = side == 1 ? mirrored(op) : op;
    const AVal yv = eval(y, f); // before v: eval may grow mem_
    // relaxed: the fixed-point code decides the comparison on values within the operands'
    // error bounds of the exact ones, so its arm holds exact values that far past the bound
    const double slack = relax ? mem_[cells[0]].err + yv.err : 0.0;
    if (!(slack < INFINITY))
      continue;
    Interval b = bound_of(o, slack > 0 ? widen(yv.range(), slack) : yv.range(), x->type);
    if (absolute) { // only an upper bound of |x| bounds x (|x| > y holds on two intervals)
      if (b.lo > -INFINITY || !(b.hi >= 0) || !(b.hi < INFINITY))
        continue;
      b = Interval(-b.hi, b.hi);
    }
    AVal &v = mem_[cells[0]];
    v.iv = meet(v.range(), b);
    if (relax && v.has_fx) // its fixed-point values: within its error bound of the exact ones
      v.fx = meet(v.fx, widen(v.iv, v.err));
    v.vid = next_vid_++;
    if (touched)
      touched->push_back({cells[0], v.vid});
  }
}

std::optional<AVal> Interp::call(const ir::Expr *e, Frame &f) {
  const ir::Function *fn = e->callee;
  if (!fn->defined) { // the frontend refuses calls without a definition: never silently
    fatal(e->loc, "a call of '" + fn->name + "', which has no definition in the analysed files");
    return std::nullopt;
  }
  for (const ir::Function *g : stack_)
    if (g == fn) {
      if (ps_.emit && reported_.insert({-4, e->id}).second)
        diags_.add(FindingId::Unsupported, e->loc,
                   "recursive call of '" + fn->name + "' is outside the subset fxscale supports");
      abort_ = true;
      return std::nullopt;
    }
  if (stack_.size() >= kMaxCallDepth) {
    fatal(e->loc, "calls nested deeper than " + std::to_string(kMaxCallDepth) + " levels (here '" + fn->name +
                      "') are outside the subset fxscale supports");
    return std::nullopt;
  }
  Frame callee;
  callee.fn = fn;
  std::vector<AVal> args;
  std::vector<int64_t> ref_bases;
  size_t ai = 0, ri = 0;
  for (const ir::Var *p : fn->params) {
    if (p->is_ref) {
      const ir::Place &place = e->ref_args[ri++];
      std::vector<int64_t> b = resolve(place, f, e->loc);
      const ir::Expr *last_index = place.path.empty() ? nullptr : place.path.back().index;
      if (b.size() > 1) // (none: resolve has said why)
        fatal(last_index ? last_index->loc : e->loc,
              "the reference parameter '" + p->name + "' of '" + fn->name + "' is bound to a place whose index can name " +
                  std::to_string(b.size()) + " places: a reference binds one (pass an element chosen by a "
                  "constant index, or branch on the index and call once per row)");
      if (b.size() != 1) {
        abort_ = true;
        return std::nullopt;
      }
      ref_bases.push_back(b[0]);
    } else {
      args.push_back(eval(e->args[ai++], f));
    }
  }
  const size_t arena = mem_.size();
  ai = ri = 0;
  for (const ir::Var *p : fn->params) {
    if (p->is_ref) {
      callee.base[p->id] = ref_bases[ri++];
    } else {
      const int64_t b = alloc(p);
      callee.base[p->id] = b;
      store(b, args[ai++], nullptr, false);
    }
  }
  std::vector<const ir::Var *> locals;
  ir::collect_locals(fn->body, locals);
  for (const ir::Var *v : locals)
    callee.base[v->id] = alloc(v);
  stack_.push_back(fn);
  exec(fn->body, callee);
  stack_.pop_back();
  if (fn->ret && !callee.dead && !abort_) {
    fatal(fn->loc, "'" + fn->name + "' can reach the end of its body without returning a value (undefined in C++)");
    return std::nullopt;
  }
  if (callee.exit_mem) {
    if (!callee.dead)
      join_into(*callee.exit_mem, mem_);
    mem_ = std::move(*callee.exit_mem);
  }
  end_flips(callee, mem_);
  mem_.resize(arena);
  cell_key_.resize(arena);
  if (!fn->ret)
    return std::nullopt;
  return returned(fn, callee.ret ? *callee.ret : make(Interval::top(), true));
}

// A function's result is a value of its own, `function::return`, checked against the
// function's FX_RANGE like a store.
AVal Interp::returned(const ir::Function *fn, AVal r) {
  const int key = value_key(m_.values().result(fn));
  mem_.push_back(r);
  cell_key_.push_back(key);
  store(static_cast<int64_t>(mem_.size()) - 1, r, nullptr, false);
  r = mem_.back();
  mem_.pop_back();
  cell_key_.pop_back();
  return r;
}

void Interp::fatal(ir::SrcLoc loc, const std::string &msg) {
  if (!ps_.fatal) {
    ps_.fatal = true;
    ps_.fatal_loc = loc;
    ps_.fatal_msg = msg;
  }
  abort_ = true;
}

void Interp::run_kernel(const ir::Function *k) {
  mem_.clear();
  cell_key_.clear();
  global_base_.clear();
  abort_ = false;
  Frame f;
  f.fn = k;
  // Constant tables first, below every frame, so that returning from a call (which
  // truncates the arena to its entry size) never frees them.
  for (const ir::Var *g : m_.globals) {
    ir::Place p;
    p.root = g;
    p.type = g->type;
    resolve(p, f, g->loc);
  }
  std::vector<std::pair<const ir::Var *, int64_t>> params;
  for (const ir::Var *p : k->params) {
    const int64_t b = alloc(p);
    f.base[p->id] = b;
    init_entry(p, b, !p->is_ref || p->is_const);
    params.push_back({p, b});
  }
  stored_.assign(mem_.size(), false);
  read_entry_.assign(mem_.size(), false);
  state_cell_.assign(mem_.size(), {nullptr, -1});
  // (a const reference reads the state too: it never initialises it, but what it reads with
  // the host's value counts, block 4.2's const VsState &s)
  for (auto &[p, b] : params)
    if (p->is_ref)
      for (int64_t i = 0; i < p->type->cells(); ++i) {
        state_cell_[b + i] = {p->type, i};
        mem_[b + i].entry = true;
        ps_.key_cells[cell_key_[b + i]].insert(state_cell_[b + i]);
      }
  std::vector<const ir::Var *> locals;
  ir::collect_locals(k->body, locals);
  for (const ir::Var *v : locals)
    f.base[v->id] = alloc(v);
  stack_.push_back(k);
  exec(k->body, f);
  stack_.pop_back();
  // What the call leaves in its state: a cell a path does not write keeps its entry value
  // (an early return, a branch that skips the store), and that is a value the cell holds
  // too. Recorded here and hulled into the cell's range at the end of the pass, where
  // every kernel's loads and stores are known (PassState::exit_vals).
  if (!abort_) {
    if (f.exit_mem && !f.dead) // the end of the body joins the returns
      join_into(*f.exit_mem, mem_);
    end_flips(f, f.exit_mem ? *f.exit_mem : mem_);
    const std::vector<AVal> &exit = f.exit_mem ? *f.exit_mem : mem_;
    for (size_t c = 0; c < state_cell_.size() && c < exit.size(); ++c) {
      if (!state_cell_[c].first)
        continue;
      if (read_entry_[c])
        ps_.read_entry.insert(state_cell_[c]);
      else if (!exit[c].entry)
        ps_.initialised.insert(state_cell_[c]);
    }
    for (auto &[p, b] : params) {
      if (!p->is_ref || p->is_const)
        continue;
      for (int64_t i = 0; i < p->type->cells(); ++i) {
        const AVal &v = exit[b + i];
        if (v.init)
          ps_.exit_vals[cell_key_[b + i]].push_back({v.range(), v.fixed(), v.err, v.assumed(), v.taylor});
      }
    }
  }
  if (k->ret && !f.dead && !abort_)
    fatal(k->loc, "'" + k->name + "' can reach the end of its body without returning a value (undefined in C++)");
  if (k->ret && f.ret && !abort_)
    returned(k, *f.ret);
  // Which parameters bring values from outside (PassState::input_keys): a struct read but
  // not written by a kernel that writes another object of the same type, as another
  // parameter, a field of one, or a local (f(const Vec3 &in, Vec3 &out), or
  // g(State &s, const Params &dx) writing s.params): the two are different objects, and `in`
  // comes from the caller. A struct a kernel only reads, where no other object of its type
  // is written, is the state the kernels share (the analysis' stated assumption: state
  // changes only through them).
  std::vector<bool> written(params.size(), false);
  for (size_t j = 0; j < params.size(); ++j) {
    const int64_t n = params[j].first->type->cells(), b = params[j].second;
    for (int64_t i = 0; i < n && !written[j]; ++i)
      written[j] = b + i < static_cast<int64_t>(stored_.size()) && stored_[b + i];
  }
  std::set<int> written_keys; // the (type, field) keys of every cell this call stored
  for (size_t c = 0; c < stored_.size() && c < cell_key_.size(); ++c)
    if (stored_[c])
      written_keys.insert(cell_key_[c]);
  for (size_t j = 0; j < params.size(); ++j) {
    const ir::Var *p = params[j].first;
    // A by-value parameter is the caller's value on every call, whatever the kernel stores
    // into its copy (x = fmin(x, 1) must not narrow x's FX_RANGE to [-inf, 1]).
    if (!p->is_ref) {
      for (int64_t i = 0; i < p->type->cells(); ++i)
        if (params[j].second + i < static_cast<int64_t>(cell_key_.size()))
          ps_.input_keys.insert(cell_key_[params[j].second + i]);
      continue;
    }
    if (written[j] || p->type->kind != ir::Type::StructT)
      continue;
    // Only the cells whose (type, field) this call also wrote elsewhere: a nested struct of
    // that type (block 4.3's state holds the estimates it adds dx to) is such an input; the
    // parameter's other fields stay the shared state.
    for (int64_t i = 0; i < p->type->cells(); ++i) {
      const int key = cell_key_[params[j].second + i];
      if (written_keys.count(key))
        ps_.input_keys.insert(key);
    }
  }
}

void hull_exit_values(PassState &ps, Result &res, bool priced) {
  for (auto &[key, vals] : ps.exit_vals) {
    ValueRange &vr = res.values[key];
    if (!vr.seen) // a cell no kernel reads or writes stays out of the reports
      continue;
    for (const PassState::ExitVal &v : vals) {
      vr.range = hull(vr.range, v.range);
      if (v.assumed && !vr.assumed) {
        vr.assumed = true;
        vr.origin_reason = "its entry range is an annotation the kernels could not be shown to keep";
      }
      if (priced) {
        if (v.err >= vr.err)
          vr.taylor = v.taylor;
        vr.err = std::max(vr.err, v.err);
        if (vr.scalar == ir::Scalar::Real) {
          vr.fixed = vr.has_fixed ? hull(vr.fixed, v.fixed) : v.fixed;
          vr.has_fixed = true;
        }
      }
    }
  }
  ps.exit_vals.clear();
}

} // namespace fx::ranges
