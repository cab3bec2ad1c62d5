// Verify.cpp: see Verify.h.
#include "verify/Verify.h"
#include "ir/Values.h"

#include "cost/Cost.h"
#include "emit/Sites.h"
#include "exec/Exec.h"
#include "verify/Build.h"
#include "verify/Inputs.h"

#include <llvm/Support/FileSystem.h>
#include <llvm/Support/Path.h>

#include <dlfcn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <cstring>
#include <set>
#include <sstream>

namespace fx::verify {

CellMap cells_of(const Analysed &a, const std::string &st_name) {
  CellMap c;
  for (auto &st : a.m->structs) {
    if (st->name != st_name)
      continue;
    const ir::Type *type = a.m->struct_type(st.get());
    for (int64_t i = 0; i < type->cells(); ++i) {
      const int value = a.m->values().in_struct(st.get(), i);
      const int key = a.r.key(value);
      const bool real = a.m->values().info(value).scalar == ir::Scalar::Real;
      c.key.push_back(key);
      c.real.push_back(real);
      c.price.push_back(key >= 0 && real && a.plan.keys[key].price > 0 ? a.plan.keys[key].price : 1.0);
      c.wide.push_back(key >= 0 && real && a.plan.keys[key].wide);
      c.path.push_back(exec::cell_path(type, i));
    }
  }
  return c;
}

CellMap cells_of(const Analysed &a, const ir::Var *param) {
  if (param->type->kind == ir::Type::StructT)
    return cells_of(a, param->type->st->name);
  const ir::Type *elem = param->type->innermost();
  CellMap c;
  for (int64_t i = 0; i < param->type->cells(); ++i) {
    const int key = a.r.key(a.m->values().cell(param, i));
    const bool real = ir::describe_cell(param, i).scalar == ir::Scalar::Real;
    c.key.push_back(key);
    c.real.push_back(real);
    c.price.push_back(key >= 0 && real && a.plan.keys[key].price > 0 ? a.plan.keys[key].price : 1.0);
    // as the emitted code declares it: a scalar's or an array's by the parameter's FX_WIDE
    // (its signature), a struct field's as the struct (cells_of above)
    c.wide.push_back(real && (elem->kind == ir::Type::StructT ? key >= 0 && a.plan.keys[key].wide : param->annot.wide));
    c.path.push_back(exec::cell_path(param->type, i));
  }
  return c;
}

// The range a cell's value is drawn from on entry: what the analysis started it from (the
// refined entry of state, else the annotation). A by-value parameter (`caller`) is the
// caller's value: always its annotation, whatever the analysis did with it (a refinement
// there would be the analysis' error, which the draw must not inherit).
bool entry_range(const Analysed &a, int key, double &lo, double &hi, bool caller) {
  if (key < 0)
    return false;
  const ranges::ValueRange &v = a.r.values[key];
  auto e = a.r.refined_entry.find(key);
  if (!caller && e != a.r.refined_entry.end()) {
    lo = e->second.lo;
    hi = e->second.hi;
    return true;
  }
  if (!v.annot || !v.annot->has_range)
    return false;
  lo = v.annot->lo;
  hi = v.annot->hi;
  return true;
}

std::string unsupported_params(const ir::Function &fn) {
  std::string why;
  for (const ir::Var *p : fn.params) {
    if (!p->is_ref && p->type->kind != ir::Type::ScalarT)
      why = "a parameter passed by value that is not a scalar ('" + p->name + "')";
  }
  return why;
}

bool Report::clean() const {
  for (const KernelReport &k : kernels)
    // Trials whose inputs break an fx::range are rejected (the assumption rules them out); a
    // kernel compared on under a tenth of its trials (all of them rejected included) was
    // hardly tested: its assumption is false on most of the inputs its annotations admit.
    if (k.above_bound || k.outside_range || k.overflows || k.assume_fixed || k.lowering_mismatch || k.ub ||
        k.ops_outside || k.unverifiable || k.thin())
      return false;
  return true;
}

namespace {


// An input of a trial: the real value the float original and the exact reference see
// (inside [lo, hi], anywhere: not on the price grid; trial 0: lo, trial 1: hi) and its raw
// integer for the fixed-point code, quantised by the target's rounding as a converter would.
struct Draw {
  double value = 0; // physical
  int64_t raw = 0;
};
// (a double word, FX_WIDE: saturated to +-(2^62 - 1), fx_runtime.h's FX_WIDE_MAX)
int64_t quantise(double x, double price, bool truncate, bool wide = false) {
  const double r = truncate ? std::floor(x / price) : std::round(x / price);
  if (wide) {
    const double lim = 4611686018427387904.0; // 2^62
    return r >= lim ? INT64_MAX / 2 : r <= -lim ? -(INT64_MAX / 2) : static_cast<int64_t>(r);
  }
  return static_cast<int32_t>(std::min(std::max(r, -2147483648.0), 2147483647.0));
}
Draw draw(std::mt19937_64 &g, long trial, double lo, double hi, double price, bool real, bool truncate,
          bool wide) {
  Draw d;
  double x;
  if (trial == 0)
    x = lo;
  else if (trial == 1)
    x = hi;
  else
    x = std::uniform_real_distribution<double>(lo, hi)(g);
  if (!real) {
    // integers: uniform over the integers of [lo, hi]
    const double l = std::ceil(lo), h = std::floor(hi);
    if (trial > 1 && h > l)
      x = std::floor(std::uniform_real_distribution<double>(l, h + 1)(g));
    x = std::min(std::max(std::round(x), l), h);
    d.raw = static_cast<int32_t>(x);
    d.value = x;
    return d;
  }
  d.value = std::min(std::max(x, lo), hi);
  d.raw = quantise(d.value, price, truncate, wide);
  return d;
}

struct Param {
  const ir::Var *var;
  CellMap cells;   // reference parameters
  int key = -1;    // value parameters
  double price = 1;
};

} // namespace

// The same calls in the UBSan build, in a child process: a trap (undefined behaviour in the
// emitted code or the runtime) kills only the child. True when one trapped.
bool replay_ubsan(const std::string &so, const std::string &kernel,
                  const std::vector<std::pair<std::vector<std::vector<uint64_t>>, std::vector<int64_t>>> &calls,
                  std::string &note) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    note = "cannot fork for the UBSan run";
    return true;
  }
  if (pid == 0) {
    void *h = ::dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h)
      ::_exit(3);
    using Entry = int64_t (*)(void *const *, const int64_t *);
    Entry e = reinterpret_cast<Entry>(::dlsym(h, ("fxv_" + kernel).c_str()));
    if (!e)
      ::_exit(3);
    for (const auto &c : calls) {
      auto raw = c.first;
      std::vector<void *> refs;
      for (auto &r : raw)
        refs.push_back(r.data());
      (void)e(refs.data(), c.second.data());
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) {
    note = "the UBSan build trapped (signal " + std::to_string(WTERMSIG(status)) + ")";
    return true;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    note = "the UBSan build could not be run";
    return true;
  }
  return false;
}

