// Target.cpp: see Target.h.
#include "driver/Target.h"
#include "emit/Emit.h"

#include <llvm/Support/MemoryBuffer.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

namespace fx::driver {

const char *const kCostKinds[] = {"add",    "sub",    "mul",   "div",   "shift", "compare", "branch", "load",
                                  "store",  "convert", "sqrt", "sin",   "cos",   "atan2",   "asin",
                                  "acos",   "exp",     "log",  "call",  nullptr};

namespace {
std::string trim(const std::string &s, size_t &first) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
  first = a == std::string::npos ? s.size() : a;
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}
bool number(const std::string &v, double &out) {
  if (v.empty())
    return false;
  errno = 0;
  char *end = nullptr;
  out = std::strtod(v.c_str(), &end);
  return errno == 0 && end && *end == '\0' && std::isfinite(out);
}
} // namespace

bool read_target(const std::string &name_or_path, const std::string &runtime_dir, Target &t, std::string &error) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 7 && name_or_path.compare(name_or_path.size() - 7, 7, ".target") == 0);
  t = Target();
  t.path = is_path ? name_or_path : runtime_dir + "/targets/" + name_or_path + ".target";
  std::ifstream in(t.path);
  if (!in) {
    error = is_path ? "cannot read the target description '" + t.path + "'"
                    : "no target description '" + name_or_path + "' in " + runtime_dir +
                          "/targets (give a path to use a file of your own)";
    return false;
  }
  std::set<std::string> known{"name", "word_bits", "product_bits", "rounding", "shift", "clock_hz"};
  for (const char *const *k = kCostKinds; *k; ++k)
    known.insert(std::string("cost_") + *k);
  std::map<std::string, unsigned> seen;
  unsigned lineno = 0;
  auto fail = [&](unsigned col, const std::string &msg) {
    error = t.path + ":" + std::to_string(lineno) + ":" + std::to_string(col) + ": " + msg;
    return false;
  };
  for (std::string line; std::getline(in, line);) {
    ++lineno;
    size_t first = 0;
    const std::string body = trim(line, first);
    if (body.empty() || body[0] == '#')
      continue;
    const size_t c = line.find(':', first);
    if (c == std::string::npos)
      return fail(first + 1, "expected 'key: value'");
    size_t kf = 0, vf = 0;
    const std::string key = trim(line.substr(first, c - first), kf);
    const std::string val = trim(line.substr(c + 1), vf);
    const unsigned vcol = static_cast<unsigned>(c + 2 + vf);
    if (!known.count(key)) {
      std::string list;
      for (const std::string &k : known)
        list += (list.empty() ? "" : ", ") + k;
      return fail(first + 1, "unknown key '" + key + "' (known: " + list + ")");
    }
    if (seen.count(key))
      return fail(first + 1, "'" + key + "' given twice (first at line " + std::to_string(seen[key]) + ")");
    seen[key] = lineno;
    double x = 0;
    if (key == "name") {
      if (val.empty())
        return fail(vcol, "empty name");
      t.name = val;
    } else if (key == "word_bits" || key == "product_bits") {
      if (!number(val, x) || x != std::floor(x) || x < 8 || x > 64)
        return fail(vcol, "'" + key + "' must be a whole number of bits from 8 to 64, not '" + val + "'");
      (key == "word_bits" ? t.word_bits : t.product_bits) = static_cast<int>(x);
    } else if (key == "rounding") {
      if (val != "nearest" && val != "truncate")
        return fail(vcol, "'rounding' must be nearest or truncate, not '" + val + "'");
      t.truncate = val == "truncate";
    } else if (key == "shift") {
      if (val != "arithmetic" && val != "logical")
        return fail(vcol, "'shift' must be arithmetic or logical, not '" + val + "'");
      t.arithmetic_shift = val == "arithmetic";
    } else if (key == "clock_hz") {
      if (!number(val, x) || x <= 0)
        return fail(vcol, "'clock_hz' must be a positive number of cycles per second, not '" + val + "'");
      t.clock_hz = x;
    } else {
      if (!number(val, x) || x < 0)
        return fail(vcol, "'" + key + "' must be a number of cycles >= 0, not '" + val + "'");
      t.cycles[key.substr(5)] = x;
    }
  }
  for (const char *req : {"name", "word_bits", "product_bits", "rounding"})
    if (!seen.count(req)) {
      error = t.path + ": the required key '" + std::string(req) + "' is missing";
      return false;
    }
  if (t.product_bits < 2 * t.word_bits) {
    lineno = seen["product_bits"];
    return fail(1, "'product_bits' " + std::to_string(t.product_bits) + " is less than twice 'word_bits' " +
                       std::to_string(t.word_bits) + " (products and quotients are formed in the double word)");
  }
  return true;
}

bool emitted_for(const std::string &path, const Target &t, std::string &error) {
  auto buf = llvm::MemoryBuffer::getFile(path);
  if (!buf)
    return true; // cost's own reading names the file
  const llvm::StringRef text = (*buf)->getBuffer();
  const std::string at = "= &FX_RUNTIME_ROUNDING; /* ";
  const bool nearest = text.contains(at + emit::kNearestNote), truncating = text.contains(at + emit::kTruncateNote);
  if ((nearest && t.truncate) || (truncating && !t.truncate)) {
    error = path + " was emitted for a target that rounds " + (nearest ? "to nearest" : "by truncation") +
            "; --target " + t.name + " rounds " + (t.truncate ? "by truncation" : "to nearest") +
            " (emit again for it, or cost it under a target of its rounding)";
    return false;
  }
  return true;
}

} // namespace fx::driver
