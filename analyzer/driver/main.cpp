// main.cpp: the `fxscale` command.
//
//   fxscale analyze FILE... [-p BUILD] [--format text|json|sarif|table] [-o OUT]
//                   [--rounding nearest|truncate] [--werror] [-- FLAGS]
//
// Parses the files with Clang (compile_commands.json from -p, or the flags after --, as
// every Clang tool does), lowers every FX_KERNEL, and runs range → scale → check →
// roundoff → report. Exit status (architecture.md): 0 clean, 1 findings at error level (or
// any finding with --werror), 2 usage or input error (syntax errors, unsupported constructs,
// malformed annotations, no kernel found). On exit 2 no output file is written; -o writes
// through a temporary file renamed into place, so OUT is never left half-written.
//
//   fxscale emit FILE... -o DIR [--target NAME] [-- FLAGS]
//   fxscale verify FILE... [--trials N | --inputs CSV] [--seed S] [--cc CC]
//                  [--format text|json] [-o OUT] [--target NAME] [-- FLAGS]
//
// verify emits the code, builds it with CC in checked mode and runs it against the float
// original on the same quantised inputs (verify/Verify.h); exit 0 clean, 1 a value above its
// error bound or outside its range, an overflow or a violated assumption (or error-level
// findings: nothing is emitted then), 2 usage, input or build error.
#include "driver/Output.h"
#include "driver/Pipeline.h"
#include "driver/Paths.h"
#include "driver/Target.h"
#include "cost/Cost.h"
#include "report/Html.h"
#include <llvm/Support/Path.h>
#include <llvm/Support/FormatVariadic.h>

#include <chrono>
#include <cstdlib>
#include "emit/Emit.h"
#include "report/Diff.h"
#include "report/Report.h"
#include "verify/Verify.h"

#include <clang/Frontend/ASTUnit.h>
#include <clang/Tooling/ArgumentsAdjusters.h>
#include <clang/Tooling/CommonOptionsParser.h>
#include <clang/Tooling/Tooling.h>
#include <llvm/ADT/StringExtras.h>
#include <llvm/Support/CommandLine.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/Process.h>
#include <llvm/Support/Regex.h>
#include <llvm/Support/raw_ostream.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <unistd.h>

using namespace llvm;
using namespace fx;
namespace ct = clang::tooling;

static cl::OptionCategory Cat("fxscale options (each says the subcommands it applies to; another subcommand's option is an error)");
static cl::opt<std::string> Format("format", cl::desc("output: text (default), json, sarif, table"),
                                   cl::init("text"), cl::cat(Cat));
static cl::opt<std::string> Out("o", cl::desc("write the report to this file (default: stdout; "
                                              "text diagnostics go to stderr)"),
                                cl::value_desc("file"), cl::cat(Cat));
static cl::opt<std::string> RoundingOpt("rounding",
                                        cl::desc("target rounding: nearest (default) or truncate"),
                                        cl::init("nearest"), cl::cat(Cat));
static cl::opt<bool> Werror("werror", cl::desc("exit 1 on any finding (default: errors only)"),
                            cl::cat(Cat));
static cl::opt<std::string> DumpIR("dump-ir", cl::ValueOptional,
                                   cl::desc("print the IR and stop (--dump-ir=located: with every node's location, "
                                            "the form an IR file has: fxscale analyze FILE.fxir)"),
                                   cl::value_desc("located"), cl::cat(Cat));
static cl::opt<bool> NoZ3("no-z3", cl::desc("do not ask Z3 (intervals and affine forms only)"),
                          cl::cat(Cat));
static cl::opt<unsigned long long> Z3Rlimit("z3-rlimit",
                                            cl::desc("Z3 resource limit per query (its rlimit count: the same "
                                                     "on every machine; default 60000)"),
                                            cl::init(60000), cl::cat(Cat));
static cl::opt<unsigned long long> Z3Budget("z3-budget",
                                            cl::desc("Z3 resource limit of all queries together (default 2000000)"),
                                            cl::init(2000000), cl::cat(Cat));
static cl::opt<bool> NoRefine("no-refine-state",
                              cl::desc("analyse state from its annotations only (default: from the "
                                       "proven hull of its stores)"),
                              cl::cat(Cat));
static cl::opt<int> MinLostBits("min-lost-bits",
                                cl::desc("fx-precision-loss from this many bits lost (default 4)"),
                                cl::init(4), cl::cat(Cat));
static cl::opt<int> MinSigBits("min-significant-bits",
                               cl::desc("fx-dynamic-range below this many significant bits (default 8)"),
                               cl::init(8), cl::cat(Cat));
static cl::opt<std::string> Kernels("kernels",
                                    cl::desc("analyse only the FX_KERNEL entry points whose name matches "
                                             "this regular expression (default: all)"),
                                    cl::value_desc("regex"), cl::cat(Cat));
