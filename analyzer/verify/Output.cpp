// Output.cpp: verify's report as text (a table per kernel, then what it found) and as
// JSON (see Verify.h).
#include "verify/Verify.h"

#include <llvm/Support/JSON.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace fx::verify {

std::string text(const Report &r) {
  std::ostringstream o;
  o << "| kernel | trials | values compared | above bound | largest diff / bound | largest diff (LSB) | "
       "largest fixed − float | outside static range | overflows | fx::range violated (fixed / float; float: fx::assume too) | "
       "trials rejected (inputs break an fx::range or fx::assume; with FX_DRAW, also those it moved outside an annotation) | "
       "original vs IR | UBSan |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  char buf[64];
  auto g = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return std::string(buf);
  };
  for (const KernelReport &k : r.kernels) {
    if (!k.skipped.empty()) {
      o << "| `" << k.name << "` | not run: " << k.skipped << " | | | | | | | | | | | |\n";
      continue;
    }
    o << "| `" << k.name << "` | " << k.trials << " | " << k.compared << " | " << k.above_bound << " | "
      << g(k.worst_ratio) << (k.worst_ratio_cell.empty() ? "" : " (`" + k.worst_ratio_cell + "`)") << " | "
      << g(k.worst_lsb) << (k.worst_lsb_cell.empty() || k.worst_lsb == 0 ? "" : " (`" + k.worst_lsb_cell + "`)") << " | "
      << g(k.worst_float_diff) << " | " << k.outside_range << " | " << k.overflows
      << " | " << k.assume_fixed << " / " << k.assume_float << " | " << k.assume_trials + k.draw_rejected << " | "
      << (k.reference == "compiled" ? (k.lowering_mismatch ? std::to_string(k.lowering_mismatch) + " differ (`" +
                                                                  k.worst_lowering_cell + "`, " + g(k.worst_lowering) + ")"
                                                            : std::string("same"))
                                    : std::string("not compiled"))
      << " | " << (k.ub ? k.ub_note : std::string("clean")) << " |\n";
  }
  for (const KernelReport &k : r.kernels) {
    if (!k.outside_note.empty())
      o << "`" << k.name << "`: first value outside its static range: " << k.outside_note << "\n";
    if (!k.overflow_at.empty())
      o << "`" << k.name << "`: first overflow at " << k.overflow_at << "\n";
    if (!k.assume_at.empty())
      o << "`" << k.name << "`: the emitted code first broke an fx::range at " << k.assume_at << "\n";
  }
  for (const KernelReport &k : r.kernels)
    if (!k.draw.empty())
      o << "`" << k.name << "`: inputs drawn through `" << k.draw << "` (FX_DRAW); " << k.draw_rejected
        << " trials rejected (the draw function left an annotation)\n";
  long checked = 0, exact = 0;
  for (const KernelReport &k : r.kernels) {
    checked += k.ops_checked;
    exact += k.ops_exact ? k.ops_checked : 0;
    if (k.ops_outside)
      o << "`" << k.name << "`: operation counts of " << k.ops_outside << " of " << k.ops_checked
        << " calls outside what fxscale cost derives from the emitted code (first: " << k.ops_note << ")\n";
  }
  if (!r.ops_unchecked.empty())
    o << "operation counts: not checked (" << r.ops_unchecked << ")\n";
  if (checked)
    o << "operation counts: the runtime calls of " << checked << " calls (instrumented build) against fxscale cost: "
      << (std::all_of(r.kernels.begin(), r.kernels.end(), [](const KernelReport &k) { return k.ops_outside == 0; })
              ? std::string("all within its bounds")
              : std::string("OUTSIDE for some"))
      << " (" << exact << " of them of branch-free kernels, checked for equality)\n";
  long rejected = 0;
  for (const KernelReport &k : r.kernels)
    rejected += k.assume_trials;
  std::string unrun;
  int n_unrun = 0;
  for (const KernelReport &k : r.kernels)
    if (k.unverifiable) {
      unrun += std::string(n_unrun++ ? ", " : "") + k.name + " (" + k.skipped + ")";
    }
  if (n_unrun)
    o << n_unrun << " kernel(s) not run, so their emitted code is not checked: " << unrun << "\n";
  // Why it failed, by kernel, in the table's words (rejected trials are a failure only where they are
  // nearly all: KernelReport::thin).
  std::string why;
  for (const KernelReport &k : r.kernels) {
    std::string w;
    auto add = [&](bool on, const std::string &what) {
      if (on)
        w += (w.empty() ? "" : ", ") + what;
    };
    add(k.above_bound > 0, std::to_string(k.above_bound) + " value(s) above their bound");
    add(k.outside_range > 0, std::to_string(k.outside_range) + " outside their static range");
    add(k.overflows > 0, std::to_string(k.overflows) + " overflow(s)");
    add(k.assume_fixed > 0, "the emitted code broke an fx::range " + std::to_string(k.assume_fixed) + " time(s)");
    add(k.lowering_mismatch > 0, "the original and the IR differ on " + std::to_string(k.lowering_mismatch) + " value(s)");
    add(k.ub, "UBSan");
    add(k.ops_outside > 0, "operation counts outside fxscale cost's bounds");
    add(k.unverifiable, "not run");
    add(k.thin() && k.compared_trials() == 0, "every trial rejected");
    add(k.thin() && k.compared_trials() > 0,
        "compared on " + std::to_string(k.compared_trials()) + " of " + std::to_string(k.trials) +
            " trials, the rest rejected (an fx::range or fx::assume false on most of the annotated inputs: "
            "narrow the annotations, or draw inputs that keep it with FX_DRAW)");
    if (!w.empty())
      why += (why.empty() ? "" : "; ") + k.name + ": " + w;
  }
  if (!r.target.empty())
    o << "target: " << r.target << " (" << r.target_path << "), rounding " << r.rounding << "\n";
  o << (r.clean() ? "verify: clean" : "verify: FAILED (" + why + ")")
    << (rejected ? std::string(r.clean() ? " (" : "; ") + std::to_string(rejected) +
                       " trials rejected: their inputs break an fx::range or fx::assume" + (r.clean() ? ")" : "")
                 : std::string())
    << "\n";
  return o.str();
}

