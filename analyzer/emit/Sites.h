// Sites.h: the source line an emitted C line comes from. Every statement emit writes starts
// with its source line as a comment, "/* vs_split.cpp:73 */" (EmitCode.cpp, loc_comment); a
// line without one (a declaration's initialisation, a temp) belongs to the nearest such
// line above it. Header-only, so that code outside the analyzer (the checked runtime's
// users: verify, algorithm/fixed) can name a site without linking the analyzer.
#ifndef FX_EMIT_SITES_H
#define FX_EMIT_SITES_H

#include <fstream>
#include <string>
#include <vector>

namespace fx::emit {

// "vs_split.cpp:73 (vs_split_fx.c:88)" for line 88 of the emitted file; "vs_split_fx.c:88"
// when no source comment is above it; "" without a site.
inline std::string source_of_line(const char *file, int line) {
  if (!file || line <= 0)
    return "";
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; static_cast<int>(lines.size()) < line && std::getline(in, l);)
    lines.push_back(l);
  const std::string path = file;
  const size_t slash = path.rfind('/');
  const std::string emitted = (slash == std::string::npos ? path : path.substr(slash + 1)) + ":" + std::to_string(line);
  for (int i = static_cast<int>(lines.size()) - 1; i >= 0; --i) {
    const std::string &l = lines[i];
    const size_t a = l.find("/* ");
    const size_t b = a == std::string::npos ? a : l.find(" */", a);
    if (b == std::string::npos)
      continue;
    const std::string t = l.substr(a + 3, b - a - 3); // "vs_split.cpp:73"
    const size_t colon = t.rfind(':');
    if (colon != std::string::npos && colon > 0 && colon + 1 < t.size() &&
        t.find_first_not_of("0123456789", colon + 1) == std::string::npos && t.find(' ') == std::string::npos &&
        t.find('.') < colon)
      return t + " (" + emitted + ")";
  }
  return emitted;
}

} // namespace fx::emit

#endif