static cl::opt<std::string> Target("target",
                                   cl::desc("emit, verify: the target, a name (runtime/targets/NAME.target, "
                                            "default malachite3) or a path to a .target file of your own "
                                            "(format: runtime/README.md); the code rounds as the target does (a --rounding "
                                            "that disagrees with it is an error)"),
                                   cl::init("malachite3"), cl::cat(Cat));
static cl::opt<int> Trials("trials", cl::desc("verify: calls per kernel (default 1000)"), cl::init(1000),
                           cl::cat(Cat));
static cl::opt<unsigned> Seed("seed", cl::desc("verify: random seed (default 1)"), cl::init(1), cl::cat(Cat));
static cl::opt<std::string> InputsCsv("inputs", cl::desc("verify: given inputs, a CSV file: header "
                                                        "kernel,NAME,... then one call per line"),
                                      cl::value_desc("file"), cl::cat(Cat));
static cl::opt<std::string> CC("cc", cl::desc("verify: C compiler for the emitted code (default cc)"),
                               cl::init("cc"), cl::cat(Cat));
static cl::opt<std::string> CXX("cxx", cl::desc("verify: C++ compiler for the float original (default c++)"),
                                cl::init("c++"), cl::cat(Cat));
static cl::opt<bool> NoReuse("no-reuse",
                             cl::desc("emit, verify: compute every expression where the source does (no common "
                                      "subexpressions or loop-invariant values computed once)"),
                             cl::cat(Cat));
static cl::opt<int> Unroll("unroll",
                           cl::desc("emit, verify: unroll every innermost loop of at most N iterations (default 0: "
                                    "loops kept)"),
                           cl::value_desc("N"), cl::init(0), cl::cat(Cat));
static cl::opt<bool> NoUbsan("no-ubsan", cl::desc("verify: do not replay the calls in a UBSan build"), cl::cat(Cat));
static cl::opt<std::string> Baseline("baseline",
                                     cl::desc("analyze: compare with an accepted run (an analyze JSON report) and "
                                              "list what moved; exit 1 when anything did"),
                                     cl::value_desc("file"), cl::cat(Cat));
static cl::opt<bool> Accept("accept", cl::desc("analyze --baseline: write this run as the new baseline"),
                            cl::cat(Cat));
static cl::opt<std::string> Lock("lock",
                                 cl::desc("keep the prices of an accepted run (an analyze JSON report) where they "
                                          "still fit; a price that must move is an fx-lock-moved error"),
                                 cl::value_desc("file"), cl::cat(Cat));
static cl::opt<unsigned> WordBits("word-bits", cl::desc("target word size (default 32)"), cl::init(32),
                                  cl::cat(Cat));
static cl::opt<bool> NoTaylor("no-taylor",
                              cl::desc("error bounds by interval propagation alone, without Taylor forms"),
                              cl::cat(Cat));
static cl::opt<unsigned> ErrorBoxes("error-boxes",
                                    cl::desc("bound errors on up to N boxes of the inputs as well (default 64; "
                                             "1: the whole input box only)"),
                                    cl::init(64), cl::cat(Cat));