void judge(KernelReport &kr, const ranges::ValueRange &v, double price, const Sample &s) {
  if (!v.seen)
    return; // a cell no analysed kernel touches: nothing to compare
  const double diff = static_cast<double>(std::fabs(s.fixed - s.exact));
  ++kr.compared;
  if (diff > v.err)
    ++kr.above_bound;
  const double ratio = v.err > 0 ? diff / v.err : (diff > 0 ? INFINITY : 0);
  if (kr.worst_ratio_cell.empty() || ratio > kr.worst_ratio) {
    kr.worst_ratio = ratio;
    kr.worst_ratio_cell = v.name;
  }
  if (kr.worst_lsb_cell.empty() || diff / price > kr.worst_lsb) {
    kr.worst_lsb = diff / price;
    kr.worst_lsb_cell = v.name;
  }
  const double fd = static_cast<double>(std::fabs(s.fixed - s.flt));
  if (kr.worst_float_cell.empty() || fd > kr.worst_float_diff) {
    kr.worst_float_diff = fd;
    kr.worst_float_cell = v.name;
  }
  // The compiled original against fxscale's reading of it (the IR in double): the same
  // operations in the same order, so any difference beyond libm's last bits is a lowering
  // bug (a loop one trip short, a dropped term).
  const double ld = std::fabs(s.flt - s.interp), scale = std::max({std::fabs(s.flt), v.range.mag(), 1e-300});
  if (ld > s.original_rel * scale) {
    ++kr.lowering_mismatch;
    if (ld > kr.worst_lowering) {
      kr.worst_lowering = ld;
      kr.worst_lowering_cell = v.name;
    }
  }
  if (!v.assumed) { // proven ranges hold the real values; the fixed one stays in fixed_range
    const ranges::Interval fr = v.has_fixed ? hull(v.range, v.fixed) : v.range;
    const double slack = s.original_rel * std::max(v.range.mag(), 1e-300); // the float original's rounding
    const bool exact_out = s.exact < v.range.lo || s.exact > v.range.hi;
    const bool float_out = s.flt < v.range.lo - slack || s.flt > v.range.hi + slack;
    const bool fixed_out = s.fixed < fr.lo || s.fixed > fr.hi;
    if (exact_out || float_out || fixed_out) {
      if (!kr.outside_range) { // name the first one
        const double val = exact_out ? s.exact : float_out ? s.flt : s.fixed;
        kr.outside_note = "`" + v.name + "`, " + (exact_out ? "exact" : float_out ? "float" : "fixed") + " value " +
                          ir::shortest(val) + " outside " + (exact_out || float_out ? v.range : fr).str();
      }
      ++kr.outside_range;
    }
  }
}

