// Exec.cpp: the reference interpreter (see Exec.h).
#include "exec/Exec.h"
#include "ir/Values.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fx::exec {


namespace {
bool is_pow2(double p) {
  int e = 0;
  return p > 0 && std::frexp(p, &e) == 0.5;
}
int log2i(double p) {
  int e = 0;
  std::frexp(p, &e);
  return e - 1;
}
} // namespace

// The path of a cell below an object of type t: "xhat.alpha[2]".
std::string cell_path(const ir::Type *t, int64_t cell) {
  std::string out;
  while (t->kind != ir::Type::ScalarT) {
    if (t->kind == ir::Type::ArrayT) {
      const int64_t per = t->elem->cells();
      out += "[" + std::to_string(cell / per) + "]";
      cell %= per;
      t = t->elem;
      continue;
    }
    const ir::Field *f = &t->st->fields.back();
    for (const ir::Field &fd : t->st->fields)
      if (cell >= fd.offset && cell < fd.offset + fd.type->cells()) {
        f = &fd;
        break;
      }
    out += (out.empty() ? "" : ".") + f->name;
    cell -= f->offset;
    t = f->type;
  }
  return out;
}

Machine::Machine(const ir::Module &m, const ranges::Result &keys, Mode mode,
                 const scale::Pricing *pricing, int word_bits)
    : m_(m), keys_(keys), mode_(mode), pricing_(pricing), word_bits_(word_bits) {
  if (mode == Mode::Fixed && !pricing)
    throw std::invalid_argument("fixed mode needs prices");
  obs_.resize(keys.values.size());
  // Constant tables first, below every frame (a call's return truncates the arena).
  Frame none;
  for (const ir::Var *g : m_.globals) {
    ir::Place p;
    p.root = g;
    p.type = g->type;
    cell_of(p, none);
  }
}

const Machine::Layout &Machine::layout(const ir::Var *v) {
  auto it = layouts_.find(v);
  if (it != layouts_.end())
    return it->second;
  Layout l;
  for (int64_t i = 0; i < v->type->cells(); ++i) {
    const int value = m_.values().cell(v, i);
    const int key = keys_.key(value);
    const ir::Scalar scalar = value >= 0 ? m_.values().info(value).scalar : ir::describe_cell(v, i).scalar;
    double price = 1.0;
    if (mode_ == Mode::Fixed && scalar == ir::Scalar::Real && key >= 0 && pricing_->key_price[key] > 0)
      price = pricing_->key_price[key];
    l.key.push_back(key);
    l.price.push_back(price);
    l.scalar.push_back(scalar);
  }
  return layouts_.emplace(v, std::move(l)).first->second;
}

int64_t Machine::alloc_type(const ir::Type *t, const std::string &, const ir::Var *as) {
  const int64_t base = static_cast<int64_t>(mem_.size());
  const Layout &l = layout(as);
  mem_.resize(mem_.size() + t->cells());
  cell_key_.insert(cell_key_.end(), l.key.begin(), l.key.end());
  cell_price_.insert(cell_price_.end(), l.price.begin(), l.price.end());
  cell_scalar_.insert(cell_scalar_.end(), l.scalar.begin(), l.scalar.end());
  return base;
}

int64_t Machine::alloc(const ir::Var *v) { return alloc_type(v->type, v->name, v); }

int Machine::object(const std::string &struct_name) {
  for (auto &st : m_.structs)
    if (st->name == struct_name) {
      auto var = std::make_unique<ir::Var>();
      var->name = struct_name;
      var->type = const_cast<ir::Module &>(m_).struct_type(st.get());
      var->kind = ir::Var::Param;
      Obj o;
      o.st = st.get();
      o.base = alloc(var.get());
      for (int64_t i = 0; i < var->type->cells(); ++i)
        o.cells[cell_path(var->type, i)] = o.base + i;
      object_vars_.push_back(std::move(var));
      objects_.push_back(o);
      return static_cast<int>(objects_.size()) - 1;
    }
  throw std::invalid_argument("no struct '" + struct_name + "'");
}

int Machine::object(const ir::Var *param) {
  if (param->type->kind == ir::Type::StructT)
    return object(param->type->st->name);
  Obj o;
  o.st = nullptr;
  o.base = alloc(param); // the parameter's own cells: their keys and prices
  for (int64_t i = 0; i < param->type->cells(); ++i)
    o.cells[cell_path(param->type, i)] = o.base + i;
  objects_.push_back(o);
  return static_cast<int>(objects_.size()) - 1;
}

long long Machine::to_raw(long double x, double price) const {
  return static_cast<long long>(std::llround(x / price));
}

void Machine::set(int obj, const std::string &path, double value) { set_cell(cell_of_path(obj, path), value); }

void Machine::set_cell(int64_t c, double value) {
  if (mode_ != Mode::Fixed)
    mem_[c].f = value;
  else
    mem_[c].raw = to_raw(value, cell_price_[c]);
}

