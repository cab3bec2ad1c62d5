#!/usr/bin/env python3
"""fuzz_programs.py DIR SEED COUNT: write COUNT random kernels of fxfuzz's generator
(tests/fuzz/fxfuzz.py, seeds SEED..SEED+COUNT-1) into DIR as p<i>.cpp, for tests that need
programs nobody wrote."""
import importlib.util
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("fxfuzz", os.path.join(here, "..", "fuzz", "fxfuzz.py"))
fxfuzz = importlib.util.module_from_spec(spec)
spec.loader.exec_module(fxfuzz)
out, seed, count = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
os.makedirs(out, exist_ok=True)
for i in range(count):
    with open(os.path.join(out, "p%d.cpp" % i), "w") as f:
        f.write(fxfuzz.Gen(seed + i).program())
print("%d programs" % count)
