// Every finding ID has its page (docs/findings/<id>.md, listed in its README), and each
// page's example prints what the page shows: the documentation is held to the tool.
// RUN: rm -rf %t && python3 %S/../tools/check_findings_docs.py %fxscale %fx_include/.. %t | FileCheck %s
// CHECK: fx-precision-loss: page, 3 message(s) checked against the tool
// CHECK: fx-lock-moved: page, 1 message(s) checked against its tests
// CHECK: 10 findings, 0 problem(s)
