// vs_table3_main.cpp: machine time of the VS algorithm in the form of the paper's Table 3,
// and the calibration of the target's cycle table against it.
//
//   vs-table3 --out FILE            reports/table3.md from the shipped target
//   vs-table3 --write-targets DIR   calibrate and write DIR/malachite3.target, truncating.target
//   vs-table3 --check-targets DIR   exit 1 when the shipped targets are not what calibration writes
//
// Calibration. The paper gives block totals only (cycles at 0.5 us). The operation counts of
// the paper-faithful forms of those blocks are counted on the IR (fxscale's interpreter runs
// each block once; the dense 16-state estimator with one update per cycle, as the paper's;
// it need not be emittable for this), and the cycle table is fitted to the
// paper's totals in two stages: the prior relative costs below scaled by one common factor,
// then each kind adjusted where the blocks tell it apart (ridge regression toward the scaled
// prior). The residual of each block is reported after each stage.
//
// Machine time. Every estimate uses the shipped (calibrated) target: per block, cycles from
// the emitted code (`fxscale cost`'s reading of the C the build emitted, loops multiplied
// out), checked against the runtime calls an instrumented build of that code makes in a
// flight (FX_COUNT_OPS), and the frames: T0 = 0.06 s for block 4.1, T = 0.96 s per cycle.
#include "exec_run.h"
#include "vs_fixed.h"
#include "vs_fx.h"

#include "cost/Cost.h"
#include "driver/Target.h"
#include "emit/Emit.h"
#include "fx_runtime.h"

#include <llvm/Support/FileSystem.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace {

using Counts = fx::cost::Counts;

// The paper's Table 3 (cycles of the Malachite-3 at 0.5 us).
struct PaperBlock {
  const char *id, *paper_name;
  double cycles;
  const char *dense_fn, *split_fn;
  bool fitted;      // the project's block does the paper's work: used in the fit
  const char *note; // where it does other work
};
const PaperBlock kBlocks[] = {
    {"0.1", "orientation matrices of the measuring axes", 3986, "block01_orientation", "block01_orientation", false,
     "the project's block computes the matrices from the cone geometry (5 sines and 5 cosines, 16 products); the "
     "paper's 3986 cycles are about twice that, for work the text does not describe (not in the fit)"},
    {"0.3", "output of the initial values of the model's parameters", 155, "block03_initial", "block03_initial", false,
     "the project's block also computes the axes of the prior calibration values (actual_axes per gyro), takes "
     "the schedule of estimation intervals and clears the state; the paper's 155 cycles are less work than that "
     "(not in the fit)"},
    {"4.0", "preparation of the estimation (prior covariance)", 3827, "block40_prior_dense", "block40_prior_split", true,
     ""},
    {"4.1", "influence functions (per T0)", 7401, "block41_influence", "block41_influence", true, ""},
    {"4.2", "estimation (per cycle T)", 148274, "block42_estimate_dense", "block42_estimate_split", true,
     "fitted on the dense 16-state filter (the paper's form); the project ships the split form: four 4-state "
     "filters, the same estimate (one update per cycle, as the paper's)"},
    {"4.3", "correction of the parameters (per cycle T)", 9555, "block43_correct", "block43_correct", true, ""},
};
constexpr double kPaperTotal = 173222;
// The program's blocks the paper's Table 3 has no row for (its dispatcher's final correction and
// the corrected gyro output): reported, not fitted.
struct ProgramBlock {
  const char *id, *name, *split_fn;
  double frame; // s; 0: once per estimation interval
};
const ProgramBlock kProgramBlocks[] = {
    {"4.0s", "restart of the estimation's state (per estimation interval)", "start_interval", 0.0},
    {"4.3f", "final correction of the parameters (per estimation interval)", "block43_final", 0.0},
    {"4.3o", "corrected gyro output (per T0)", "block43_output", 0.06},
};

