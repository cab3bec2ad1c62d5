// box_search_test.cpp: the box search of vs-ranges (bench/box_search.h) finds real maxima,
// never reports a witness from a call that violates an fx::range assumption, and searches
// around seeds where random points of the box are all rejected.
#include "box_search.h"
#include "ir/Values.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace {

struct Source {
  std::string path;
  explicit Source(const std::string &code) {
    char tmpl[] = "/tmp/fxbox_XXXXXX.cpp";
    const int fd = ::mkstemps(tmpl, 4);
    path = tmpl;
    ::close(fd);
    std::ofstream(path) << code;
  }
  ~Source() { std::remove(path.c_str()); }
};

const char *kCode = R"(#include "fx/annotate.h"
struct In {
  double x FX_RANGE(-2.0, 3.0);
  double y FX_RANGE(-1.0, 4.0);
};
struct Out {
  double p FX_RANGE(-100.0, 100.0);
  double d FX_RANGE(-100.0, 100.0);
};
FX_KERNEL void corner(const In &in, Out &o) { o.p = in.x * in.y; }
FX_KERNEL void assumed(const In &in, Out &o) {
  const double t = fx::range(in.x - in.y, -0.001, 0.001);
  o.d = t * 1000.0 + in.x;
}
)";

// kCode, analysed by the real pipeline.
class BoxSearch : public ::testing::Test {
protected:
  void SetUp() override {
    a = fx::driver::analyse({src.path}, {"-std=c++17"}, fx::driver::Config{});
    ASSERT_EQ(a->status, fx::driver::Status::Ok) << a->error;
  }
  int key(const std::string &n) const {
    return a->r.key(a->m->values().find(n));
  }
  Source src{kCode};
  std::unique_ptr<fx::driver::Analysis> a;
};

TEST_F(BoxSearch, FindsTheCornerOfAProduct) {
  boxsearch::Options o;
  o.max_calls = 2000;
  o.random_points = 50;
  const boxsearch::Result r = boxsearch::search(*a, o);
  const int p = key("Out::p");
  ASSERT_GE(p, 0);
  ASSERT_TRUE(r.seen[p]);
  // |x y| peaks at x = 3, y = 4; the static range of p is [-8, 12] by intervals.
  EXPECT_EQ(r.max_mag[p], 12.0);
  EXPECT_LE(r.max_mag[p], a->r.values[p].range.mag());
}

TEST_F(BoxSearch, DiscardsCallsThatViolateAnAssumption) {
  boxsearch::Options o;
  o.max_calls = 3000;
  const boxsearch::Result r = boxsearch::search(*a, o);
  long rejected = 0;
  for (const auto &k : r.kernels)
    if (k.name == "assumed")
      rejected = k.rejected;
  EXPECT_GT(rejected, 0);
  // Accepted calls have |x - y| <= 0.001, so |d| <= 1 + 3 (x <= 3): never the 1000 a
  // violating call reaches (x - y up to 4).
  const int d = key("Out::d");
  ASSERT_GE(d, 0);
  if (r.seen[d]) {
    EXPECT_LE(r.max_mag[d], 4.0 + 1e-9);
  }
}

TEST_F(BoxSearch, SearchesAroundSeeds) {
  boxsearch::Options o;
  o.max_calls = 400;
  o.random_points = 0;
  o.seeds.push_back({{{"In", {2.5, 2.5}}}});
  const boxsearch::Result r = boxsearch::search(*a, o);
  const int d = key("Out::d");
  ASSERT_GE(d, 0);
  ASSERT_TRUE(r.seen[d]);
  EXPECT_GE(r.max_mag[d], 2.5);
  EXPECT_LE(r.max_mag[d], 4.0 + 1e-9);
  for (const auto &k : r.kernels)
    EXPECT_EQ(k.seeded, 1) << k.name;
}

} // namespace
