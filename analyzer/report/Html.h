// Html.h: `fxscale report`: one self-contained HTML file to look at (no script, no network:
// inline CSS and SVG only), from files other commands wrote.
//
//   the analysis (analyze --format json)    per value: static range, price and error bound,
//                                           bars on a log2 scale (the bits from the price to
//                                           the largest magnitude); findings with source lines
//   --baseline (an older analyze JSON)      the diff: what moved since (report::diff)
//   --observed CSV (name,lo,hi)             observed ranges of a run, drawn on the same bars
//   --cost (fxscale cost --format json)     machine time per function as bars against its
//     with --frame FUNCTION=SECONDS         frame budget
//   --series CSV (x,column...)              curves over x (e.g. the fixed-versus-float error
//                                           of estimates over flight time), log scale
//
// Every section has an id (values, findings, diff, budget, series) and every value row the
// attribute data-value="<name>", so a test can find them in the rendered DOM.
#ifndef FX_REPORT_HTML_H
#define FX_REPORT_HTML_H

#include "report/Diff.h"

#include <map>
#include <string>
#include <vector>

namespace fx::report {

struct HtmlInput {
  std::string title = "fxscale report";
  Run run;
  bool have_baseline = false;
  Run baseline;
  std::map<std::string, std::pair<double, double>> observed; // value name -> [lo, hi]
  std::string observed_source;                               // where they came from
  struct Budget {
    std::string name;
    double cycles = 0, frame_s = 0;
  };
  std::vector<Budget> budgets;
  std::string cost_target;
  double clock_hz = 0;
  std::vector<std::string> series_columns; // x first
  std::vector<std::vector<double>> series_rows;
  std::string series_title;
};

// Readers of the optional inputs: false and `error` naming FILE:LINE[:COL] on bad input.
bool read_observed_csv(const std::string &path, HtmlInput &in, std::string &error);
bool read_series_csv(const std::string &path, HtmlInput &in, std::string &error);
// fxscale cost --format json, and the frames (function -> seconds) to draw it against.
bool read_cost_json(const std::string &path, const std::map<std::string, double> &frames, HtmlInput &in,
                    std::string &error);

std::string html(const HtmlInput &in);

// The generator mark in every report's head: how `-o` knows a file is a report fxscale wrote
// (driver/Output.h replaces no other file).
inline constexpr const char *kHtmlGenerator = "<meta name=\"generator\" content=\"fxscale";

} // namespace fx::report

#endif