namespace {

std::string g_cmd = "analyze"; // the subcommand, for the usage line of an error

int usage(const char *msg) {
  errs() << "fxscale: " << msg << "\n";
  if (g_cmd == "emit")
    errs() << "usage: fxscale emit FILE... -o DIR [--target NAME|FILE] [--unroll N] [--no-reuse] [--lock FILE] "
              "[-- FLAGS]\n";
  else if (g_cmd == "verify")
    errs() << "usage: fxscale verify FILE... [--trials N] [--seed S] [--inputs CSV] [--format text|json] [-o OUT] "
              "[-- FLAGS]\n";
  else
    errs() << "usage: fxscale analyze FILE... [-p BUILD] [--format text|json|sarif|table] [-o OUT] [-- FLAGS]\n";
  errs() << "       fxscale " << (g_cmd == "emit" || g_cmd == "verify" ? g_cmd : std::string("analyze")) << " --help\n";
  return 2;
}

// An option given to a subcommand that does not use it: an error, not silently ignored.
const char *misplaced_option(const std::string &cmd) {
  struct Opt {
    const cl::Option &o;
    const char *name;
    bool analyze, emit, verify;
  };
  const Opt opts[] = {
      {Trials, "--trials", false, false, true},     {Seed, "--seed", false, false, true},
      {InputsCsv, "--inputs", false, false, true},  {CC, "--cc", false, false, true},
      {CXX, "--cxx", false, false, true},           {NoUbsan, "--no-ubsan", false, false, true},
      {NoReuse, "--no-reuse", false, true, true},   {Unroll, "--unroll", false, true, true},
      {Target, "--target", false, true, true},      {Werror, "--werror", true, false, false},
  };
  for (const Opt &x : opts)
    if (x.o.getNumOccurrences() > 0 &&
        !((cmd == "analyze" && x.analyze) || (cmd == "emit" && x.emit) || (cmd == "verify" && x.verify)))
      return x.name;
  return nullptr;
}

// The flags of a source's compile command that the float original needs: includes,
// macros, the language standard (the rest, -c, -o and the like, belong to its own build).
std::vector<std::string> reference_flags(const ct::CompilationDatabase &db, const std::string &file) {
  std::vector<std::string> out;
  for (const ct::CompileCommand &cc : db.getCompileCommands(file)) {
    const std::vector<std::string> &a = cc.CommandLine;
    for (size_t i = 1; i < a.size(); ++i) {
      const std::string &x = a[i];
      const bool takes_next = x == "-I" || x == "-D" || x == "-U" || x == "-isystem" || x == "-include" ||
                              x == "-idirafter" || x == "-iquote";
      if (takes_next && i + 1 < a.size()) {
        std::string v = a[i + 1];
        if ((x == "-I" || x == "-isystem" || x == "-idirafter" || x == "-iquote") && !v.empty() && v[0] != '/')
          v = cc.Directory + "/" + v;
        out.push_back(x);
        out.push_back(v);
        ++i;
      } else if (x.rfind("-I", 0) == 0 && x.size() > 2) {
        const std::string v = x.substr(2);
        out.push_back(v[0] == '/' ? x : "-I" + cc.Directory + "/" + v);
      } else if (x.rfind("-D", 0) == 0 || x.rfind("-U", 0) == 0 || x.rfind("-std=", 0) == 0) {
        out.push_back(x);
      }
    }
    break;
  }
  return out;
}

// Progress on stderr for runs longer than a few seconds: each stage that starts 2 s or more
// after the run began is named, when stderr is a terminal (FXSCALE_PROGRESS=1 forces it,
// =0 silences it, =always names every stage from the start).
void progress(const std::string &what) {
  using clk = std::chrono::steady_clock;
  static const clk::time_point t0 = clk::now();
  static const int mode = [] {
    const char *e = std::getenv("FXSCALE_PROGRESS");
    const std::string v = e ? e : "";
    return v == "always" ? 2 : v == "1" ? 1 : v == "0" ? 0 : sys::Process::StandardErrIsDisplayed() ? 1 : 0;
  }();
  const double s = std::chrono::duration<double>(clk::now() - t0).count();
  if (mode == 0 || (mode == 1 && s < 2.0))
    return;
  errs() << "fxscale: [" << llvm::formatv("{0:f1}", s) << " s] " << what << "\n";
}

const char *const kDiffUsage = "usage: fxscale diff OLD.json NEW.json [--format text|json] [-o OUT]\n";

// fxscale diff OLD.json NEW.json: what moved between two analyze reports. Exit 0 when
// nothing did, 1 when something did (as diff(1)), 2 on bad input.
int run_diff(int argc, const char **argv) {
  std::vector<std::string> files;
  std::string format = "text", out;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      outs() << "fxscale diff: what moved between two `fxscale analyze --format json` reports: prices, ranges\n"
                "grown or shrunk, error bounds worse, findings new and gone, each with its value's name and\n"
                "source line. Exit 0: no change; 1: changes; 2: bad input.\n"
             << kDiffUsage;
      return 0;
    }
    if ((a == "--format" || a == "-o") && i + 1 < argc)
      (a == "-o" ? out : format) = argv[++i];
    else if (a.rfind("--format=", 0) == 0)
      format = a.substr(9);
    else if (!a.empty() && a[0] == '-')
      return errs() << "fxscale diff: unknown option '" << a << "'\n" << kDiffUsage, 2;
    else
      files.push_back(a);
  }
  if (files.size() != 2)
    return errs() << "fxscale diff: needs two reports, OLD and NEW\n" << kDiffUsage, 2;
  if (format != "text" && format != "json")
    return errs() << "fxscale diff: unknown --format '" << format << "' (text, json)\n", 2;
  report::Run old, now;
  std::string err;
  if (!report::read_run(files[0], old, err) || !report::read_run(files[1], now, err))
    return errs() << "fxscale diff: error: " << err << "\n", 2;
  const report::DiffResult d = report::diff(old, now);
  const std::string body = format == "json" ? report::diff_json(d, old, now) : report::diff_text(d, old, now);
  if (out.empty())
    outs() << body;
  else if (!driver::write_report(out, body, files))
    return 2;
  return d.empty() ? 0 : 1;
}

const char *const kCostUsage =
    "usage: fxscale cost FILE.c... [--target NAME|FILE] [--format text|json] [-o OUT] [-I DIR]...\n";

