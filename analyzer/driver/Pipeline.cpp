// Pipeline.cpp: see Pipeline.h.
#include "driver/Pipeline.h"
#include "ir/Parser.h"
#include "ir/Values.h"
#include "roundoff/Roundoff.h"
#include "driver/Paths.h"
#include "driver/Suppress.h"

#include "exec/Refute.h"
#include "frontend/Frontend.h"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <thread>

#include <clang/Frontend/ASTUnit.h>
#include <clang/Frontend/TextDiagnosticPrinter.h>
#include <llvm/Support/Process.h>
#include <clang/Tooling/ArgumentsAdjusters.h>
#include <clang/Tooling/CompilationDatabase.h>
#include <clang/Tooling/Tooling.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Regex.h>

namespace fx::driver {
namespace ct = clang::tooling;

namespace {
// Clang's diagnostics as Clang prints them, counting the errors: those of the compiler
// driver too (an unknown -std=...), which do not stop an AST from being built.
class CountingPrinter : public clang::DiagnosticConsumer {
public:
  explicit CountingPrinter(llvm::raw_ostream &os = llvm::errs())
      : opts_(new clang::DiagnosticOptions()), printer_(os, opts_.get()) {
    opts_->ShowColors = llvm::sys::Process::StandardErrHasColors();
  }
  void BeginSourceFile(const clang::LangOptions &lo, const clang::Preprocessor *pp) override {
    printer_.BeginSourceFile(lo, pp);
  }
  void EndSourceFile() override { printer_.EndSourceFile(); }
  void HandleDiagnostic(clang::DiagnosticsEngine::Level level, const clang::Diagnostic &info) override {
    clang::DiagnosticConsumer::HandleDiagnostic(level, info);
    printer_.HandleDiagnostic(level, info);
  }

private:
  llvm::IntrusiveRefCntPtr<clang::DiagnosticOptions> opts_;
  clang::TextDiagnosticPrinter printer_;
};

bool input_error(const DiagList &d) {
  for (const Diag &x : d.items)
    if (x.id == FindingId::Annotation || x.id == FindingId::Unsupported)
      return true;
  return false;
}
// Keep only the input errors: when the input is outside what fxscale accepts, its report
// says why and nothing else.
void keep_input_errors(DiagList &d) {
  DiagList only;
  for (const Diag &x : d.items)
    if (x.id == FindingId::Annotation || x.id == FindingId::Unsupported)
      only.items.push_back(x);
  d = std::move(only);
  d.sort();
}
std::string num(double v) {
  char b[32];
  // a whole number in full (an int counter's 2147483648, not 2.14748365e+09)
  std::snprintf(b, sizeof b, v == std::floor(v) && std::fabs(v) < 1e15 ? "%.0f" : "%.9g", v);
  return b;
}

// An FX_RANGE the analysis could not prove is searched for a counterexample (exec/Refute.h);
// when inputs inside the annotated box break it, the finding is an error naming them, with
// the CSV line `fxscale verify --inputs` replays. (fx::range statements are assumptions by
// definition and stay warnings.)
void refute_unproven(Analysis &a) {
  // the values and sides each unproven store annotation covers (the side its stored values
  // leave the annotation on), then one search for all of them
  std::vector<std::pair<Diag *, std::set<exec::Side>>> sites;
  std::set<exec::Side> all;
  for (Diag &d : a.diags.items) {
    if (d.id != FindingId::UnprovenRange || d.message.rfind("cannot prove", 0) != 0)
      continue;
    std::set<exec::Side> keys;
    // the sides a range leaves the annotation on beyond rounding (both where it is unknown)
    auto sides = [&](int key, const ranges::Interval &stored) {
      const ir::Annot &an = *a.r.values[key].annot;
      const bool known = stored.bounded();
      const double tol = exec::outside_tolerance(an, a.r.values[key].scalar != ir::Scalar::Real);
      if (!known || stored.lo < an.lo - tol)
        keys.insert({key, false});
      if (!known || stored.hi > an.hi + tol)
        keys.insert({key, true});
    };
    for (auto &[sk, hull] : a.r.unproven_stored) {
      auto l = a.r.store_locs.find(sk.first);
      if (sk.second < 0 || l == a.r.store_locs.end())
        continue;
      const ranges::ValueRange &v = a.r.values[sk.second];
      if (l->second.file == d.loc.file && l->second.line == d.loc.line && l->second.col == d.loc.col && v.annot &&
          v.annot->has_range)
        sides(sk.second, hull);
    }
    for (size_t key = 0; key < a.r.values.size() && keys.empty(); ++key) { // a kernel's result, checked at its return
      const ranges::ValueRange &v = a.r.values[key];
      if (a.m->values().info(v.value).result && v.decl_loc.line == d.loc.line && v.decl_loc.file == d.loc.file &&
          v.annot && v.annot->has_range)
        sides(static_cast<int>(key), ranges::Interval::top());
      // a call's argument into an annotated parameter (a kernel calling another): the message
      // names the parameter
      if (v.annot && v.annot->has_range && d.message.rfind("cannot prove '" + v.name + "' stays inside", 0) == 0)
        sides(static_cast<int>(key), ranges::Interval::top());
    }
    all.insert(keys.begin(), keys.end());
    sites.push_back({&d, keys});
  }
  const std::map<exec::Side, exec::Witness> found = exec::refute(*a.m, a.r, all);
  for (auto &[dp, keys] : sites) {
    Diag &d = *dp;
    const exec::Witness *wp = nullptr;
    for (const exec::Side &k : keys) // the one found first, as the search goes
      if (found.count(k) && (!wp || found.at(k).call < wp->call))
        wp = &found.at(k);
    if (!wp)
      continue;
    const exec::Witness &w = *wp;
    const ranges::ValueRange &v = a.r.values[w.key];
    std::string args, header = "kernel", row = w.kernel;
    for (auto &[name, val] : w.inputs) {
      args += (args.empty() ? "" : ", ") + name + " = " + num(val);
      header += "," + name;
      row += "," + num(val);
    }
    if (w.inputs.size() > 6)
      args = w.pattern.empty() ? std::to_string(w.inputs.size()) + " inputs (the CSV below lists them)" : w.pattern;
    d.id = FindingId::RefutedRange;
    d.severity = Severity::Error;
    d.message = "'" + v.name + "' leaves its annotation [" + num(v.annot->lo) + ", " + num(v.annot->hi) +
                "]: it is " + num(w.value) + " when " + w.kernel + " is called with " + (args.empty() ? "no inputs" : args);
    if (w.inputs.size() <= 24)
      d.notes.push_back({d.loc, "replay: a CSV for fxscale verify --inputs: '" + header + "' / '" + row + "'"});
    d.fix = "widen the annotation, narrow the inputs' ranges, or saturate the value where a physical bound holds";
  }
}

} // namespace

namespace {
void run_stages(Analysis &a, const Config &cfg, bool stop_after_frontend);

// Threads that parse the input files: FXSCALE_JOBS, else one per core, at most one per file.
// One only where a file's compile command runs in another directory than this process's: a
// tool moves the process's working directory there while it parses (and back after), which
// two tools at once would race on.
unsigned parse_jobs(const ct::CompilationDatabase &db, const std::vector<std::string> &files) {
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  if (const char *e = std::getenv("FXSCALE_JOBS"); e && std::atoi(e) > 0)
    jobs = static_cast<unsigned>(std::atoi(e));
  jobs = static_cast<unsigned>(std::min<size_t>(jobs, std::max<size_t>(files.size(), 1)));
  if (jobs <= 1)
    return 1;
  llvm::SmallString<256> here, real_here;
  if (llvm::sys::fs::current_path(here) || llvm::sys::fs::real_path(here, real_here))
    return 1;
  for (const std::string &f : files)
    for (const ct::CompileCommand &c : db.getCompileCommands(f)) {
      llvm::SmallString<256> dir(c.Directory), real_dir;
      llvm::sys::fs::make_absolute(here, dir);
      if (llvm::sys::fs::real_path(dir, real_dir) || real_dir != real_here)
        return 1;
    }
  return jobs;
}

// One file's AST, each file parsed by a tool of its own (files are independent translation
// units), so that several can be parsed at once; Clang's diagnostics go to `os`.
bool build_ast(const ct::CompilationDatabase &db, const std::string &file, llvm::raw_ostream &os,
               std::unique_ptr<clang::ASTUnit> &ast, std::vector<std::string> &read) {
  ct::ClangTool tool(db, {file});
  tool.appendArgumentsAdjuster(ct::getInsertArgumentAdjuster({"-resource-dir", FX_CLANG_RESOURCE_DIR},
                                                             ct::ArgumentInsertPosition::BEGIN));
  tool.appendArgumentsAdjuster(ct::getInsertArgumentAdjuster(
      {"-idirafter", annotations_dir(), "-Wno-unknown-warning-option"}, ct::ArgumentInsertPosition::END));
  CountingPrinter clang_diags(os);
  tool.setDiagnosticConsumer(&clang_diags);
  std::vector<std::unique_ptr<clang::ASTUnit>> one;
  const bool bad = tool.buildASTs(one) != 0 || one.size() != 1 || clang_diags.getNumErrors() > 0 ||
                   one[0]->getDiagnostics().hasErrorOccurred();
  if (one.size() == 1) {
    ast = std::move(one[0]);
    const clang::SourceManager &sm = ast->getSourceManager();
    for (auto it = sm.fileinfo_begin(); it != sm.fileinfo_end(); ++it)
      read.push_back(it->first->getName().str());
  }
  return !bad;
}
} // namespace

std::unique_ptr<Analysis> analyse(const ct::CompilationDatabase &db, const std::vector<std::string> &files,
                                  const Config &cfg, bool stop_after_frontend) {
  auto a = std::make_unique<Analysis>();
  // The files are parsed on up to parse_jobs() threads; each file's Clang diagnostics are held
  // and printed in the files' order once all are parsed (one thread: as they come).
  const size_t n = files.size();
  std::vector<std::unique_ptr<clang::ASTUnit>> asts(n);
  std::vector<char> ok(n, 0);
  std::vector<std::vector<std::string>> read(n);
  const unsigned jobs = parse_jobs(db, files);
  if (jobs <= 1) {
    for (size_t i = 0; i < n; ++i)
      ok[i] = build_ast(db, files[i], llvm::errs(), asts[i], read[i]);
  } else {
    std::vector<std::string> printed(n);
    std::atomic<size_t> next{0};
    auto work = [&] {
      for (size_t i; (i = next++) < n;) {
        llvm::raw_string_ostream os(printed[i]);
        os.enable_colors(llvm::sys::Process::StandardErrHasColors());
        ok[i] = build_ast(db, files[i], os, asts[i], read[i]);
        os.flush();
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < jobs; ++t)
      pool.emplace_back(work);
    work();
    for (std::thread &t : pool)
      t.join();
    for (const std::string &s : printed)
      llvm::errs() << s;
  }
  for (const std::vector<std::string> &r : read)
    a->read.insert(a->read.end(), r.begin(), r.end());
  if (std::find(ok.begin(), ok.end(), 0) != ok.end()) { // (a file that parsed has its AST)
    a->status = Status::ParseError;
    a->error = "the input does not parse; nothing was analysed";
    return a;
  }
  frontend::Frontend fe(*a->m, a->diags);
  int kernels = 0;
  for (auto &ast : asts)
    kernels += fe.lower(ast->getASTContext());
  fe.finish();
  if (input_error(a->diags)) {
    keep_input_errors(a->diags);
    a->status = Status::InputError;
    return a;
  }
  if (kernels == 0) {
    a->status = Status::NoKernel;
    a->error = "no FX_KERNEL function in the input; nothing to analyse";
    return a;
  }
  run_stages(*a, cfg, stop_after_frontend);
  return a;
}

std::unique_ptr<Analysis> analyse_ir(const std::string &path, const Config &cfg, bool stop_after_frontend) {
  auto a = std::make_unique<Analysis>();
  auto buf = llvm::MemoryBuffer::getFile(path);
  if (!buf) {
    a->status = Status::ParseError;
    a->error = "cannot read '" + path + "': " + buf.getError().message();
    return a;
  }
  llvm::Expected<std::unique_ptr<ir::Module>> m = ir::parse((*buf)->getBuffer(), path);
  if (!m) {
    // as Clang's own diagnostics of a source that does not parse: on stderr
    llvm::handleAllErrors(m.takeError(), [](const llvm::ErrorInfoBase &e) {
      e.log(llvm::errs());
      llvm::errs() << "\n";
    });
    a->status = Status::ParseError;
    a->error = "the IR file does not parse; nothing was analysed";
    return a;
  }
  a->m = std::move(*m);
  run_stages(*a, cfg, stop_after_frontend);
  return a;
}

namespace {
// The stages after the frontend (or the IR parser), on a module with at least one kernel.
void run_stages(Analysis &a, const Config &cfg, bool stop_after_frontend) {
  if (!cfg.kernels.empty()) {
    llvm::Regex re(cfg.kernels);
    std::string why;
    if (!re.isValid(why)) {
      a.status = Status::NoKernel;
      a.error = "--kernels: " + why;
      return;
    }
    int kept = 0;
    for (auto &f : a.m->functions)
      if (f->is_kernel) {
        f->is_kernel = re.match(f->name);
        kept += f->is_kernel;
      }
    if (kept == 0) {
      a.status = Status::NoKernel;
      a.error = "--kernels matches no FX_KERNEL function";
      return;
    }
  }
  if (stop_after_frontend)
    return;
  auto stage = [&](const char *what) {
    if (cfg.progress)
      cfg.progress(what);
  };
  stage("ranges (interval, affine and Z3 analysis of every value)");
  a.r = ranges::analyze(*a.m, cfg.range, a.diags);
  if (input_error(a.diags)) {
    keep_input_errors(a.diags);
    a.status = Status::InputError;
    return;
  }
  stage("prices and error bounds");
  roundoff::Config rc;
  rc.range = cfg.range;
  rc.rounding = cfg.rounding;
  rc.word_bits = cfg.word_bits;
  rc.locks = cfg.locks.empty() ? nullptr : &cfg.locks;
  rc.taylor = cfg.taylor;
  rc.boxes = cfg.boxes;
  rc.taylor_only = cfg.taylor_only;
  rc.one_sided = cfg.one_sided;
  roundoff::Priced priced = roundoff::settle(*a.m, a.r, rc, a.diags);
  a.plan = std::move(priced.plan);
  a.pricing = std::move(priced.pricing);
  stage("checks and counterexample search");
  check::run(*a.m, a.r, a.plan, cfg.check, a.diags);
  refute_unproven(a);
  bool malformed = false;
  apply_suppressions(*a.m, a.diags, malformed);
  if (malformed) { // a malformed fx-allow is a malformed annotation: the input's error
    keep_input_errors(a.diags);
    a.status = Status::InputError;
    return;
  }
  a.diags.sort();
}
} // namespace

std::unique_ptr<Analysis> analyse(const std::vector<std::string> &files, const std::vector<std::string> &flags,
                                  const Config &cfg) {
  ct::FixedCompilationDatabase db(".", flags);
  return analyse(db, files, cfg);
}

} // namespace fx::driver
