#!/usr/bin/env bash
# example_package.sh BUILD WORK: the installable package as a user meets it. Installs this
# build into WORK/prefix, configures and builds a copy of examples/lowpass against it
# (find_package(fxscale), fxscale_add_kernels), runs it, and checks the build loop: nothing to
# do when nothing changed; a change of the float source re-emits and rebuilds; a change that
# moves an accepted price fails the build naming the value. Touches nothing outside WORK.
set -euo pipefail
build=$1
work=$2
src_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
case "$work" in
  "$build"/*) ;;
  *) echo "example_package.sh: WORK must be inside the build directory" >&2; exit 2 ;;
esac
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
test -x "$work/prefix/bin/fxscale"
test -f "$work/prefix/lib/cmake/fxscale/fxscaleConfig.cmake"
"$work/prefix/bin/fxscale" --version

cp -r "$src_root/examples/lowpass" "$work/src"
# without its accepted baseline, configure says how to make one
mv "$work/src/accepted.json" "$work/accepted.json"
if cmake -S "$work/src" -B "$work/ex-nobase" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/nobase.log" 2>&1; then
  echo "example_package.sh: configure without the baseline succeeded" >&2
  exit 1
fi
grep -q "fxscale_add_kernels(lowpass_fx): no baseline" "$work/nobase.log"
grep -q "fxscale analyze lowpass.cpp --baseline accepted.json --accept -- -std=c++17" "$work/nobase.log"
mv "$work/accepted.json" "$work/src/accepted.json"
# two libraries into one OUT folder: configure names both (emit would remove the first one's files)
cp -r "$work/src" "$work/src-sharedout"
printf '%s\n' 'fxscale_add_kernels(lowpass_a SOURCES lowpass.cpp BASELINE accepted.json FLAGS -std=c++17 OUT ${CMAKE_BINARY_DIR}/shared)' \
  'fxscale_add_kernels(lowpass_b SOURCES lowpass.cpp BASELINE accepted.json FLAGS -std=c++17 OUT ${CMAKE_BINARY_DIR}/shared)' \
  >>"$work/src-sharedout/CMakeLists.txt"
if cmake -S "$work/src-sharedout" -B "$work/ex-sharedout" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/sharedout.log" 2>&1; then
  echo "example_package.sh: two libraries into one OUT folder configured" >&2
  exit 1
fi
tr -s ' \n' ' ' <"$work/sharedout.log" >"$work/sharedout.txt" # CMake wraps messages
grep -q "fxscale_add_kernels(lowpass_b): OUT $work/ex-sharedout/shared is also the folder of fxscale_add_kernels(lowpass_a); give each library a folder of its own" "$work/sharedout.txt"
cp -r "$work/src" "$work/src-verify" # (a copy for VERIFY, below)
cmake -S "$work/src" -B "$work/ex" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log"
cmake --build "$work/ex" >"$work/build1.log"
grep -q "fxscale emit: lowpass_fx" "$work/build1.log"
# the installed tool found its own runtime and annotations, not this source tree's
grep -q "$work/prefix/share/fxscale/runtime" "$work/ex/build.ninja"
"$work/ex/lowpass"
"$work/ex/step_response"

# nothing changed: nothing to do
cmake --build "$work/ex" >"$work/build2.log"
grep -q "no work to do" "$work/build2.log"

# the algorithm changed: re-emitted, rebuilt, still matches its float original
sed -i 's/constexpr double kAlpha = 0.125;/constexpr double kAlpha = 0.25;/' "$work/src/lowpass.cpp"
cmake --build "$work/ex" >"$work/build3.log"
grep -q "fxscale emit: lowpass_fx" "$work/build3.log"
grep -q "0.75" "$work/ex/lowpass_fx/lowpass_fx.c"
"$work/ex/lowpass"

# a range changed so that an accepted price must move: the build stops and names the value
sed -i 's/double u FX_RANGE(-10.0, 10.0)/double u FX_RANGE(-100.0, 100.0)/' "$work/src/lowpass.cpp"
if cmake --build "$work/ex" >"$work/build4.log" 2>&1; then
  echo "example_package.sh: a price that must move did not stop the build" >&2
  exit 1
fi
grep -q "fx-lock-moved" "$work/build4.log"
grep -q "lowpass_step::u" "$work/build4.log"
# VERIFY: every emit is verified before the library is built; code that fails verify fails the build
sed -i 's/  FLAGS -std=c++17)/  FLAGS -std=c++17\n  VERIFY 300)/' "$work/src-verify/CMakeLists.txt"
grep -q "VERIFY 300" "$work/src-verify/CMakeLists.txt"
cmake -S "$work/src-verify" -B "$work/ex-verify" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/verify-configure.log"
cmake --build "$work/ex-verify" >"$work/verify1.log"
grep -q "fxscale verify: lowpass_fx (300 calls per kernel)" "$work/verify1.log"
"$work/ex-verify/lowpass"
# an assumption most inputs break (the filtered reading within a thousandth of its range):
# verify compares too few trials and fails, and so does the build
sed -i 's/  s.y = (1.0 - kAlpha) \* s.y + kAlpha \* u;/  s.y = fx::range((1.0 - kAlpha) * s.y + kAlpha * u, -0.01, 0.01);/' "$work/src-verify/lowpass.cpp"
grep -q "fx::range((1.0 - kAlpha)" "$work/src-verify/lowpass.cpp"
if cmake --build "$work/ex-verify" >"$work/verify2.log" 2>&1; then
  echo "example_package.sh: code that fails verify was built" >&2
  exit 1
fi
grep -q "verify: FAILED" "$work/verify2.log"
echo "example_package: installed, built, re-emitted on change, stopped at a moved price, refused a shared OUT, stopped at a failed verify"