// fxscale cost FILE.c...: machine time per call of each function of emitted C, under the
// target's cycle table (cost/Cost.h). Exit 0, or 2 on bad input.
int run_cost(int argc, const char **argv) {
  std::vector<std::string> files, includes = {driver::runtime_dir()};
  std::string format = "text", out, target_name = "malachite3";
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      outs() << "fxscale cost: machine time of code fxscale emit wrote: per function, the operations one call\n"
                "performs (runtime calls and the C operators, loops multiplied out, callees included) and its\n"
                "cycles under the target's cycle table (the most expensive path where a branch decides).\n"
                "The headers next to each file and the runtime's are found without -I.\n"
             << kCostUsage;
      return 0;
    }
    if (a == "-I" && i + 1 < argc)
      includes.push_back(argv[++i]);
    else if ((a == "--format" || a == "-o" || a == "--target") && i + 1 < argc)
      (a == "-o" ? out : a == "--format" ? format : target_name) = argv[++i];
    else if (a.rfind("--format=", 0) == 0)
      format = a.substr(9);
    else if (a.rfind("--target=", 0) == 0)
      target_name = a.substr(9);
    else if (a.rfind("-I", 0) == 0 && a.size() > 2)
      includes.push_back(a.substr(2));
    else if (!a.empty() && a[0] == '-')
      return errs() << "fxscale cost: unknown option '" << a << "'\n" << kCostUsage, 2;
    else
      files.push_back(a);
  }
  if (files.empty())
    return errs() << "fxscale cost: no input files (the .c files fxscale emit wrote)\n" << kCostUsage, 2;
  if (format != "text" && format != "json")
    return errs() << "fxscale cost: unknown --format '" << format << "' (text, json)\n", 2;
  for (const std::string &f : files) {
    if (!sys::fs::is_regular_file(f))
      return errs() << "fxscale cost: error: " << f << ": no such file\n", 2;
    includes.push_back(std::string(sys::path::parent_path(f).empty() ? "." : sys::path::parent_path(f)));
  }
  driver::Target target;
  std::string terr;
  if (!driver::read_target(target_name, driver::runtime_dir(), target, terr))
    return errs() << "fxscale cost: error: --target: " << terr << "\n", 2;
  for (const std::string &f : files)
    if (!driver::emitted_for(f, target, terr))
      return errs() << "fxscale cost: error: " << terr << "\n", 2;
  llvm::Expected<cost::Result> r = cost::analyse(files, includes, target.cycles);
  if (!r)
    return errs() << "fxscale cost: error: " << llvm::toString(r.takeError()) << "\n", 2;
  const std::string body = format == "json" ? cost::json(*r, target.cycles, target.clock_hz, target.name)
                                            : cost::text(*r, target.cycles, target.clock_hz, target.name);
  if (out.empty())
    outs() << body;
  else if (!driver::write_report(out, body, files))
    return 2;
  return 0;
}

const char *const kReportUsage =
    "usage: fxscale report ANALYSIS.json [--baseline OLD.json] [--observed OBS.csv] [--cost COST.json "
    "--frame FUNCTION=SECONDS...] [--series SERIES.csv] [--title TEXT] [--series-title TEXT] [-o OUT.html]\n";

// fxscale report: one self-contained HTML file from an analysis and what other runs measured
// (report/Html.h). Exit 0, or 2 on bad input (nothing written).
int run_report(int argc, const char **argv) {
  std::string run_path, baseline, observed, cost, series, out;
  std::map<std::string, double> frames;
  report::HtmlInput in;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      outs() << "fxscale report: one self-contained HTML file (no script, no network) to look at: per value its\n"
                "static range, observed range and price as bars on a log scale, the findings with their source\n"
                "lines, the diff against a baseline, machine time against frame budgets, and curves of a series.\n"
             << kReportUsage;
      return 0;
    }
    const bool takes = a == "--baseline" || a == "--observed" || a == "--cost" || a == "--series" || a == "--frame" ||
                       a == "--title" || a == "--series-title" || a == "-o";
    if (takes && i + 1 >= argc)
      return errs() << "fxscale report: " << a << " needs a value\n" << kReportUsage, 2;
    if (!takes && !a.empty() && a[0] == '-')
      return errs() << "fxscale report: unknown option '" << a << "'\n" << kReportUsage, 2;
    if (!takes) {
      if (!run_path.empty())
        return errs() << "fxscale report: one analysis report, not '" << run_path << "' and '" << a << "'\n", 2;
      run_path = a;
      continue;
    }
    const std::string v = argv[++i];
    if (a == "--frame") {
      const size_t eq = v.find('=');
      char *end = nullptr;
      const double sec = eq == std::string::npos ? 0 : std::strtod(v.c_str() + eq + 1, &end);
      if (eq == std::string::npos || eq == 0 || !end || *end || !(sec > 0))
        return errs() << "fxscale report: --frame '" << v << "': expected FUNCTION=SECONDS with SECONDS > 0\n", 2;
      frames[v.substr(0, eq)] = sec;
    } else {
      (a == "--baseline" ? baseline : a == "--observed" ? observed : a == "--cost" ? cost : a == "--series" ? series
       : a == "--title" ? in.title : a == "--series-title" ? in.series_title : out) = v;
    }
  }
  if (run_path.empty())
    return errs() << "fxscale report: no analysis report (fxscale analyze --format json -o FILE)\n" << kReportUsage, 2;
  if (!frames.empty() && cost.empty())
    return errs() << "fxscale report: --frame needs --cost (fxscale cost --format json)\n", 2;
  std::string err;
  if (!report::read_run(run_path, in.run, err) ||
      (!baseline.empty() && !(in.have_baseline = report::read_run(baseline, in.baseline, err))) ||
      (!observed.empty() && !report::read_observed_csv(observed, in, err)) ||
      (!series.empty() && !report::read_series_csv(series, in, err)) ||
      (!cost.empty() && !report::read_cost_json(cost, frames, in, err)))
    return errs() << "fxscale report: error: " << err << "\n", 2;
  for (const auto &[name, range] : in.observed) {
    bool known = false;
    for (const report::Run::Value &v : in.run.values)
      known = known || v.name == name;
    if (!known)
      return errs() << "fxscale report: error: " << observed << ": no value named '" << name << "' in " << run_path
                    << "\n", 2;
  }
  const std::string body = report::html(in);
  std::vector<std::string> inputs = {run_path};
  for (const std::string *p : {&baseline, &observed, &cost, &series})
    if (!p->empty())
      inputs.push_back(*p);
  if (out.empty())
    outs() << body;
  else if (!driver::write_report(out, body, inputs))
    return 2;
  return 0;
}