std::string json(const Report &r) {
  namespace js = llvm::json;
  js::Array ks;
  for (const KernelReport &k : r.kernels) {
    js::Object o{{"name", k.name}};
    if (!k.skipped.empty()) {
      o["skipped"] = k.skipped;
      o["unverifiable"] = k.unverifiable;
    } else {
      o["trials"] = static_cast<int64_t>(k.trials);
      o["compared"] = static_cast<int64_t>(k.compared);
      o["above_bound"] = static_cast<int64_t>(k.above_bound);
      if (!k.draw.empty()) {
        o["draw"] = k.draw;
        o["draw_rejected"] = static_cast<int64_t>(k.draw_rejected);
      }
      o["worst_diff_over_bound"] = std::isfinite(k.worst_ratio) ? js::Value(k.worst_ratio) : js::Value("inf");
      o["worst_diff_over_bound_value"] = k.worst_ratio_cell;
      o["worst_diff_lsb"] = k.worst_lsb;
      o["worst_diff_lsb_value"] = k.worst_lsb_cell;
      o["worst_fixed_minus_float"] = k.worst_float_diff;
      o["outside_static_range"] = static_cast<int64_t>(k.outside_range);
      o["overflows"] = static_cast<int64_t>(k.overflows);
      if (!k.outside_note.empty())
        o["first_outside_static_range"] = k.outside_note;
      if (!k.overflow_at.empty())
        o["first_overflow_at"] = k.overflow_at;
      if (!k.assume_at.empty())
        o["first_violation_at"] = k.assume_at;
      o["assumptions_violated_fixed"] = static_cast<int64_t>(k.assume_fixed);
      o["assumptions_violated_float"] = static_cast<int64_t>(k.assume_float);
      o["trials_outside_assumptions"] = static_cast<int64_t>(k.assume_trials);
      o["reference"] = k.reference;
      o["original_vs_ir_mismatches"] = static_cast<int64_t>(k.lowering_mismatch);
      o["ubsan_trapped"] = k.ub;
      o["op_counts_checked"] = static_cast<int64_t>(k.ops_checked);
      o["op_counts_outside_cost"] = static_cast<int64_t>(k.ops_outside);
      if (!k.ops_note.empty())
        o["op_counts_note"] = k.ops_note;
    }
    ks.push_back(std::move(o));
  }
  // "ok": the verification ran (a report exists only then; kept for readers of earlier reports)
  js::Object top{{"tool", "fxscale verify"}, {"ok", true}, {"clean", r.clean()}, {"kernels", std::move(ks)}};
  if (!r.ops_unchecked.empty())
    top["op_counts_unchecked"] = r.ops_unchecked;
  if (!r.target.empty()) {
    top["target"] = r.target;
    top["rounding"] = r.rounding;
  }
  std::string s;
  llvm::raw_string_ostream os(s);
  os << llvm::formatv("{0:2}", js::Value(std::move(top))) << "\n";
  os.flush();
  return s;
}

} // namespace fx::verify