// Prior relative costs (ASSUMPTIONS: a simple 32-bit fixed-point CPU with a multi-cycle
// multiplier and divider, sqrt/sin/cos as subroutines); the fit scales and adjusts them.
const Counts kPrior = {{"add", 1},  {"sub", 1},   {"mul", 2},  {"div", 8},   {"shift", 1},
                       {"compare", 1}, {"branch", 1}, {"load", 1}, {"store", 1}, {"convert", 1},
                       {"sqrt", 20}, {"sin", 24},  {"cos", 24}, {"atan2", 32}, {"asin", 40},
                       {"acos", 40}, {"exp", 40},  {"log", 40}, {"call", 4}};
constexpr double kRidge = 0.03; // weight of a 100 % change of one kind against a 100 % block misfit

// The operation kinds of one interpreted call, as fxscale cost counts the emitted code
// (runtime/README.md): loop overhead an add, a test and a branch per iteration.
Counts ir_counts(const fx::exec::Machine &m) {
  const auto &c = m.op_counts();
  const auto &fl = m.flow_counts();
  auto n = [&](fx::ir::Op o) { return static_cast<double>(c[static_cast<size_t>(o)]); };
  using O = fx::ir::Op;
  Counts k;
  k["add"] = n(O::Add) + static_cast<double>(fl.iterations);
  k["sub"] = n(O::Sub) + n(O::Neg) + n(O::Fabs);
  k["mul"] = n(O::Mul);
  k["div"] = n(O::Div);
  k["compare"] = n(O::Lt) + n(O::Le) + n(O::Gt) + n(O::Ge) + n(O::Eq) + n(O::Ne) + n(O::Not) + n(O::Min) +
                 n(O::Max) + n(O::Fabs) + static_cast<double>(fl.iterations);
  k["branch"] = static_cast<double>(fl.branches + fl.iterations) + n(O::Select) + n(O::Min) + n(O::Max) + n(O::And) +
                n(O::Or);
  k["load"] = static_cast<double>(fl.loads);
  k["store"] = static_cast<double>(fl.stores);
  k["convert"] = n(O::ToReal) + n(O::ToInt);
  k["sqrt"] = n(O::Sqrt);
  k["sin"] = n(O::Sin);
  k["cos"] = n(O::Cos);
  k["atan2"] = n(O::Atan2);
  k["asin"] = n(O::Asin);
  k["acos"] = n(O::Acos);
  k["exp"] = n(O::Exp);
  k["log"] = n(O::Log);
  k["call"] = n(O::Call);
  return k;
}

// Operation counts per block of one estimator's IR: each block called once in the order
// of the paper's dispatcher (4.1 warmed up over one cycle first, so that its stencil runs).
std::map<std::string, Counts> count_blocks(const fx::driver::Analysis &a, bool dense) {
  fx::exec::Machine m(*a.m, a.r, fx::exec::Mode::Float);
  const int st = m.object("VsState"), f = m.object(dense ? "VsDense" : "VsSplit"), cf = m.object("VsConfig"),
            in = m.object("VsInput"), dx = m.object("VsParams");
  vsfx::set_config(m, cf, vssim::config_for(vssim::Case::Arcmin20, true));
  std::map<std::string, Counts> out;
  auto run = [&](const PaperBlock &b, std::vector<int> objs) {
    m.reset_op_counts();
    fxbench::must(m.call(dense ? b.dense_fn : b.split_fn, objs), dense ? b.dense_fn : b.split_fn);
    out[b.id] = ir_counts(m);
  };
  run(kBlocks[0], {st, cf});
  run(kBlocks[1], {st, cf});
  run(kBlocks[2], dense ? std::vector<int>{f, st} : std::vector<int>{f});
  for (int i = 0; i < vs::kT0PerCycle; ++i)
    fxbench::must(m.call("block41_influence", {st, in}), "block41_influence");
  run(kBlocks[3], {st, in});
  run(kBlocks[4], {st, f, dx});
  run(kBlocks[5], {st, dx});
  return out;
}

struct Fit {
  Counts table;                                  // calibrated cycles per kind
  double scale = 0;                              // stage 1's common factor
  std::map<std::string, double> stage1, stage2;  // block -> predicted cycles
};

// Kinds the fit moves together (one adjustment each group): the same unit of the machine.
const std::vector<std::vector<std::string>> kGroups = {
    {"add", "sub"}, {"mul"},  {"div"},         {"compare", "branch"}, {"load", "store"},
    {"sqrt"},       {"sin", "cos"}, {"call"}, {"shift", "convert"}, {"atan2", "asin", "acos", "exp", "log"}};

