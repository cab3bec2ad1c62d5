// ops_test.cpp: the operation table (ir/Ops.def) and the IR the frontend lowers agree: every
// node has the table's number of operands, every math function lowers to its operation, and
// each name is the printer's.
#include "ir/IR.h"
#include "support.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

TEST(Ops, EveryLoweredNodeHasItsTablesArity) {
  auto a = fxtest::analyse(R"(
    double twice(double v FX_RANGE(-1, 1)) { return v + v; }
    FX_KERNEL double k(double x FX_RANGE(0.5, 0.9), double y FX_RANGE(-0.5, 0.5), int n FX_RANGE(0, 3)) {
      double s = sin(x) + cos(y) + sqrt(x) + fabs(y) + fmin(x, y) + fmax(x, y) + atan2(y, x) +
                 asin(y) + acos(y) + exp(y) + log(x) + std::abs(y);
      double t = -s / 3.0 * 0.5 - 1.0;
      bool c = (x < y || x <= y) && !(x > y) && x >= 0.0 && x != y && !(y == 0.25);
      double u = c ? fx::range(t, -20.0, 20.0) : twice(y);
      return u + static_cast<double>(n) + static_cast<int>(x * 2.0);
    }
  )");
  ASSERT_TRUE(a->ok) << a->diags.items.size();
  std::set<fx::ir::Op> seen;
  for (int i = 0; i < a->m->expr_count(); ++i) {
    const fx::ir::Expr *e = a->m->expr(i);
    const fx::ir::OpInfo &oi = fx::ir::op_info(e->op);
    seen.insert(e->op);
    if (oi.arity >= 0) {
      EXPECT_EQ(static_cast<int>(e->args.size()), oi.arity) << oi.name;
    }
  }
  // every operation of the table occurs
  for (int i = 0; i < fx::ir::kOpCount; ++i)
    EXPECT_TRUE(seen.count(static_cast<fx::ir::Op>(i))) << fx::ir::op_info(static_cast<fx::ir::Op>(i)).name;
  // the textual IR names each operation as the table does
  const std::string ir = fx::ir::print(*a->m);
  for (fx::ir::Op op : {fx::ir::Op::Atan2, fx::ir::Op::Asin, fx::ir::Op::Select, fx::ir::Op::Assume})
    EXPECT_NE(ir.find(fx::ir::op_name(op)), std::string::npos) << fx::ir::op_name(op);
}

TEST(Ops, MathOperationsNameTheirSourceAndRuntime) {
  std::set<std::string> names;
  for (int i = 0; i < fx::ir::kOpCount; ++i) {
    const fx::ir::OpInfo &oi = fx::ir::op_info(static_cast<fx::ir::Op>(i));
    EXPECT_TRUE(names.insert(oi.name).second) << oi.name; // names are unique
    EXPECT_EQ(oi.kind == fx::ir::OpKind::Math, std::string(oi.source) != "") << oi.name;
    if (std::string(oi.runtime) != "") {
      EXPECT_EQ(std::string(oi.runtime).rfind("fx_", 0), 0u) << oi.name;
    }
  }
}

} // namespace
