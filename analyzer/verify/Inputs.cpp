// Inputs.cpp: see Inputs.h.
#include "verify/Inputs.h"
#include "ir/Values.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

namespace fx::verify {

namespace {
std::vector<std::string> split_csv(const std::string &line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else if (c != '\r' && c != ' ' && c != '\t')
      out.back() += c;
  }
  return out;
}
} // namespace

bool read_inputs(const Analysed &a, const std::vector<const ir::Function *> &kernels,
                 const std::string &file, std::map<std::string, std::vector<std::map<int, double>>> &given,
                 std::string &error) {
  std::ifstream in(file);
  if (!in) {
    error = "cannot read the inputs file '" + file + "'";
    return false;
  }
  std::set<std::string> names;
  for (const ir::Function *k : kernels)
    names.insert(k->name);
  std::vector<int> cols;
  std::string line;
  int n = 0;
  auto where = [&] { return file + ":" + std::to_string(n) + ": "; };
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#')
      continue;
    const std::vector<std::string> f = split_csv(line);
    if (cols.empty()) {
      if (f[0] != "kernel") {
        error = where() + "the header must start with 'kernel'";
        return false;
      }
      for (size_t i = 1; i < f.size(); ++i) {
        const int key = a.r.key(a.m->values().find(f[i])); // a name from outside: looked up
        if (key < 0) {
          error = where() + "no value named '" + f[i] + "' (names as in the JSON report)";
          return false;
        }
        cols.push_back(key);
      }
      if (cols.empty())
        cols.push_back(-1); // a header without values: every value drawn
      continue;
    }
    if (!names.count(f[0])) {
      error = where() + "'" + f[0] + "' is not an analysed kernel";
      return false;
    }
    if (f.size() > cols.size() + 1) {
      error = where() + "more fields than the header names";
      return false;
    }
    // A short row is a mistake more often than a wish to draw the rest (an empty field is
    // how that is said): it is refused, not silently completed by random values.
    if (f.size() < cols.size() + 1 && cols[0] >= 0) {
      error = where() + std::to_string(f.size() - 1) + " field(s) where the header names " +
              std::to_string(cols.size()) + " (an empty field, 'k,0.5,,', draws that value)";
      return false;
    }
    std::map<int, double> row;
    for (size_t i = 1; i < f.size(); ++i) {
      if (f[i].empty() || cols[i - 1] < 0)
        continue;
      char *end = nullptr;
      const double v = std::strtod(f[i].c_str(), &end);
      if (end == f[i].c_str() || *end != 0 || !std::isfinite(v)) {
        error = where() + "'" + f[i] + "' is not a number";
        return false;
      }
      const int key = cols[i - 1];
      double lo = 0, hi = 0;
      if (!entry_range(a, key, lo, hi)) {
        error = where() + a.r.values[key].name + " is not an input or state value (a kernel computes it)";
        return false;
      }
      if (v < lo || v > hi) {
        error = where() + a.r.values[key].name + " = " + f[i] + " is outside the range the analysis covers [" +
                ir::shortest(lo) + ", " + ir::shortest(hi) + "]";
        return false;
      }
      row[key] = v;
    }
    given[f[0]].push_back(std::move(row));
  }
  if (cols.empty()) {
    error = file + ": no header line";
    return false;
  }
  return true;
}

} // namespace fx::verify