double Machine::get(int obj, const std::string &path) const { return static_cast<double>(get_long(obj, path)); }
long double Machine::get_long(int obj, const std::string &path) const {
  const int64_t c = objects_.at(obj).cells.at(path);
  return mode_ != Mode::Fixed ? mem_[c].f : static_cast<long double>(mem_[c].raw) * cell_price_[c];
}

// Round a quotient num / den (den != 0) to an integer under the target's rounding:
// nearest (halves away from zero) or truncation (floor, as an arithmetic shift would).
long long Machine::div_round(__int128 num, __int128 den) const {
  if (den < 0) {
    num = -num;
    den = -den;
  }
  __int128 q = num / den, r = num % den; // C: q truncated toward zero
  if (r != 0 && num < 0)
    q -= 1, r += den; // floor
  if (pricing_ && pricing_->rounding == scale::Rounding::Nearest && (2 * r > den || (2 * r == den && q >= 0)))
    q += 1; // ties away from zero, as fx_runtime.h
  return static_cast<long long>(q);
}

long long Machine::rescale(long long raw, double from, double to) const {
  if (from == to)
    return raw;
  if (is_pow2(from) && is_pow2(to)) {
    const int s = log2i(to) - log2i(from); // raw * 2^-s
    if (s <= 0)
      return static_cast<long long>(static_cast<__int128>(raw) << -s);
    return div_round(raw, static_cast<__int128>(1) << s);
  }
  // A non-power-of-two ratio: multiply by the constant from / to, rounded once.
  const long double x = static_cast<long double>(raw) * from / to;
  if (pricing_->rounding == scale::Rounding::Nearest)
    return static_cast<long long>(std::llround(x));
  return static_cast<long long>(std::floor(x));
}

double Machine::eprice(const ir::Expr *e) const {
  if (e->type != ir::Scalar::Real)
    return 1.0;
  const double p = pricing_->expr_price[e->id];
  return p > 0 ? p : 1.0;
}

int Machine::ebits(const ir::Expr *e) const {
  const auto &b = pricing_->expr_bits;
  return static_cast<size_t>(e->id) < b.size() && b[e->id] > 0 ? b[e->id] + 1 : word_bits_;
}

void Machine::check_word(long long raw, int bits) {
  const long long lim = (1LL << (bits - 1)) - 1;
  if (raw > lim || raw < -lim - 1)
    ++overflows_;
}

int64_t Machine::cell_of(const ir::Place &p, Frame &f) {
  int64_t base;
  if (p.root->kind == ir::Var::Global) {
    auto it = global_base_.find(p.root->id);
    if (it == global_base_.end()) {
      base = alloc(p.root);
      for (size_t i = 0; i < p.root->init.size(); ++i) {
        if (mode_ != Mode::Fixed)
          mem_[base + i].f = p.root->init[i];
        else
          mem_[base + i].raw = to_raw(p.root->init[i], cell_price_[base + i]);
      }
      global_base_[p.root->id] = base;
    } else {
      base = it->second;
    }
  } else {
    base = f.base(p.root->id);
  }
  const ir::Type *t = p.root->type;
  for (const ir::PathStep &st : p.path) {
    if (st.field >= 0) {
      base += t->st->fields[st.field].offset;
      t = t->st->fields[st.field].type;
    } else {
      const V iv = eval(st.index, f);
      const long long i = mode_ != Mode::Fixed ? int_of(iv.f) : iv.raw;
      if (i < 0 || i >= t->length)
        throw std::out_of_range("array index out of bounds");
      base += i * t->elem->cells();
      t = t->elem;
    }
  }
  return base;
}

Machine::V Machine::load(int64_t cell, const ir::Expr *at) {
  V v = mem_[cell];
  const int key = cell_key_[cell];
  if (key >= 0 && cell_scalar_[cell] == ir::Scalar::Real)
    obs_[key].add(mode_ != Mode::Fixed ? static_cast<double>(v.f) : v.raw * cell_price_[cell]);
  if (mode_ == Mode::Fixed && at && at->type == ir::Scalar::Real)
    v.raw = rescale(v.raw, cell_price_[cell], eprice(at));
  return v;
}

void Machine::store(int64_t cell, V v, double from_price) {
  if (mode_ == Mode::Fixed) {
    v.raw = cell_scalar_[cell] == ir::Scalar::Real ? rescale(v.raw, from_price, cell_price_[cell]) : v.raw;
    const int key = cell_key_[cell];
    check_word(v.raw, key >= 0 && static_cast<size_t>(key) < pricing_->key_bits.size() && pricing_->key_bits[key] > 0
                          ? pricing_->key_bits[key] + 1
                          : word_bits_);
  }
  mem_[cell] = v;
  const int key = cell_key_[cell];
  if (key < 0)
    return;
  const double x = mode_ != Mode::Fixed ? static_cast<double>(v.f) : v.raw * cell_price_[cell];
  Observed &o = obs_[key];
  o.add(x);
  const ir::Annot *a = keys_.values[key].annot;
  if (a && a->has_range && (x < a->lo || x > a->hi))
    ++o.outside_annotation;
}