namespace {

// The working directory: the one asked for, or a fresh one in the system's temporary
// directory ($TMPDIR, else /tmp), removed afterwards.
struct WorkDir {
  std::string path;
  bool temp = false;
  bool make(const std::string &asked, std::string &error) {
    path = asked;
    temp = path.empty();
    if (!temp)
      return true;
    llvm::SmallString<256> base;
    llvm::sys::path::system_temp_directory(/*ErasedOnReboot=*/true, base);
    std::string tmpl = std::string(base.str()) + "/fxscale-verify.XXXXXX";
    if (!::mkdtemp(tmpl.data())) {
      error = "cannot create a temporary directory in " + std::string(base.str());
      temp = false;
      return false;
    }
    path = tmpl;
    return true;
  }
  ~WorkDir() {
    if (temp)
      llvm::sys::fs::remove_directories(path);
  }
};

bool ends_with(const std::string &s, const std::string &tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// One kernel's trials: inputs drawn (or given) inside the annotations, the emitted code, the
// float original and the exact reference run on them, and every output judged.
class KernelRun {
public:
  KernelRun(const Analysed &a, const ir::Function *fn, const Loaded &built, const cost::Result &costs,
            const Options &opt, KernelReport &kr)
      : a_(a), fn_(fn), built_(built), costs_(costs), opt_(opt), kr_(kr),
        truncate_(a.pricing.rounding == scale::Rounding::Truncate), fl_(*a.m, a.r, exec::Mode::Float),
        ex_(*a.m, a.r, exec::Mode::Exact), g_(opt.seed) {}

  // The entry points and the parameters' cells; false with kr.skipped or error set.
  bool setup(std::string &error);
  // Every trial (rows: given inputs, else opt.trials drawn); false with error set.
  bool trials(const std::vector<std::map<int, double>> *rows, std::string &error);
  const std::vector<std::pair<std::vector<std::vector<uint64_t>>, std::vector<int64_t>>> &replay() const {
    return replay_;
  }

private:
  using Entry = int64_t (*)(void *const *, const int64_t *);
  using RefEntry = double (*)(double *const *, const double *);
  using DrawEntry = void (*)(double *const *, double *);
  // The inputs of trial t (a given row's values, the others drawn); false: the FX_DRAW
  // function moved them outside an annotation (the trial is rejected).
  bool inputs(long t, const std::map<int, double> *row);
  Draw pick(long t, const std::map<int, double> *row, int key, double lo, double hi, double price, bool real);
  bool wide(int key) const { return key >= 0 && a_.plan.keys[key].wide; }
  // the cells of the reference parameters into the emitted structs (by the layout the
  // compiler gave them, fxv_layout_S) and back
  void pack();
  void unpack();
  // Runs the trial on the inputs and judges its outputs; false with error set.
  bool call(std::string &error);
  void compare(int key, long double fixed, long double exact, double flt, double interp) {
    if (key < 0)
      return;
    const double price = a_.plan.keys[key].price > 0 ? a_.plan.keys[key].price : 1.0;
    judge(kr_, a_.r.values[key], price, Sample{fixed, exact, flt, interp, a_.m->single_precision ? 1e-4 : 1e-12});
  }

  const Analysed &a_;
  const ir::Function *fn_;
  const Loaded &built_;
  const cost::Result &costs_;
  const Options &opt_;
  KernelReport &kr_;
  const bool truncate_;
  exec::Machine fl_, ex_;
  std::mt19937_64 g_;
  Entry entry_ = nullptr;
  RefEntry ref_ = nullptr;
  DrawEntry draw_fn_ = nullptr;
  std::vector<Param> params_;
  std::vector<int> fobj_, eobj_;
  std::vector<std::vector<int64_t>> raw_; // the reference parameters' cells: raw words
  std::vector<std::vector<size_t>> layout_; // each one's struct: its size, then each cell's offset
  std::vector<std::vector<uint64_t>> obj_;  // and the struct itself, as the emitted code sees it
  std::vector<std::vector<double>> refv_; // and real values (the compiled original's)
  std::vector<int64_t> vals_;             // the value parameters: raw words
  std::vector<double> fscal_;             // and real values
  int ret_key_ = -1;
  // Every trial's raw inputs, replayed in the UBSan build afterwards.
  std::vector<std::pair<std::vector<std::vector<uint64_t>>, std::vector<int64_t>>> replay_;
};

bool KernelRun::setup(std::string &error) {
  entry_ = reinterpret_cast<Entry>(::dlsym(built_.fixed, ("fxv_" + fn_->name).c_str()));
  ref_ = built_.ref ? reinterpret_cast<RefEntry>(::dlsym(built_.ref, ("fxr_" + fn_->name).c_str())) : nullptr;
  const ir::DrawHook *hook = nullptr;
  for (const ir::DrawHook &h : a_.m->draws)
    if (h.kernel == fn_->name)
      hook = &h;
  draw_fn_ = hook && built_.ref ? reinterpret_cast<DrawEntry>(::dlsym(built_.ref, ("fxd_" + fn_->name).c_str())) : nullptr;
  if (hook && !draw_fn_) {
    error = "the FX_DRAW function of '" + fn_->name + "' (" + a_.m->loc_str(hook->loc) +
            ") is not in the compiled original that verify builds";
    return false;
  }
  if (hook)
    kr_.draw = hook->qual_name;
  if (!entry_) {
    kr_.skipped = "no entry in the built code";
    return false;
  }
  kr_.reference = ref_ ? "compiled" : "interpreter";
  for (const ir::Var *p : fn_->params) {
    Param q{p, {}, -1, 1.0};
    if (p->is_ref) {
      q.cells = cells_of(a_, p);
    } else {
      q.key = a_.r.key(a_.m->values().cell(p, 0));
      if (q.key >= 0 && p->type->scalar == ir::Scalar::Real && a_.plan.keys[q.key].price > 0)
        q.price = a_.plan.keys[q.key].price;
    }
    params_.push_back(std::move(q));
  }
  for (const Param &p : params_)
    if (p.var->is_ref) {
      fobj_.push_back(fl_.object(p.var));
      eobj_.push_back(ex_.object(p.var));
      raw_.emplace_back(p.cells.path.size(), 0);
      refv_.emplace_back(p.cells.path.size(), 0.0);
      const ir::Type *elem = p.var->type->innermost();
      // one element's size and its cells' offsets: a struct's as the compiler laid it out
      // (fxv_layout_S), a scalar's one word
      std::vector<size_t> el{p.var->annot.wide ? 8u : 4u, 0};
      if (elem->kind == ir::Type::StructT) {
        const std::string lay = "fxv_layout_" + elem->st->name;
        const size_t *l = static_cast<const size_t *>(::dlsym(built_.fixed, lay.c_str()));
        if (!l) {
          error = "the built code has no " + lay;
          return false;
        }
        el.assign(l, l + 1 + elem->cells());
      }
      // an array's elements one after another, as C lays them out
      const size_t n = p.cells.path.size() / (el.size() - 1);
      std::vector<size_t> l{el[0] * n};
      for (size_t j = 0; j < n; ++j)
        for (size_t i = 1; i < el.size(); ++i)
          l.push_back(j * el[0] + el[i]);
      layout_.push_back(l);
      obj_.emplace_back((l[0] + 7) / 8, 0); // 8-byte words: aligned for any field
    }
  ret_key_ = a_.r.key(a_.m->values().result(fn_));
  return true;
}

Draw KernelRun::pick(long t, const std::map<int, double> *row, int key, double lo, double hi, double price,
                     bool real) {
  const bool w = real && wide(key);
  if (row) {
    auto v = row->find(key);
    if (v != row->end()) {
      Draw d;
      d.value = real ? v->second : std::round(v->second);
      d.raw = real ? quantise(v->second, price, truncate_, w) : static_cast<int32_t>(d.value);
      return d;
    }
  }
  return draw(g_, row ? t + 2 : t, lo, hi, price, real, truncate_, w);
}

bool KernelRun::inputs(long t, const std::map<int, double> *row) {
  fscal_.clear();
  vals_.clear();
  size_t ri = 0;
  for (const Param &p : params_) {
    if (p.var->is_ref) {
      const CellMap &c = p.cells;
      for (size_t i = 0; i < c.path.size(); ++i) {
        double lo, hi;
        Draw d;
        if (entry_range(a_, c.key[i], lo, hi)) // else never read before written: any value, 0
          d = pick(t, row, c.key[i], lo, hi, c.price[i], c.real[i]);
        raw_[ri][i] = d.raw;
        refv_[ri][i] = d.value;
      }
      ++ri;
    } else {
      double lo = 0, hi = 0;
      const bool real = p.var->type->scalar == ir::Scalar::Real;
      const Draw d = entry_range(a_, p.key, lo, hi, true) ? pick(t, row, p.key, lo, hi, p.price, real) : Draw{};
      vals_.push_back(d.raw);
      fscal_.push_back(d.value);
    }
  }
  if (!draw_fn_ || row)
    return true;
  // The user's FX_DRAW function makes the draw physical; then quantised as any input, and a
  // trial it moved outside an annotation is rejected.
  std::vector<double *> drefs;
  for (auto &r : refv_)
    drefs.push_back(r.data());
  draw_fn_(drefs.data(), fscal_.data());
  bool inside = true;
  auto requantise = [&](int key, double &v, bool real, double price) {
    double lo, hi;
    if (entry_range(a_, key, lo, hi) && !(v >= lo && v <= hi))
      inside = false;
    if (!real)
      v = std::round(v);
    return real ? quantise(v, price, truncate_, wide(key))
                : static_cast<int64_t>(std::min(std::max(v, -2147483648.0), 2147483647.0));
  };
  ri = 0;
  size_t vi = 0;
  for (const Param &p : params_) {
    if (p.var->is_ref) {
      const CellMap &c = p.cells;
      for (size_t i = 0; i < c.path.size(); ++i)
        raw_[ri][i] = requantise(c.key[i], refv_[ri][i], c.real[i], c.price[i]);
      ++ri;
    } else {
      vals_[vi] = requantise(p.key, fscal_[vi], p.var->type->scalar == ir::Scalar::Real, p.price);
      ++vi;
    }
  }
  return inside;
}

void KernelRun::pack() {
  size_t ri = 0;
  for (const Param &p : params_) {
    if (!p.var->is_ref)
      continue;
    unsigned char *b = reinterpret_cast<unsigned char *>(obj_[ri].data());
    for (size_t i = 0; i < p.cells.path.size(); ++i) {
      const size_t off = layout_[ri][i + 1];
      if (p.cells.wide[i]) {
        const int64_t v = raw_[ri][i];
        std::memcpy(b + off, &v, sizeof v);
      } else {
        const int32_t v = static_cast<int32_t>(raw_[ri][i]);
        std::memcpy(b + off, &v, sizeof v);
      }
    }
    ++ri;
  }
}

void KernelRun::unpack() {
  size_t ri = 0;
  for (const Param &p : params_) {
    if (!p.var->is_ref)
      continue;
    const unsigned char *b = reinterpret_cast<const unsigned char *>(obj_[ri].data());
    for (size_t i = 0; i < p.cells.path.size(); ++i) {
      const size_t off = layout_[ri][i + 1];
      if (p.cells.wide[i]) {
        int64_t v = 0;
        std::memcpy(&v, b + off, sizeof v);
        raw_[ri][i] = v;
      } else {
        int32_t v = 0;
        std::memcpy(&v, b + off, sizeof v);
        raw_[ri][i] = v;
      }
    }
    ++ri;
  }
}

bool KernelRun::call(std::string &error) {
  size_t ri = 0;
  for (const Param &p : params_)
    if (p.var->is_ref) {
      for (size_t i = 0; i < p.cells.path.size(); ++i) {
        fl_.set(fobj_[ri], p.cells.path[i], refv_[ri][i]);
        ex_.set(eobj_[ri], p.cells.path[i], refv_[ri][i]);
      }
      ++ri;
    }
  pack();
  if (opt_.ubsan)
    replay_.push_back({obj_, vals_});
  std::vector<void *> refs;
  for (auto &o : obj_)
    refs.push_back(o.data());
  std::vector<double *> rrefs;
  for (auto &r : refv_)
    rrefs.push_back(r.data());
  const long long assumed_before = ex_.assumption_violations();
  *built_.overflow_count = 0; // each call from 0, so that the runtime keeps this call's first site
  *built_.assume_count = 0;
  std::fill(built_.op_calls, built_.op_calls + built_.n_ops, 0ULL);
  const int64_t ret_raw = entry_(refs.data(), vals_.data());
  unpack();
  if (const cost::FunctionCost *fc = costs_.find(fn_->name)) {
    kr_.ops_exact = fc->exact;
    ++kr_.ops_checked;
    const std::string note = cost::check_calls(*fc, built_.op_calls, built_.op_names, built_.n_ops);
    if (!note.empty() && kr_.ops_note.empty())
      kr_.ops_note = note;
    kr_.ops_outside += !note.empty();
  }
  const long trial_overflows = *built_.overflow_count, trial_assume = *built_.assume_count;
  double fret = 0, cret = 0;
  llvm::Expected<double> fr = fl_.call(fn_->name, fobj_, fscal_);
  llvm::Expected<double> er = fr ? ex_.call(fn_->name, eobj_, fscal_) : llvm::Expected<double>(0.0);
  if (!fr || !er) {
    error = "the reference interpreter cannot run '" + fn_->name + "': " + llvm::toString(fr ? er.takeError() : fr.takeError());
    if (!er)
      llvm::consumeError(er.takeError());
    return false;
  }
  fret = *fr;
  (void)*er; // the exact result: ex_.last_result(), in long double
  cret = ref_ ? ref_(rrefs.data(), fscal_.data()) : fret;
  ++kr_.trials;
  if (ex_.assumption_violations() > assumed_before) {
    // outside what the kernel's fx::range statements assume: not a test of the emitted code
    // (its overflows there are what the assumption rules out)
    ++kr_.assume_trials;
    return true;
  }
  if (trial_overflows > 0 && kr_.overflow_at.empty())
    kr_.overflow_at = emit::source_of_line(*built_.first_ov_file, *built_.first_ov_line);
  if (trial_assume > 0 && kr_.assume_at.empty())
    kr_.assume_at = emit::source_of_line(*built_.first_as_file, *built_.first_as_line);
  kr_.overflows += trial_overflows;
  kr_.assume_fixed += trial_assume;
  if (ret_key_ >= 0) {
    const bool real = fn_->ret->scalar == ir::Scalar::Real;
    const double price = real && a_.plan.keys[ret_key_].price > 0 ? a_.plan.keys[ret_key_].price : 1.0;
    compare(ret_key_, static_cast<long double>(ret_raw) * price, ex_.last_result(), cret, fret);
  }
  ri = 0;
  for (const Param &p : params_) {
    if (!p.var->is_ref)
      continue;
    if (!p.var->is_const) {
      const CellMap &c = p.cells;
      for (size_t i = 0; i < c.path.size(); ++i)
        compare(c.key[i], static_cast<long double>(raw_[ri][i]) * c.price[i], ex_.get_long(eobj_[ri], c.path[i]),
                ref_ ? refv_[ri][i] : fl_.get(fobj_[ri], c.path[i]), fl_.get(fobj_[ri], c.path[i]));
    }
    ++ri;
  }
  return true;
}

bool KernelRun::trials(const std::vector<std::map<int, double>> *rows, std::string &error) {
  const long trials = rows ? static_cast<long>(rows->size()) : opt_.trials;
  for (long t = 0; t < trials; ++t) {
    if (!inputs(t, rows ? &(*rows)[t] : nullptr)) {
      ++kr_.trials;
      ++kr_.draw_rejected;
      continue;
    }
    if (!call(error))
      return false;
  }
  kr_.assume_float = ex_.assumption_violations();
  return true;
}

} // namespace

llvm::Expected<Report> run(const Analysed &a, const std::vector<emit::File> &files, const Options &opt) {
  Report rep;
  std::string error; // why the verification cannot be made (the work directory, a build, the inputs)
  auto fail = [&] { return llvm::createStringError(llvm::inconvertibleErrorCode(), "%s", error.c_str()); };
  WorkDir work;
  if (!work.make(opt.work_dir, error))
    return fail();
  const std::string &dir = work.path;

  // The emitted units, and the wrapper that gives each kernel one signature.
  std::vector<std::string> sources, headers;
  for (const emit::File &f : files) {
    std::ofstream os(dir + "/" + f.name, std::ios::binary);
    os << f.text;
    if (!os) {
      error = "cannot write " + dir + "/" + f.name;
      return fail();
    }
    if (ends_with(f.name, "_fx.h"))
      headers.push_back(f.name);
    if (ends_with(f.name, ".c") && !ends_with(f.name, "_eva.c"))
      sources.push_back(dir + "/" + f.name);
  }
  const std::vector<std::string> emitted_c = sources; // what fxscale cost reads
  std::vector<const ir::Function *> kernels;
  std::map<const ir::Function *, std::string> skipped;
  for (auto &fp : a.m->functions) {
    const ir::Function *fn = fp.get();
    if (!fn->is_kernel || !fn->defined)
      continue;
    kernels.push_back(fn);
    const std::string why = unsupported_params(*fn);
    if (!why.empty())
      skipped[fn] = why;
  }
  std::map<std::string, std::vector<std::string>> layouts; // the structs the kernels take by reference
  for (const ir::Function *fn : kernels)
    if (!skipped.count(fn))
      for (const ir::Var *p : fn->params)
        if (const ir::Type *elem = p->type->innermost();
            p->is_ref && elem->kind == ir::Type::StructT && !layouts.count(elem->st->name))
          layouts[elem->st->name] = cells_of(a, elem->st->name).path;
  std::ofstream(dir + "/fxv_wrap.c") << wrapper_source(kernels, skipped, headers, layouts);
  sources.push_back(dir + "/fxv_wrap.c");
  sources.push_back(opt.runtime_dir + "/fx_runtime.c");

  // Built and loaded: the emitted code (checked, and with UBSan), the float original.
  const bool truncate = a.pricing.rounding == scale::Rounding::Truncate;
  const std::string fixed_so = dir + "/fxv.so", ubsan_so = dir + "/fxv_ubsan.so";
  if (opt.progress)
    opt.progress("verify: building the emitted code and the float original");
  if (!build_emitted(opt, dir, sources, truncate, false, fixed_so, error))
    return fail();
  if (opt.ubsan && !build_emitted(opt, dir, sources, truncate, true, ubsan_so, error))
    return fail();
  std::string ref_so;
  if (!opt.sources.empty() && !build_reference(a, opt, dir, ref_so, error))
    return fail();
  Loaded built;
  if (!load(fixed_so, ref_so, built, error))
    return fail();
  // What each call must do by the emitted code's text (fxscale cost), to hold the
  // instrumented build's counts against. Emitted code that cost does not model (a return
  // inside a loop) is run all the same, its counts unchecked and said so.
  cost::Result costs;
  if (llvm::Expected<cost::Result> c = cost::analyse(emitted_c, {opt.runtime_dir, dir}, {}))
    costs = std::move(*c);
  else
    rep.ops_unchecked = llvm::toString(c.takeError());

  std::map<std::string, std::vector<std::map<int, double>>> given; // kernel -> rows (key -> value)
  if (!opt.inputs_csv.empty() && !read_inputs(a, kernels, opt.inputs_csv, given, error))
    return fail();
  size_t nth = 0;
  for (const ir::Function *fn : kernels) {
    ++nth;
    if (opt.progress)
      opt.progress("verify: " + fn->name + " (kernel " + std::to_string(nth) + " of " + std::to_string(kernels.size()) +
                   ", " + std::to_string(opt.trials) + " trials)");
    KernelReport kr;
    kr.name = fn->name;
    if (skipped.count(fn)) {
      kr.skipped = skipped[fn];
      kr.unverifiable = true;
      rep.kernels.push_back(kr);
      continue;
    }
    KernelRun run(a, fn, built, costs, opt, kr);
    if (!run.setup(error)) {
      if (!error.empty())
        return fail();
      kr.unverifiable = !kr.skipped.empty();
      rep.kernels.push_back(kr);
      continue;
    }
    const std::vector<std::map<int, double>> *rows = nullptr;
    if (!given.empty()) {
      auto it = given.find(fn->name);
      if (it == given.end()) {
        // not run, so not compared: the run fails, as for a kernel verify cannot drive
        kr.skipped = "no rows in the inputs file (--kernels selects the ones it has rows for)";
        kr.unverifiable = true;
        rep.kernels.push_back(kr);
        continue;
      }
      rows = &it->second;
    }
    if (!run.trials(rows, error))
      return fail();
    if (opt.ubsan)
      kr.ub = replay_ubsan(ubsan_so, fn->name, run.replay(), kr.ub_note);
    rep.kernels.push_back(kr);
  }
  return rep;
}

} // namespace fx::verify