// analyze --baseline FILE [--accept]: compare this run (its JSON report) with the accepted
// one, print what moved, and write the new baseline on --accept. Returns the exit status
// the comparison asks for: 2 bad baseline, 1 something moved (not accepted), else -1.
int compare_baseline(const std::string &now_json, const std::vector<std::string> &read, bool report_on_stdout) {
  report::Run now, base;
  std::string err;
  if (!report::parse_run(now_json, "this run", now, err)) {
    errs() << "fxscale: internal error: this run's report does not read back: " << err << "\n";
    return 2;
  }
  const bool exists = sys::fs::exists(Baseline);
  bool have_base = exists && report::read_run(Baseline, base, err);
  if (exists && !have_base) {
    // --accept replaces only a report fxscale wrote (of any version), never another file.
    if (!Accept || !report::written_by_fxscale(Baseline)) {
      errs() << "fxscale: error: --baseline: " << err << "\n"
             << (Accept ? "fxscale: " + Baseline + " is not an fxscale report: not overwritten\n" : "");
      return 2;
    }
  }
  if (!exists && !Accept) {
    errs() << "fxscale: error: --baseline " << Baseline
           << ": no such file (write the first one with --baseline " << Baseline << " --accept)\n";
    return 2;
  }
  if (have_base && !Accept) {
    std::string why;
    if (base.version != FX_VERSION)
      why = "it was written by fxscale " + base.version + ", this is " FX_VERSION
            ": the analysis can differ for reasons other than the sources";
    else if (!report::same_files(base.inputs, now.inputs))
      why = "it is a run of other sources (" + llvm::join(base.inputs, ", ") + "); this run analyses " +
            llvm::join(now.inputs, ", ");
    else if (base.word_bits != now.word_bits || base.rounding != now.rounding)
      why = "it was analysed for " + std::to_string(base.word_bits) + "-bit words rounding " + base.rounding +
            ", this run for " + std::to_string(now.word_bits) + "-bit words rounding " + now.rounding;
    if (!why.empty()) {
      errs() << "fxscale: error: --baseline " << Baseline << ": " << why
             << " (review with fxscale diff, then accept this run with --accept)\n";
      return 2;
    }
  }
  raw_ostream &os = report_on_stdout ? errs() : outs();
  report::DiffResult d;
  if (have_base) {
    now.path = "this run";
    d = report::diff(base, now);
    os << report::diff_text(d, base, now);
  }
  if (Accept) {
    if (!driver::write_report(Baseline, now_json, read))
      return 2;
    os << "fxscale: accepted this run as the baseline " << Baseline
       << (have_base ? " (" + std::to_string(d.changes.size()) + " changes)"
                     : exists ? std::string(" (replacing an fxscale report that did not read back)")
                              : std::string(" (new)"))
       << "\n";
    return -1;
  }
  return d.empty() ? -1 : 1;
}

} // namespace