Fit calibrate(const std::map<std::string, Counts> &counts) {
  std::vector<const PaperBlock *> rows;
  for (const PaperBlock &b : kBlocks)
    if (b.fitted)
      rows.push_back(&b);
  // One column per group: its kinds' counts weighted by their prior costs (so p = 1).
  std::vector<std::string> kinds;
  for (const auto &g : kGroups)
    kinds.push_back(g[0]);
  const int R = static_cast<int>(rows.size()), K = static_cast<int>(kinds.size());
  Eigen::MatrixXd A(R, K);
  Eigen::VectorXd t(R), p(K);
  for (int j = 0; j < K; ++j)
    p(j) = 1.0;
  for (int i = 0; i < R; ++i) {
    t(i) = rows[i]->cycles;
    const Counts &c = counts.at(rows[i]->id);
    for (int j = 0; j < K; ++j) {
      A(i, j) = 0;
      for (const std::string &k : kGroups[j]) {
        auto it = c.find(k);
        A(i, j) += (it == c.end() ? 0.0 : it->second) * kPrior.at(k);
      }
    }
  }
  // Stage 1: min_s sum_b ((s a_b - t_b) / t_b)^2, a = A p.
  const Eigen::VectorXd a = A * p;
  double num = 0, den = 0;
  for (int i = 0; i < R; ++i) {
    num += a(i) / t(i);
    den += (a(i) / t(i)) * (a(i) / t(i));
  }
  Fit fit;
  fit.scale = num / den;
  // Stage 2: c = s p (1 + d); min sum_b r_b(d)^2 + kRidge |d|^2 with
  // r_b = (s a_b - t_b) / t_b + sum_k A_bk s p_k d_k / t_b; kinds no block uses keep d = 0;
  // a kind driven below a tenth of its scaled prior is held there and the rest refitted.
  std::vector<bool> free(K);
  for (int j = 0; j < K; ++j)
    free[j] = A.col(j).sum() > 0;
  Eigen::VectorXd d = Eigen::VectorXd::Zero(K), lower = Eigen::VectorXd::Constant(K, -0.9);
  for (int round = 0; round < K; ++round) {
    std::vector<int> idx;
    for (int j = 0; j < K; ++j)
      if (free[j])
        idx.push_back(j);
    Eigen::VectorXd r0(R);
    for (int i = 0; i < R; ++i) {
      double fixed = fit.scale * a(i);
      for (int j = 0; j < K; ++j)
        if (!free[j])
          fixed += A(i, j) * fit.scale * p(j) * d(j);
      r0(i) = (fixed - t(i)) / t(i);
    }
    Eigen::MatrixXd M(R, idx.size());
    for (int i = 0; i < R; ++i)
      for (size_t q = 0; q < idx.size(); ++q)
        M(i, q) = A(i, idx[q]) * fit.scale * p(idx[q]) / t(i);
    const Eigen::MatrixXd N = M.transpose() * M + kRidge * Eigen::MatrixXd::Identity(idx.size(), idx.size());
    const Eigen::VectorXd x = N.ldlt().solve(-M.transpose() * r0);
    bool clamped = false;
    for (size_t q = 0; q < idx.size(); ++q) {
      d(idx[q]) = x(q);
      if (x(q) < lower(idx[q])) {
        d(idx[q]) = lower(idx[q]);
        free[idx[q]] = false;
        clamped = true;
      }
    }
    if (!clamped)
      break;
  }
  for (int j = 0; j < K; ++j)
    for (const std::string &k : kGroups[j])
      fit.table[k] = std::round(100.0 * fit.scale * kPrior.at(k) * (1.0 + d(j))) / 100.0;
  for (const PaperBlock &b : kBlocks) {
    fit.stage1[b.id] = fit.scale * fx::cost::cycles_of(counts.at(b.id), kPrior);
    fit.stage2[b.id] = fx::cost::cycles_of(counts.at(b.id), fit.table);
  }
  return fit;
}

