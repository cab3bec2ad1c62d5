// values_test.cpp: value identity (ir/Values.h), asked by role, never rebuilt from names.
#include "ir/Values.h"
#include "support.h"

#include <gtest/gtest.h>

namespace {

const char *kCode = R"(
struct Inner { double x FX_RANGE(-1, 1); double w[2][3] FX_RANGE(-2, 2); };
struct Outer { Inner a; Inner b[2]; int n FX_RANGE(0, 9); };
static const double kTable[3] = {0.5, 0.25, 0.125};
double helper(double v FX_RANGE(-1, 1)) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i)
    s = s + v * kTable[i];
  return s;
}
FX_KERNEL void step(Outer &out, const Outer &in, const double (&g)[2] FX_RANGE(-1, 1)) {
  out.a.x = helper(in.a.x) * 0.5;
  out.b[1].w[1][2] = in.b[0].w[0][1] * 0.25 + g[1] * 0.1;
}
FX_KERNEL double norm(const Inner &v) { return v.x * v.x; }
)";

const fx::ir::Function *fn(const fx::ir::Module &m, const std::string &name) {
  for (auto &f : m.functions)
    if (f->name == name)
      return f.get();
  return nullptr;
}

const fx::ir::StructType *st(const fx::ir::Module &m, const std::string &name) {
  for (auto &s : m.structs)
    if (s->name == name)
      return s.get();
  return nullptr;
}

TEST(Values, AStructFieldIsOneValueInEveryRole) {
  auto a = fxtest::analyse(kCode);
  ASSERT_TRUE(a->ok);
  const fx::ir::Values &v = a->m->values();
  const fx::ir::Function *step = fn(*a->m, "step");
  const fx::ir::StructType *inner = st(*a->m, "Inner"), *outer = st(*a->m, "Outer");
  ASSERT_TRUE(step && inner && outer);
  const fx::ir::Var *out = step->params[0], *in = step->params[1];
  // Inner has 7 cells: x, then w[0][0] .. w[1][2]; Outer: a (7), b[0] (7), b[1] (7), n.
  for (int64_t c = 0; c < outer->fields.back().offset + 1; ++c)
    EXPECT_EQ(v.cell(out, c), v.cell(in, c)) << c; // the output and the input: one type, one value
  EXPECT_EQ(v.cell(out, 0), v.field(inner, 0, 0));        // Outer.a.x is Inner::x
  EXPECT_EQ(v.cell(out, 7), v.field(inner, 0, 0));        // Outer.b[0].x too
  EXPECT_EQ(v.cell(out, 14 + 1 + 5), v.field(inner, 1, 5)); // Outer.b[1].w[1][2]
  EXPECT_EQ(v.info(v.field(inner, 1, 5)).name, "Inner::w[1][2]");
  EXPECT_EQ(v.info(v.cell(out, 21)).name, "Outer::n");
  EXPECT_EQ(v.info(v.cell(out, 21)).scalar, fx::ir::Scalar::Int);
  EXPECT_EQ(v.field(outer, 1, 7 + 1), v.field(inner, 1, 0)); // a field of struct type holds Inner's values
}

TEST(Values, ParametersGlobalsAndResults) {
  auto a = fxtest::analyse(kCode);
  ASSERT_TRUE(a->ok);
  const fx::ir::Values &v = a->m->values();
  const fx::ir::Function *step = fn(*a->m, "step"), *helper = fn(*a->m, "helper"), *norm = fn(*a->m, "norm");
  ASSERT_TRUE(step && helper && norm);
  EXPECT_EQ(v.result(step), -1); // void
  const int r = v.result(norm);
  ASSERT_GE(r, 0);
  EXPECT_TRUE(v.info(r).result);
  EXPECT_EQ(v.info(r).name, "norm::return");
  EXPECT_NE(v.result(helper), r);
  EXPECT_EQ(v.info(v.cell(step->params[2], 1)).name, "step::g[1]");
  EXPECT_EQ(v.info(v.cell(helper->params[0], 0)).name, "helper::v");
  ASSERT_EQ(a->m->globals.size(), 1u);
  EXPECT_TRUE(v.info(v.cell(a->m->globals[0], 2)).global);
  EXPECT_EQ(v.cell(step->params[2], 2), -1); // past the array
  // names round-trip (names from outside: CSV headers, accepted reports)
  for (int id = 0; id < v.size(); ++id)
    EXPECT_EQ(v.find(v.info(id).name), id) << v.info(id).name;
  EXPECT_EQ(v.find("step::nothing"), -1);
}

TEST(Values, TheAnalysisKeysValuesByIdentity) {
  auto a = fxtest::analyse(kCode);
  ASSERT_TRUE(a->ok);
  const fx::ir::Values &v = a->m->values();
  // every analysed value carries its identity, and the key of that identity is itself
  for (size_t k = 0; k < a->r.values.size(); ++k) {
    ASSERT_GE(a->r.values[k].value, 0);
    EXPECT_EQ(a->r.key(a->r.values[k].value), static_cast<int>(k));
    EXPECT_EQ(a->r.values[k].name, v.info(a->r.values[k].value).name);
  }
  // a field no kernel touches has no key; one that the kernels write has its range
  const fx::ir::StructType *inner = st(*a->m, "Inner");
  EXPECT_EQ(a->r.key(v.field(inner, 1, 0)) >= 0 && a->r.values[a->r.key(v.field(inner, 1, 0))].seen, false);
  const int x = a->r.key(v.field(inner, 0, 0));
  ASSERT_GE(x, 0);
  EXPECT_TRUE(a->r.values[x].seen);
  EXPECT_EQ(a->r.values[x].range.lo, -1);
  EXPECT_EQ(a->r.values[x].range.hi, 1);
}

} // namespace