const Machine::FrameLayout &Machine::frame_layout(const ir::Function *fn) {
  auto it = frame_layouts_.find(fn);
  if (it != frame_layouts_.end())
    return it->second;
  FrameLayout l;
  ir::collect_locals(fn->body, l.locals);
  int lo = 0, hi = -1;
  bool any = false;
  auto span = [&](const ir::Var *v) {
    lo = any ? std::min(lo, v->id) : v->id;
    hi = any ? std::max(hi, v->id) : v->id;
    any = true;
  };
  for (const ir::Var *p : fn->params)
    span(p);
  for (const ir::Var *v : l.locals)
    span(v);
  l.lo = lo;
  l.n = any ? hi - lo + 1 : 0;
  return frame_layouts_.emplace(fn, std::move(l)).first->second;
}

Machine::V Machine::run(const ir::Function *fn, std::vector<int64_t> ref_bases, std::vector<V> args,
                        std::vector<double> arg_prices) {
  if (!fn->defined)
    throw std::runtime_error("call of undefined function '" + fn->name + "'");
  if (++depth_ > 64)
    throw std::runtime_error("call depth exceeded");
  const size_t arena = mem_.size();
  const FrameLayout &lay = frame_layout(fn);
  Frame f;
  f.lo = lay.lo;
  f.slot.assign(static_cast<size_t>(lay.n), -1);
  size_t ri = 0, ai = 0;
  for (const ir::Var *p : fn->params) {
    if (p->is_ref) {
      f.bind(p->id, ref_bases.at(ri++));
    } else {
      const int64_t b = alloc(p);
      f.bind(p->id, b);
      store(b, args.at(ai), arg_prices.at(ai));
      ++ai;
    }
  }
  for (const ir::Var *v : lay.locals)
    f.bind(v->id, alloc(v));
  exec(fn->body, f);
  V r = f.ret;
  last_ret_price_ = f.ret_price;
  if (fn->ret && fn->ret->scalar == ir::Scalar::Real) {
    // Observe the result as `function::return`, at that key's price in fixed mode.
    const int key = keys_.key(m_.values().result(fn));
    if (key >= 0) {
      if (mode_ == Mode::Fixed && pricing_->key_price[key] > 0) {
        r.raw = rescale(r.raw, f.ret_price, pricing_->key_price[key]);
        last_ret_price_ = pricing_->key_price[key];
      }
      obs_[key].add(mode_ != Mode::Fixed ? static_cast<double>(r.f) : r.raw * last_ret_price_);
    }
  }
  mem_.resize(arena);
  cell_key_.resize(arena);
  cell_price_.resize(arena);
  cell_scalar_.resize(arena);
  --depth_;
  return r;
}

llvm::Expected<double> Machine::call(const std::string &function, const std::vector<int> &objects,
                                     const std::vector<double> &scalars) {
  // the interpreter unwinds from deep inside a run by exceptions; they end here
  try {
    return call_or_throw(function, objects, scalars);
  } catch (const std::exception &e) {
    return llvm::createStringError(llvm::inconvertibleErrorCode(), "%s", e.what());
  }
}

double Machine::call_or_throw(const std::string &function, const std::vector<int> &objects,
                              const std::vector<double> &scalars) {
  const ir::Function *fn = nullptr;
  for (auto &g : m_.functions)
    if (g->name == function && g->defined)
      fn = g.get();
  if (!fn)
    throw std::invalid_argument("no function '" + function + "'");
  std::vector<int64_t> refs;
  for (int o : objects)
    refs.push_back(objects_.at(o).base);
  std::vector<V> args;
  std::vector<double> prices;
  size_t si = 0;
  for (const ir::Var *p : fn->params) {
    if (p->is_ref)
      continue;
    const double s = scalars.at(si++);
    // A value argument arrives quantised to its parameter's own price (the input's).
    const double price = layout(p).price[0];
    V v;
    v.f = s;
    v.raw = mode_ == Mode::Fixed ? (p->type->scalar == ir::Scalar::Real ? to_raw(s, price)
                                                                          : static_cast<long long>(s))
                                 : 0;
    args.push_back(v);
    prices.push_back(price);
  }
  const V r = run(fn, refs, args, prices);
  last_result_ = 0;
  if (!fn->ret)
    return 0;
  last_result_ = mode_ != Mode::Fixed ? r.f : static_cast<long double>(r.raw) * last_ret_price_;
  if (mode_ != Mode::Fixed)
    return static_cast<double>(r.f);
  if (fn->ret->scalar != ir::Scalar::Real)
    return static_cast<double>(r.raw);
  return r.raw * last_ret_price_;
}

} // namespace fx::exec