// The options of analyze, emit and verify, checked (a usage error: the exit status 2, else
// -1): the rounding, and for emit and verify the target whose rounding it is.
int check_options(const std::string &cmd, bool verifying, bool emitting, scale::Rounding &rounding,
                  driver::Target &target) {
  if (Format != "text" && Format != "json" && Format != "sarif" && Format != "table")
    return usage(("unknown --format '" + Format + "' (text, json, sarif, table)").c_str());
  if (RoundingOpt != "nearest" && RoundingOpt != "truncate")
    return usage(("unknown --rounding '" + RoundingOpt + "' (nearest, truncate)").c_str());
  if (ErrorBoxes < 1 || ErrorBoxes > 4096)
    return usage(("--error-boxes takes 1 to 4096 boxes, not " + std::to_string(ErrorBoxes)).c_str());
  if (WordBits < 8 || WordBits > 32)
    return usage("--word-bits must be in 8..32");
  rounding = RoundingOpt == "nearest" ? scale::Rounding::Nearest : scale::Rounding::Truncate;
  if (verifying && Format != "text" && Format != "json")
    return usage("verify reports as text or json");
  if (verifying && Trials < 1)
    return usage("--trials must be at least 1");
  if (const char *o = misplaced_option(cmd))
    return usage((std::string(o) + " does not apply to " + cmd).c_str());
  if (verifying && Trials.getNumOccurrences() > 0 && !InputsCsv.empty())
    return usage("--trials and --inputs: with --inputs the calls are the file's rows");
  if (Unroll < 0 || Unroll > 64)
    return usage(("--unroll takes 0 to 64 iterations, not " + std::to_string(Unroll)).c_str());
  if (emitting) {
    if (Out.empty() && !verifying)
      return usage("emit needs -o DIR");
    std::string terr;
    if (!driver::read_target(Target, driver::runtime_dir(), target, terr)) {
      errs() << "fxscale: error: --target: " << terr << "\n";
      return 2;
    }
    if (WordBits.getNumOccurrences() > 0 && WordBits != 32)
      return usage(("--word-bits=" + std::to_string(WordBits) + ": " + cmd +
                    " writes code for the target's words (32 bits); --word-bits applies to analyze only")
                       .c_str());
    if (target.word_bits != 32 || target.product_bits != 64)
      return usage(("target '" + target.name + "' (" + target.path + "): " + std::to_string(target.word_bits) + "-bit words, " +
                    std::to_string(target.product_bits) + "-bit products; fxscale emits for 32-bit words with 64-bit products")
                       .c_str());
    const scale::Rounding target_rounding = target.truncate ? scale::Rounding::Truncate : scale::Rounding::Nearest;
    // The code rounds as its target does; a --rounding that says otherwise would analyse one
    // rounding and emit another (it once did, silently).
    if (RoundingOpt.getNumOccurrences() > 0 && target_rounding != rounding)
      return usage(("--rounding=" + RoundingOpt + ", but target '" + target.name + "' (" + target.path +
                    ") rounds " + (target.truncate ? "by truncation" : "to nearest") + ": " + cmd +
                    " writes code for the target's rounding; name a target that rounds so (" +
                    (rounding == scale::Rounding::Truncate ? "--target truncating" : "--target malachite3") +
                    ", or a .target file of your own) and leave --rounding out")
                       .c_str());
    rounding = target_rounding;
  }

  if ((!Baseline.empty() || Accept) && cmd != "analyze")
    return usage("--baseline and --accept apply to analyze");
  if (Accept && Baseline.empty())
    return usage("--accept needs --baseline FILE");
  return -1;
}

// The analysis' settings from the command line.
driver::Config analysis_config(scale::Rounding rounding) {
  driver::Config cfg;
  cfg.rounding = rounding;
  cfg.word_bits = static_cast<int>(WordBits);
  cfg.taylor = !NoTaylor;
  cfg.boxes = static_cast<int>(ErrorBoxes);
  cfg.kernels = Kernels;
  cfg.progress = progress;
  cfg.range.use_z3 = !NoZ3;
  cfg.range.z3.rlimit = Z3Rlimit;
  cfg.range.z3.budget_rlimit = Z3Budget;
  cfg.range.refine_state = !NoRefine;
  cfg.check.min_lost_bits = MinLostBits;
  cfg.check.min_significant_bits = MinSigBits;
  cfg.check.rounding = rounding;
  return cfg;
}

// The findings as text on stderr, as analyze prints them.
void print_findings(const driver::Analysis &a, scale::Rounding rounding, const std::vector<std::string> &sources) {
  report::text(report::Input{*a.m, a.r, a.plan, a.diags, rounding, sources}, errs(),
               sys::Process::StandardErrHasColors());
}

// What no report may replace: the sources and every file their parse read (a header they
// include is the user's as much as they are).
std::vector<std::string> read_by(const ct::CommonOptionsParser &parsed, const driver::Analysis &a) {
  std::vector<std::string> all = parsed.getSourcePathList();
  all.insert(all.end(), a.read.begin(), a.read.end());
  return all;
}