std::string num(double v, int prec = 0) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  std::string s = b;
  if (prec == 0) { // thousands separated by commas, as the paper prints 148 274
    const bool neg = !s.empty() && s[0] == '-';
    std::string d = neg ? s.substr(1) : s;
    for (int i = static_cast<int>(d.size()) - 3; i > 0; i -= 3)
      d.insert(static_cast<size_t>(i), ",");
    s = (neg ? "-" : "") + d;
  }
  return s;
}
std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.1f %%", 100.0 * v);
  return b;
}

std::string target_text(const Fit &fit, bool truncate) {
  std::ostringstream o;
  o << "# Target description: a \"Malachite-3\" class on-board computer (vs-algorithm.md section 10)"
    << (truncate ? ", with truncating (floor) arithmetic instead of rounding to nearest" : "") << ".\n"
    << "# Generated by `scripts/fx calibrate` (bench/vs_table3_main.cpp); do not edit: a test fails when\n"
       "# this file is not what the calibration writes. Format: runtime/README.md.\n"
       "# Where each figure comes from:\n"
       "#   word_bits, product_bits, rounding: the paper, section 5 (32-bit signed words, products\n"
       "#     and quotients in 64 bits, N = round(A / price))"
    << (truncate ? "; rounding truncate: this variant's choice" : "") << ".\n"
    << "#   clock_hz: the paper's Table 3, 0.5 us per cycle (86.6 ms for 173,222 cycles).\n"
       "#   cost_*: CALIBRATED against the paper's Table 3 block totals (the paper gives no per-operation\n"
       "#     costs). Operation counts of the paper-faithful forms of blocks 4.0, 4.1, 4.2 (dense, one\n"
       "#     update per cycle) and 4.3, counted on the IR; the prior relative costs (assumptions)\n"
       "#     scaled by "
    << num(fit.scale, 3) << ", then adjusted per group of kinds by ridge regression (weight " << kRidge
    << ").\n#     Residual per block (fitted cycles against the paper's):";
  for (const PaperBlock &b : kBlocks)
    if (b.fitted)
      o << " " << b.id << " " << pct(fit.stage2.at(b.id) / b.cycles - 1.0);
  o << ".\n#     cost_shift, cost_convert: not in the IR counts (prices are not yet chosen there), and\n"
       "#     cost_atan2, cost_asin, cost_acos, cost_exp, cost_log: in no block of the paper: the prior scaled by the common\n"
       "#     factor, an ASSUMPTION. Every kind rests on the assumed relative\n"
       "#     costs where the four block totals cannot tell kinds apart (reports/table3.md).\n";
  o << "name: " << (truncate ? "truncating" : "malachite3") << "\nword_bits: 32\nproduct_bits: 64\nrounding: "
    << (truncate ? "truncate" : "nearest")
    << "\n# Right shift of a negative raw value on the target: arithmetic (floor). The emitted C never\n"
       "# relies on it: runtime/fx_runtime.h computes floor shifts with defined C99 operations.\n"
       "shift: arithmetic\nclock_hz: 2000000\n";
  for (const char *const *k = fx::driver::kCostKinds; *k; ++k) {
    auto it = fit.table.find(*k);
    if (it != fit.table.end()) {
      char b[32];
      std::snprintf(b, sizeof b, "%g", it->second);
      o << "cost_" << *k << ": " << b << "\n";
    }
  }
  return o.str();
}

// The analysis emitted into dir (inside the build tree; only the files emit names are
// written) and costed as the shipped emitted code is.
llvm::Expected<fx::cost::Result> emit_and_cost(const fx::driver::Analysis &a, bool reuse, int unroll,
                                               const std::string &dir, const Counts &table) {
  fx::emit::Options eo;
  eo.reuse = reuse;
  eo.unroll = unroll;
  llvm::Expected<std::vector<fx::emit::File>> emitted = fx::emit::emit(*a.m, a.r, a.plan, eo);
  if (!emitted)
    return llvm::createStringError(llvm::inconvertibleErrorCode(), "the split analysis does not emit: %s",
                                   llvm::toString(emitted.takeError()).c_str());
  const std::vector<fx::emit::File> &files = *emitted;
  if (std::error_code ec = llvm::sys::fs::create_directories(dir))
    return llvm::createStringError(ec, "cannot create %s", dir.c_str());
  for (const fx::emit::File &f : files) {
    std::ofstream o(dir + "/" + f.name);
    o << f.text;
    if (!o)
      return llvm::createStringError(llvm::inconvertibleErrorCode(), "cannot write %s/%s", dir.c_str(), f.name.c_str());
  }
  return fx::cost::analyse({dir + "/vs_blocks_fx.c", dir + "/vs_split_fx.c"}, {FX_RUNTIME_DIR, dir}, table);
}

