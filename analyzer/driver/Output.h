// Output.h: how fxscale writes files, so that nothing it did not write is ever replaced.
//
// write_report(PATH): a report file. PATH may not be one of the inputs (the sources and every
// file their parse read, headers included), an existing source or header file (.c, .h, .cpp,
// ...: a report never replaces code), a directory or a symbolic link; an existing special
// file (a terminal, /dev/null, a pipe) is written as it is; an existing regular file is
// replaced only when it is empty or a report fxscale wrote (recognised by its content: a JSON
// or SARIF report naming fxscale as its tool, HTML with report::kHtmlGenerator, the first line of a
// diff, cost or table report), through a temporary file renamed into place; anything else
// there is an error and stays untouched.
//
// write_dir(DIR) (architecture.md, "emit -o DIR"): DIR is created when missing; an existing
// DIR must be a real directory (not a symbolic link, not a file). fxscale keeps a manifest
// in DIR (.fxscale-manifest: one line per file it wrote, its name and a hash of what it
// wrote). A file is replaced only when the manifest names it and it still holds what
// fxscale wrote; files fxscale wrote before and no longer writes are removed under the same
// condition, each named on stdout; everything else in DIR is left alone. Any conflict (a file
// of that name that fxscale did not write or that was edited since, a symbolic link, a
// directory) is an error naming it, and then nothing at all is written or removed. Each file is written to a
// temporary name inside DIR and renamed into place; the manifest is written last.
#ifndef FX_DRIVER_OUTPUT_H
#define FX_DRIVER_OUTPUT_H

#include <string>
#include <vector>

namespace fx::driver {

struct OutFile {
  std::string name; // a plain file name (no '/')
  std::string text;
};

// Each returns false after printing "fxscale: ..." to stderr.
bool write_report(const std::string &path, const std::string &text, const std::vector<std::string> &inputs);
bool write_dir(const std::string &dir, const std::vector<OutFile> &files);

// The manifest's file name inside DIR.
extern const char *const kManifestName;

} // namespace fx::driver

#endif