// emit and verify: the code written into -o DIR, or built and run against the original.
int emit_code(driver::Analysis &a, ct::CommonOptionsParser &parsed, const driver::Target &target,
              scale::Rounding rounding, bool verifying, bool from_ir) {
  int errors = 0, warnings = 0, refuted = 0;
  for (const fx::Diag &d : a.diags.items) {
    errors += d.severity == fx::Severity::Error;
    warnings += d.severity == fx::Severity::Warning;
    refuted += d.id == fx::FindingId::RefutedRange;
  }
  // verify --inputs replays the inputs that refute an annotation (fx-refuted-range names
  // them): those errors do not stop a verification that only builds code in a scratch dir.
  if (verifying && !InputsCsv.empty() && errors == refuted)
    errors = 0;
  if (errors > 0) {
    print_findings(a, rounding, parsed.getSourcePathList());
    errs() << "fxscale: " << g_cmd << " refuses to write code: the analysis has " << errors
           << " error-level finding(s), listed above\n";
    return 1;
  }
  emit::Options eo;
  eo.target = target.name;
  eo.rounding = rounding;
  // the translation units: the sources, or the files an IR file's nodes are located in
  eo.sources = from_ir ? a.m->files : parsed.getSourcePathList();
  eo.reuse = !NoReuse;
  eo.unroll = Unroll;
  progress("emit");
  llvm::Expected<std::vector<emit::File>> emitted = emit::emit(*a.m, a.r, a.plan, eo);
  if (!emitted) {
    llvm::handleAllErrors(
        emitted.takeError(),
        [&](const fx::FindingsError &fe) {
          report::Input in{*a.m, a.r, a.plan, fe.diags, rounding, parsed.getSourcePathList()};
          report::text(in, errs(), false);
        },
        [&](const llvm::ErrorInfoBase &e) { errs() << "fxscale: " << g_cmd << ": " << e.message() << "\n"; });
    return 2;
  }
  const std::vector<emit::File> &files = *emitted;
  if (verifying) {
    verify::Options vo;
    vo.trials = Trials;
    vo.seed = Seed;
    vo.cc = CC;
    vo.inputs_csv = InputsCsv;
    vo.runtime_dir = driver::runtime_dir();
    vo.cxx = CXX;
    vo.ubsan = !NoUbsan;
    vo.annotations_dir = driver::annotations_dir();
    vo.sources = parsed.getSourcePathList();
    for (const std::string &f : vo.sources)
      vo.source_flags.push_back(reference_flags(parsed.getCompilations(), f));
    vo.progress = progress;
    llvm::Expected<verify::Report> ran = verify::run({a.m.get(), a.r, a.plan, a.pricing}, files, vo);
    if (!ran) {
      errs() << "fxscale verify: " << toString(ran.takeError()) << "\n";
      return 2;
    }
    verify::Report &vr = *ran;
    vr.target = target.name;
    vr.target_path = target.path;
    vr.rounding = target.truncate ? "truncate" : "nearest";
    const std::string body = Format == "json" ? verify::json(vr) : verify::text(vr);
    if (Out.empty())
      outs() << body;
    else if (!driver::write_report(Out, body, read_by(parsed, a)))
      return 2;
    return vr.clean() ? 0 : 1;
  }
  std::vector<driver::OutFile> out;
  for (const emit::File &f : files)
    out.push_back({f.name, f.text});
  if (!driver::write_dir(Out, out))
    return 2;
  // The warnings the code was written with, as a compiler gives them (an emit run alone
  // said nothing of an addend losing bits or a range assumed).
  if (warnings > 0)
    print_findings(a, rounding, parsed.getSourcePathList());
  outs() << "fxscale: wrote " << files.size() << " files to " << Out
         << (warnings ? " (with " + std::to_string(warnings) + " warning(s), listed above)" : std::string()) << "\n";
  return 0;
}

// analyze: the report in its format, the baseline's comparison, the exit status.
int write_analysis(driver::Analysis &a, ct::CommonOptionsParser &parsed, scale::Rounding rounding) {
  const fx::DiagList &diags = a.diags;
  report::Input in{*a.m, a.r, a.plan, diags, rounding, parsed.getSourcePathList()};
  std::string body;
  if (Format == "json")
    body = report::json(in);
  else if (Format == "sarif")
    body = report::sarif(in);
  else if (Format == "table")
    body = report::table(in);
  // The baseline first: a bad one is exit 2 before any output file is written.
  int baseline_status = -1;
  if (!Baseline.empty()) {
    baseline_status = compare_baseline(Format == "json" ? body : report::json(in), read_by(parsed, a),
                                       Out.empty() && Format != "text");
    if (baseline_status == 2)
      return 2;
  }
  if (Format == "text") {
    if (Out.empty()) {
      report::text(in, errs(), sys::Process::StandardErrHasColors());
    } else {
      std::string s;
      raw_string_ostream os(s);
      report::text(in, os, false);
      os.flush();
      if (!driver::write_report(Out, s, read_by(parsed, a)))
        return 2;
    }
  } else if (Out.empty()) {
    outs() << body;
  } else if (!driver::write_report(Out, body, read_by(parsed, a))) {
    return 2;
  }
  // The table holds values only: its findings (which set the exit status) go to stderr as text.
  if (Format == "table")
    report::text(in, errs(), sys::Process::StandardErrHasColors());
  int errors = 0, findings = 0;
  for (const fx::Diag &d : diags.items) {
    if (d.suppressed)
      continue;
    errors += d.severity == fx::Severity::Error;
    findings += d.severity != fx::Severity::Note;
  }
  return errors > 0 || (Werror && findings > 0) || baseline_status == 1 ? 1 : 0;
}

