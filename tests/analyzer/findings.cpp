// Every finding ID has its page (docs/findings/<id>.md, listed in its README), and each
// page's example prints what the page shows, and each page names its finding's goldens
// (tests/analyzer/findings/<id>.cpp first, then every test that checks a message with the ID):
// the documentation is held to the tool and to the tests.
// RUN: rm -rf %t && python3 %S/../tools/check_findings_docs.py %fxscale %fx_include/.. %t | FileCheck %s
// CHECK: fx-precision-loss: page, 3 message(s) checked against the tool
// CHECK: fx-lock-moved: page, 2 message(s) checked against its tests
// CHECK: 10 findings, 0 problem(s)
