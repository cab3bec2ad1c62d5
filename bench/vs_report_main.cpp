// vs_report_main.cpp: the measured inputs of the VS algorithm's HTML report
// (reports/vs-report.html, written by `fxscale report` in the main job):
//   DIR/observed.csv  every value's observed range over one 600 s flight (20′, with noise):
//                     fxscale's interpreter of the split estimator's IR, in float
//   DIR/series.csv    the emitted fixed-point code against the compiled float code on the same
//                     flight, stepped side by side: per estimation cycle, the largest
//                     |x̂_fixed − x̂_float| over the four gyros of each parameter group
//
//   vs-report-data --out-dir DIR
#include "vs_fixed.h"
#include "ir/Values.h"

#include <algorithm>
#include "vs_fx.h"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace {

// Two implementations stepped on the same inputs; after each estimation cycle the gap of
// their estimates is recorded (the simulation drives the pair as one implementation).
class SideBySide : public vssim::Impl {
public:
  SideBySide(std::unique_ptr<vssim::Impl> flt, std::unique_ptr<vssim::Impl> fix, std::ofstream &out)
      : flt_(std::move(flt)), fix_(std::move(fix)), out_(out) {}
  void start(const vs::VsConfig &cfg) override {
    flt_->start(cfg);
    fix_->start(cfg);
  }
  int step(const vs::VsInput &in) override {
    const int done = flt_->step(in);
    fix_->step(in);
    if (flt_->cycles() == seen_)
      return done;
    seen_ = flt_->cycles();
    const vs::VsParams a = flt_->estimate(), b = fix_->estimate();
    double g[4] = {0, 0, 0, 0};
    for (int k = 0; k < vs::kGyros; ++k) {
      g[0] = std::fmax(g[0], std::fabs(a.alpha[k] - b.alpha[k]) / vs::kArcsec);
      g[1] = std::fmax(g[1], std::fabs(a.beta[k] - b.beta[k]) / vs::kArcsec);
      g[2] = std::fmax(g[2], 100.0 * std::fabs(a.delta[k] - b.delta[k]));
      g[3] = std::fmax(g[3], std::fabs(a.eps[k] - b.eps[k]) / vs::kArcsec);
    }
    char line[160];
    std::snprintf(line, sizeof line, "%.6g,%.6g,%.6g,%.6g,%.6g\n", seen_ * vs::kTcycle, g[0], g[1], g[2], g[3]);
    out_ << line;
    return done;
  }
  vs::VsParams estimate() const override { return flt_->estimate(); }
  vs::VsParams calibration() const override { return flt_->calibration(); }
  void output(vs::VsOutput &out) const override { flt_->output(out); }
  double sigma_ratio(int i) const override { return flt_->sigma_ratio(i); }
  int cycles() const override { return flt_->cycles(); }

private:
  std::unique_ptr<vssim::Impl> flt_, fix_;
  std::ofstream &out_;
  int seen_ = 0;
};

} // namespace

int main(int argc, char **argv) {
  std::string dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out-dir" && i + 1 < argc)
      dir = argv[++i];
    else {
      std::fprintf(stderr, "usage: vs-report-data --out-dir DIR\n");
      return 2;
    }
  }
  if (dir.empty()) {
    std::fprintf(stderr, "usage: vs-report-data --out-dir DIR\n");
    return 2;
  }
  const vssim::Truth truth = vssim::make_truth(vssim::Trajectory(600.0));
  vssim::SimOptions so;
  so.error_case = vssim::Case::Arcmin20;
  so.noise = true;
  so.runs = 1;
  so.progress = false;

  // observed ranges: the IR in float, one flight
  auto a = vsfx::analyse_vs(vssim::Estimator::Split);
  if (!a || !a->m) {
    std::fprintf(stderr, "vs-report-data: the VS sources do not analyse\n");
    return 2;
  }
  vsfx::Observations obs;
  {
    vsfx::IrImpl impl(*a, vssim::Estimator::Split, fx::exec::Mode::Float, &obs);
    vssim::run_one(truth, so, 0, impl);
  }
  std::ofstream o(dir + "/observed.csv");
  o.precision(17);
  o << "name,lo,hi\n";
  std::vector<std::pair<std::string, int>> by_name; // every analysed value, in name order
  for (size_t key = 0; key < a->r.values.size(); ++key)
    by_name.push_back({a->r.values[key].name, static_cast<int>(key)});
  std::sort(by_name.begin(), by_name.end());
  for (const auto &[name, key] : by_name)
    if (static_cast<size_t>(key) < obs.keys.size() && obs.keys[key].seen)
      o << name << "," << obs.keys[key].lo << "," << obs.keys[key].hi << "\n";
  // fixed against float over the flight
  std::ofstream s(dir + "/series.csv");
  s << "t (s),alpha (arcsec),beta (arcsec),delta (%),eps (arcsec/s)\n";
  {
    SideBySide pair(vssim::make_compiled(vssim::Estimator::Split), vsfixed::make_fixed(), s);
    vssim::run_one(truth, so, 0, pair);
  }
  if (!o || !s) {
    std::fprintf(stderr, "vs-report-data: cannot write into %s\n", dir.c_str());
    return 2;
  }
  std::printf("wrote %s/observed.csv, %s/series.csv\n", dir.c_str(), dir.c_str());
  return 0;
}