int main(int argc, const char **argv) {
  if (argc < 2)
    return usage("no command");
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h") {
    outs() << "fxscale " FX_VERSION ": automatic fixed-point scaling of annotated float C++\n"
              "commands:\n  analyze   ranges, prices, findings (fxscale analyze --help)\n"
              "  emit      scaled C99 and its price sheet: fxscale emit FILE... -o DIR [--target NAME] -- FLAGS\n"
              "  verify    the emitted code against the float original: fxscale verify FILE... [--trials N] -- FLAGS\n"
              "  diff      what moved between two analyze JSON reports: fxscale diff OLD.json NEW.json\n"
              "  cost      machine time of emitted code under a target: fxscale cost FILE.c... [--target NAME]\n"
              "  report    one self-contained HTML file from an analysis: fxscale report ANALYSIS.json -o OUT.html\n"
              "options:\n  --version print the version\n";
    return 0;
  }
  if (cmd == "--version" || cmd == "version") {
    outs() << "fxscale " FX_VERSION "\n";
    return 0;
  }
  if (cmd == "diff")
    return run_diff(argc, argv);
  if (cmd == "cost")
    return run_cost(argc, argv);
  if (cmd == "report")
    return run_report(argc, argv);
  if (cmd != "analyze" && cmd != "emit" && cmd != "verify")
    return usage(("unknown command '" + cmd + "'").c_str());
  const bool verifying = cmd == "verify";
  const bool emitting = cmd == "emit" || verifying;
  g_cmd = cmd;
  const std::string prog = "fxscale " + cmd; // so --help says "USAGE: fxscale emit [options] ..."
  std::vector<const char *> args{prog.c_str()};
  for (int i = 2; i < argc; ++i)
    args.push_back(argv[i]);
  int n = static_cast<int>(args.size());
  auto parsed = ct::CommonOptionsParser::create(n, args.data(), Cat, cl::OneOrMore,
                                                cmd == "emit"
                                                    ? "fxscale emit: scaled C99, its headers (the target interface) and the "
                                                      "price sheet, written into -o DIR\n"
                                                    : cmd == "verify"
                                                          ? "fxscale verify: the emitted code against the float original "
                                                            "on inputs drawn inside the annotations\n"
                                                          : "fxscale analyze: ranges, prices and findings; --baseline, "
                                                            "--accept, --lock for re-scaling\n");
  if (!parsed) {
    errs() << toString(parsed.takeError()) << "\n";
    return 2;
  }
  scale::Rounding rounding = scale::Rounding::Nearest;
  driver::Target target;
  if (const int status = check_options(cmd, verifying, emitting, rounding, target); status >= 0)
    return status;
  driver::Config cfg = analysis_config(rounding);
  if (std::string err; !Lock.empty() && !report::read_locks(Lock, parsed->getSourcePathList(), cfg.locks, err))
    return errs() << "fxscale: error: --lock" << err << "\n", 2;
  const bool dump_ir = DumpIR.getNumOccurrences() > 0;
  if (dump_ir && !DumpIR.empty() && DumpIR != "located")
    return usage(("--dump-ir=" + DumpIR + ": the only form is 'located'").c_str());
  // An IR file (ir/Parser.h) in place of the C++ sources: one, alone.
  const std::vector<std::string> &srcs = parsed->getSourcePathList();
  for (const std::string &f : srcs) // before the compiler's own chain of messages about it
    if (!llvm::sys::fs::is_regular_file(f)) {
      errs() << "fxscale: '" << f << "': " << (llvm::sys::fs::exists(f) ? "not a regular file" : "no such file")
             << "\n";
      return 2;
    }
  int ir_files = 0;
  for (const std::string &f : srcs)
    ir_files += llvm::StringRef(f).endswith(".fxir");
  if (ir_files > 0 && srcs.size() > 1)
    return usage("an IR file (.fxir) is analysed alone, not with other files");
  if (ir_files > 0 && verifying)
    return usage("verify runs the compiled C++ original beside the emitted code: give the sources, not an IR file");
  auto a = ir_files > 0 ? driver::analyse_ir(srcs[0], cfg, dump_ir)
                        : driver::analyse(parsed->getCompilations(), srcs, cfg, dump_ir);
  switch (a->status) {
  case driver::Status::ParseError:
  case driver::Status::NoKernel:
    errs() << "fxscale: " << a->error << "\n";
    return 2;
  case driver::Status::InputError: {
    report::Input in{*a->m, a->r, a->plan, a->diags, rounding, parsed->getSourcePathList()};
    report::text(in, errs(), sys::Process::StandardErrHasColors());
    // SARIF consumers (code scanning) get the errors as results, also on exit 2; the other
    // formats describe an analysis, and there was none.
    if (Format == "sarif" && !emitting) {
      const std::string body = report::sarif(in);
      if (Out.empty())
        outs() << body;
      else
        driver::write_report(Out, body, read_by(*parsed, *a));
    }
    return 2;
  }
  case driver::Status::Ok: break;
  }
  if (dump_ir) {
    ir::PrintOptions po;
    po.locations = DumpIR == "located";
    outs() << ir::print(*a->m, po);
    return 0;
  }
  if (emitting)
    return emit_code(*a, *parsed, target, rounding, verifying, ir_files > 0);
  return write_analysis(*a, *parsed, rounding);
}