std::string read_file(const std::string &p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return f ? ss.str() : std::string();
}

} // namespace

int main(int argc, char **argv) {
  std::string out, write_dir, check_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out = argv[++i];
    else if (a == "--write-targets" && i + 1 < argc)
      write_dir = argv[++i];
    else if (a == "--check-targets" && i + 1 < argc)
      check_dir = argv[++i];
    else {
      std::fprintf(stderr, "usage: vs-table3 --out FILE | --write-targets DIR | --check-targets DIR\n");
      return 2;
    }
  }
  if (!out.empty() + !write_dir.empty() + !check_dir.empty() != 1) {
    std::fprintf(stderr, "usage: vs-table3 --out FILE | --write-targets DIR | --check-targets DIR\n");
    return 2;
  }
  // ---- the IR counts and the fit ----
  auto dense1 = vsfx::analyse_vs(vssim::Estimator::Dense);
  auto split1 = vsfx::analyse_vs(vssim::Estimator::Split);
  for (auto *a : {dense1.get(), split1.get()})
    if (!a || !a->m) {
      std::fprintf(stderr, "vs-table3: the VS sources do not analyse\n");
      return 2;
    }
  const auto c_dense1 = count_blocks(*dense1, true), c_split1 = count_blocks(*split1, false);
  const Fit fit = calibrate(c_dense1);
  const std::string t_near = target_text(fit, false), t_trunc = target_text(fit, true);
  if (!write_dir.empty() || !check_dir.empty()) {
    const std::string dir = write_dir.empty() ? check_dir : write_dir;
    bool same = true;
    for (const auto &[name, text] : {std::pair<std::string, std::string>{"malachite3", t_near}, {"truncating", t_trunc}}) {
      const std::string path = dir + "/" + name + ".target";
      if (!write_dir.empty()) {
        std::ofstream f(path);
        f << text;
        if (!f) {
          std::fprintf(stderr, "vs-table3: cannot write %s\n", path.c_str());
          return 2;
        }
        std::printf("wrote %s\n", path.c_str());
      } else if (read_file(path) != text) {
        std::fprintf(stderr, "vs-table3: %s is not what the calibration writes now (run scripts/fx calibrate, review "
                             "and commit)\n", path.c_str());
        same = false;
      }
    }
    if (!check_dir.empty() && same)
      std::printf("the shipped targets are the calibration's\n");
    return same ? 0 : 1;
  }

  // ---- every estimate from the shipped target ----
  fx::driver::Target target;
  std::string terr;
  if (!fx::driver::read_target("malachite3", FX_RUNTIME_DIR, target, terr)) {
    std::fprintf(stderr, "vs-table3: %s\n", terr.c_str());
    return 2;
  }
  const bool stale = read_file(target.path) != t_near;
  const double hz = target.clock_hz;
  const Counts &table = target.cycles;
  llvm::Expected<fx::cost::Result> emitted =
      fx::cost::analyse({FX_VS_EMIT_DIR "/vs_blocks_fx.c", FX_VS_EMIT_DIR "/vs_split_fx.c"},
                        {FX_RUNTIME_DIR, FX_VS_EMIT_DIR}, table);
  if (!emitted) {
    std::fprintf(stderr, "vs-table3: %s\n", llvm::toString(emitted.takeError()).c_str());
    return 2;
  }
  // The same split analysis emitted in the two other forms, side by side with the shipped
  // one: literally (every expression where the source has it, loops kept) and with reuse
  // but loops kept.
  llvm::Expected<fx::cost::Result> literal = emit_and_cost(*split1, false, 0, FX_VS_EMIT_DIR "-literal", table);
  llvm::Expected<fx::cost::Result> rolled = emit_and_cost(*split1, true, 0, FX_VS_EMIT_DIR "-rolled", table);
  for (auto *r : {&literal, &rolled})
    if (!*r) {
      std::fprintf(stderr, "vs-table3: %s\n", llvm::toString(r->takeError()).c_str());
      return 2;
    }
  // The instrumented flight: the emitted code built with FX_COUNT_OPS, block by block.
  struct Seen {
    long calls = 0, outside = 0;
    double rt_cycles_max = 0; // cycles of the runtime calls alone, largest call
    std::string note;
  };
  std::map<std::string, Seen> seen;
  std::map<std::string, std::string> fn_of;
  for (const PaperBlock &b : kBlocks)
    fn_of[b.id] = b.split_fn;
  for (const ProgramBlock &b : kProgramBlocks)
    fn_of[b.id] = b.split_fn;
  const auto &kinds = fx::cost::runtime_kinds();
  auto rt_cycles = [&](const Counts &calls) {
    double c = 0;
    for (const auto &[fn, n] : calls)
      c += n * fx::cost::cycles_of(kinds.at(fn), table);
    return c;
  };
  auto hook = [&](const char *block, bool after) {
    if (!after) {
      std::fill(fx_op_calls, fx_op_calls + fx_op_calls_n, 0ULL);
      return;
    }
    Seen &s = seen[block];
    ++s.calls;
    const fx::cost::FunctionCost *fc = emitted->find(fn_of[block]);
    const std::string note = fc ? fx::cost::check_calls(*fc, fx_op_calls, fx_op_names, fx_op_calls_n)
                                : "no emitted function " + fn_of[block];
    if (!note.empty() && s.note.empty())
      s.note = note;
    s.outside += !note.empty();
    Counts calls;
    for (int i = 0; i < fx_op_calls_n; ++i)
      if (fx_op_calls[i])
        calls[fx_op_names[i]] = static_cast<double>(fx_op_calls[i]);
    s.rt_cycles_max = std::max(s.rt_cycles_max, rt_cycles(calls));
  };
  const vssim::Truth truth = vssim::make_truth(vssim::Trajectory(600.0));
  vssim::SimOptions so;
  so.error_case = vssim::Case::Arcmin20;
  so.noise = true;
  so.runs = 1;
  so.progress = false;
  {
    auto impl = vsfixed::make_fixed_by_block(hook);
    vsfixed::reset_counters();
    vssim::run_one(truth, so, 0, *impl);
  }

  std::ostringstream md;
  md << "# Machine time of the VS algorithm (the paper's Table 3)\n\n"
        "Generated by `vs-table3 --out` (run by the README's main command); do not edit. Target `"
     << target.name << "` (" << "runtime/targets/malachite3.target" << ", " << num(hz) << " Hz: "
     << num(1e6 / hz, 1) << " us per cycle)" << (stale ? ": **STALE, not what the calibration writes now**" : "")
     << ". Cycles of the fxscale column are read from the emitted C of the split estimator (`fxscale cost`: "
        "every runtime call and C operator, loops multiplied out, the most expensive path) under the calibrated "
        "cycle table; the paper's from its Table 3.\n\n";
  md << "| block | paper: cycles | paper: ms | fxscale (split, emitted): cycles | ms | frame | share of frame | fits |\n"
        "|---|---|---|---|---|---|---|---|\n";
  double total = 0, per_t0 = 0, per_cycle = 0;
  for (const PaperBlock &b : kBlocks) {
    const fx::cost::FunctionCost *fc = emitted->find(b.split_fn);
    const double cyc = fc ? fc->cycles : 0;
    total += cyc;
    const std::string id = b.id;
    const double frame = id == "4.1" ? 0.06 : (id == "4.2" || id == "4.3") ? 0.96 : 0.0;
    if (id == "4.1")
      per_t0 += cyc;
    if (id == "4.2" || id == "4.3")
      per_cycle += cyc;
    md << "| " << b.id << " " << b.paper_name << " | " << num(b.cycles) << " | " << num(1e3 * b.cycles / 2e6, 3)
       << " | " << num(cyc) << " | " << num(1e3 * cyc / hz, 3) << " | "
       << (frame > 0 ? (id == "4.1" ? "T0 = 0.06 s" : "T = 0.96 s") : id == "4.0" ? "once per interval" : "once, at start")
       << " | " << (frame > 0 ? num(100.0 * cyc / hz / frame, 2) + " %" : "") << " | "
       << (frame > 0 ? (cyc / hz <= frame ? "yes" : "**no**") : "") << " |\n";
  }
  for (const ProgramBlock &b : kProgramBlocks) {
    const fx::cost::FunctionCost *fc = emitted->find(b.split_fn);
    const double cyc = fc ? fc->cycles : 0;
    total += cyc;
    if (b.frame > 0)
      per_t0 += cyc;
    md << "| " << b.id << " " << b.name << " (not in the paper's table) | | | " << num(cyc) << " | "
       << num(1e3 * cyc / hz, 3) << " | " << (b.frame > 0 ? "T0 = 0.06 s" : "once per interval") << " | "
       << (b.frame > 0 ? num(100.0 * cyc / hz / b.frame, 2) + " %" : "") << " | "
       << (b.frame > 0 ? (cyc / hz <= b.frame ? "yes" : "**no**") : "") << " |\n";
  }
  md << "| total | " << num(kPaperTotal) << " | " << num(1e3 * kPaperTotal / 2e6, 3) << " | " << num(total) << " | "
     << num(1e3 * total / hz, 3) << " | | | |\n\n";
  const double t0_worst = per_t0 + per_cycle, t0_mean = per_t0 + per_cycle / vs::kT0PerCycle;
  md << "The total adds every row once. Load per T0 (0.06 s = " << num(0.06 * hz) << " cycles): blocks 4.1 and the "
        "corrected output every T0 plus blocks 4.2 and 4.3 at each "
     << vs::kT0PerCycle << "th: the worst T0 (all of them in one T0) takes " << num(t0_worst) << " cycles, "
     << num(100.0 * t0_worst / hz / 0.06, 1) << " % of the frame; spread over the cycle's " << vs::kT0PerCycle
     << " T0 (the estimation as a background task) " << num(t0_mean) << " cycles, "
     << num(100.0 * t0_mean / hz / 0.06, 1) << " %. The estimation block (4.2, split, per cycle T) takes "
     << num(emitted->find("block42_estimate_split")->cycles) << " cycles, against one tenth of the paper's: "
     << num(148274.0 / 10) << ".\n\n";
  for (const PaperBlock &b : kBlocks)
    if (*b.note)
      md << "- Block " << b.id << ": " << b.note << ".\n";
  md << "\n## Checked against an instrumented run\n\n"
        "One 600 s flight (20′, with noise) of the emitted code built with FX_COUNT_OPS, block by block: every call's "
        "runtime calls, function by function, against the bounds `fxscale cost` derives from the emitted text "
        "(equal where a block has no data-dependent branch).\n\n"
        "| block | emitted function | calls | calls with counts outside the static bounds | static: exact | "
        "runtime-call cycles, largest call (instrumented) | static cycles (worst path) |\n|---|---|---|---|---|---|---|\n";
  bool all_within = true;
  std::vector<std::pair<std::string, std::string>> checked;
  for (const PaperBlock &b : kBlocks)
    checked.emplace_back(b.id, b.split_fn);
  for (const ProgramBlock &b : kProgramBlocks)
    checked.emplace_back(b.id, b.split_fn);
  for (const auto &[id, fn] : checked) {
    const Seen &s = seen[id];
    const fx::cost::FunctionCost *fc = emitted->find(fn);
    all_within = all_within && s.outside == 0 && s.calls > 0;
    md << "| " << id << " | `" << fn << "` | " << s.calls << " | " << s.outside
       << (s.note.empty() ? "" : " (first: " + s.note + ")") << " | " << (fc && fc->exact ? "yes" : "no") << " | "
       << num(s.rt_cycles_max) << " | " << num(fc ? fc->cycles : 0) << " |\n";
  }
  md << "\nThe instrumented build counts runtime calls only; the static figure adds the C operators the emitted code "
        "applies itself (loads, stores, loop overhead, integer index arithmetic, calls).\n\n";

  md << "## Calibration of the cycle table\n\n"
        "Operation counts on the IR (fxscale's interpreter, one call of each block after one cycle of block 4.1), "
        "of the paper-faithful forms: the dense 16-state estimator, one update per cycle. "
        "Kinds as `fxscale cost` counts them (runtime/README.md): loop overhead is an add, a test and a branch per "
        "iteration; loads and stores are of memory (array elements, struct fields, references), not of locals.\n\n"
        "| block | add | sub | mul | div | compare | branch | load | store | sqrt | sin | cos | call |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const char *cols[] = {"add", "sub", "mul", "div", "compare", "branch", "load", "store", "sqrt", "sin", "cos", "call"};
  for (const PaperBlock &b : kBlocks) {
    md << "| " << b.id << (b.fitted ? "" : " (not fitted)") << " |";
    for (const char *k : cols) {
      auto it = c_dense1.at(b.id).find(k);
      md << " " << num(it == c_dense1.at(b.id).end() ? 0 : it->second) << " |";
    }
    md << "\n";
  }
  md << "\nStage 1 scales the prior relative costs (assumptions: add, sub, compare, branch, load, store, shift, "
        "convert 1; mul 2; div 8; call 4; sqrt 20; sin, cos 24; atan2 32; asin, acos, exp, log 40) by one factor, "
     << num(fit.scale, 3) << "; stage 2 adjusts each group of kinds (add and sub, compare and branch, load and store, sin and cos, shift "
        "and convert, atan2, asin, acos, exp and log move together; mul, div, sqrt, call alone) by ridge regression toward the scaled prior "
        "(weight "
     << kRidge << " on a 100 % change of a group against a 100 % misfit of a block; no group below a tenth of its "
        "scaled prior). Four block totals cannot tell ten groups apart: where the blocks are silent, the "
        "calibrated cost is the assumption scaled.\n\n"
        "| kind | prior (relative) | calibrated (cycles) |\n|---|---|---|\n";
  for (const auto &[k, v] : kPrior)
    md << "| " << k << " | " << v << " | " << fit.table.at(k) << " |\n";
  md << "\n| block | paper | IR counts x stage 1 | residual | IR counts x calibrated | residual |\n|---|---|---|---|---|---|\n";
  for (const PaperBlock &b : kBlocks)
    md << "| " << b.id << (b.fitted ? "" : " (not fitted)") << " | " << num(b.cycles) << " | "
       << num(fit.stage1.at(b.id)) << " | " << pct(fit.stage1.at(b.id) / b.cycles - 1.0) << " | "
       << num(fit.stage2.at(b.id)) << " | " << pct(fit.stage2.at(b.id) / b.cycles - 1.0) << " |\n";

  md << "\n## The forms side by side (IR counts under the calibrated table)\n\n"
        "The same count on the IR for the forms the project ships, beside the emitted code's figure: the "
        "difference between the split IR and its emitted code is what scaling adds (re-pricing shifts, the "
        "comparisons of saturations) and what the C compiler would fold.\n\n"
        "| block | dense (paper's form; not emittable: one price cannot hold its P) | split (IR) | "
        "split, emitted C, literal (`--no-reuse`, loops kept) | with reuse, loops kept | shipped: reuse and "
        "`--unroll=" << FX_VS_UNROLL << "` | shipped against literal |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const PaperBlock &b : kBlocks) {
    const fx::cost::FunctionCost *fc = emitted->find(b.split_fn), *lc = literal->find(b.split_fn),
                                 *rc = rolled->find(b.split_fn);
    const double on = fc ? fc->cycles : 0, off = lc ? lc->cycles : 0;
    md << "| " << b.id << " | " << num(fx::cost::cycles_of(c_dense1.at(b.id), table)) << " | "
       << num(fx::cost::cycles_of(c_split1.at(b.id), table)) << " | " << num(off) << " | "
       << num(rc ? rc->cycles : 0) << " | " << num(on) << " | " << (off > 0 ? pct(on / off - 1.0) : std::string("-"))
       << " |\n";
  }
  std::ofstream f(out);
  f << md.str();
  if (!f)
    return 1;
  std::printf("wrote %s\n", out.c_str());
  return stale || !all_within ? 1 : 0;
}
