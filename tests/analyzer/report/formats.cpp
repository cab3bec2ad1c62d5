// The report formats: JSON with the contract fields, SARIF 2.1.0, the price table, and
// -o writing a complete file. Both JSON documents must parse.
// RUN: %exitcode %fxscale analyze --format=json %s -o %t.json --
// RUN: python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['float_as_real'] is False" %t.json
// RUN: %exitcode %fxscale analyze --format=json %s -o %t.again.json -- && diff %t.json %t.again.json
// RUN: FileCheck %s --check-prefix=JSON < %t.json
// RUN: not %fxscale analyze --format=sarif %s -- > %t.sarif
// RUN: python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['version']=='2.1.0'; r=d['runs'][0]; assert r['tool']['driver']['name']=='fxscale'; assert all(x['ruleId'].startswith('fx-') for x in r['results']); dr=r['tool']['driver']; assert dr['version'] and 'informationUri' not in dr; loc=r['results'][0]['locations'][0]['physicalLocation']['artifactLocation']; assert r['originalUriBaseIds'][loc['uriBaseId']]['uri'].startswith('file:///'), loc; print(len(r['results']), 'results', dr['version'])" %t.sarif | FileCheck %s --check-prefix=SARIFPY
// RUN: FileCheck %s --check-prefix=SARIF < %t.sarif
// RUN: %exitcode %fxscale analyze --format=table %s -- | FileCheck %s --check-prefix=TABLE
// RUN: %exitcode %fxscale analyze --werror %s -- 2>&1 | FileCheck %s --check-prefix=WERROR
// RUN: %fxscale --version | FileCheck %s --check-prefix=VERSION
// RUN: python3 -c "import json,sys; print('json version', json.load(open(sys.argv[1]))['version'])" %t.json | FileCheck %s --check-prefix=VERSION
// VERSION: {{^(fxscale|json version) [0-9]+\.[0-9]+\.[0-9]+$}}
#include "fx/annotate.h"

struct S {
  double acc FX_RANGE(-1.0, 1.0);
};
FX_KERNEL double k(S &s, double x FX_RANGE(-1e-3, 1e-3)) {
  s.acc = s.acc + x;
  return s.acc;
}
// JSON: "diagnostics": [
// JSON:   "column": 9,
// JSON:   "file": "{{.*}}formats.cpp",
// JSON:   "id": "fx-refuted-range",
// JSON:   "line": 21,
// JSON:   "message": "'S::acc' leaves its annotation [-1, 1]: it is -1.001 when k is called with S::acc = -1, k::x = -0.001",
// JSON:   "severity": "error"
// JSON:   "id": "fx-precision-loss",
// JSON: "operations": [
// JSON:   "line": 21,
// JSON:   "op": "add",
// JSON:   "operands": [
// JSON:       "price": 9.3132257461547852e-10,
// JSON-NEXT:  "shift": 0
// JSON:       "price": 9.0949470177292824e-13,
// JSON-NEXT:  "shift": 10
// JSON:   "price": 9.3132257461547852e-10,
// JSON: "values": [
// JSON:      "error": {{[0-9.e+-]+}},
// JSON:      "name": "S::acc",
// JSON:      "origin": "assumed",
// JSON:      "origin_reason": "{{.+}}",
// JSON:      "price": 9.3132257461547852e-10,
// JSON:      "range": [
// JSON-NEXT:   -1,
// JSON-NEXT:   1
// JSON:      "word_bits": 32
// JSON:      "name": "k::return",
// JSON:      "name": "k::x",
// JSON:      "origin": "proven",
// SARIFPY: 2 results {{[0-9]+\.[0-9]+\.[0-9]+$}}
// SARIF: "$schema": "https://json.schemastore.org/sarif-2.1.0.json",
// SARIF: "level": "warning",
// SARIF: "physicalLocation": {
// SARIF: "startLine": 21
// SARIF: "ruleId": "fx-precision-loss"
// SARIF: "id": "fx-unsupported",
// SARIF: "version": "2.1.0"
// TABLE: | value | range | origin | price | Q format | headroom (bits) | error bound |
// TABLE: | `S::acc` | [-1, 1] | assumed | 2^-30 | Q1.30 |
// WERROR: exit: 1
