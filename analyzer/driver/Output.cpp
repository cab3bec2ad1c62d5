// Output.cpp: see Output.h.
#include "driver/Output.h"

#include "report/Html.h"

#include <llvm/Support/FileSystem.h>
#include <llvm/Support/JSON.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Path.h>
#include <llvm/Support/raw_ostream.h>
#include <llvm/Support/xxhash.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

namespace fx::driver {
namespace fs = llvm::sys::fs;
using llvm::errs;

const char *const kManifestName = ".fxscale-manifest";

namespace {

bool fail(const std::string &msg) {
  errs() << "fxscale: " << msg << "\n";
  return false;
}

std::string hash_of(const std::string &text) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(llvm::xxHash64(text)));
  return b;
}

// The file's status without following a final symbolic link; false when it does not exist.
bool lstat(const std::string &path, fs::file_status &st) {
  return !fs::status(path, st, /*follow=*/false) && st.type() != fs::file_type::file_not_found;
}

// Write `text` to a fresh temporary file in `dir`, then rename it to `path`.
bool write_via_temp(const std::string &dir, const std::string &path, const std::string &text) {
  const std::string tmp = dir + "/.fxscale-tmp." + std::to_string(::getpid());
  {
    std::error_code ec;
    llvm::raw_fd_ostream os(tmp, ec, fs::OF_None);
    // the user's path in the message: the temporary name is this function's business
    if (ec)
      return fail("cannot write '" + path + "': " + ec.message());
    os << text;
    os.close();
    if (os.has_error()) {
      os.clear_error();
      fs::remove(tmp);
      return fail("cannot write '" + path + "'");
    }
  }
  if (std::error_code ec = fs::rename(tmp, path)) {
    fs::remove(tmp);
    return fail("cannot write '" + path + "': " + ec.message());
  }
  return true;
}

std::string parent_of(const std::string &path) {
  const size_t slash = path.rfind('/');
  if (slash == std::string::npos)
    return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// The manifest: name -> hash. A malformed manifest, or one naming something other than a
// plain file name, is not fxscale's: nothing is trusted from it.
bool read_manifest(const std::string &path, std::map<std::string, std::string> &out) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || line != "# fxscale emit manifest: files fxscale wrote here (name hash)")
    return false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string name, hash;
    if (!(ls >> name >> hash) || name.find('/') != std::string::npos || name == "." || name == ".." ||
        hash.size() != 16)
      return false;
    out[name] = hash;
  }
  return true;
}

// Whether `text` is a report fxscale writes (write_report replaces nothing else): a JSON
// report naming fxscale as its tool (analyze, diff, cost: "tool": "fxscale"; SARIF: its run's
// tool.driver.name), an HTML report carrying fxscale's generator mark, or a text report by
// its first line (diff's, cost's, analyze's table).
bool fxscale_wrote(llvm::StringRef text) {
  const llvm::StringRef body = text.ltrim();
  if (body.startswith("{")) {
    llvm::Expected<llvm::json::Value> v = llvm::json::parse(body);
    if (!v) {
      llvm::consumeError(v.takeError());
      return false;
    }
    const llvm::json::Object *o = v->getAsObject();
    if (!o)
      return false;
    if (auto tool = o->getString("tool"))
      return *tool == "fxscale";
    if (o->getString("target") && o->getObject("cycles_per_op") && o->getArray("functions"))
      return true; // cost's JSON before it named its tool (0.16.0)
    if (const llvm::json::Array *runs = o->getArray("runs"))
      for (const llvm::json::Value &run : *runs)
        if (const llvm::json::Object *r = run.getAsObject())
          if (const llvm::json::Object *tool = r->getObject("tool"))
            if (const llvm::json::Object *drv = tool->getObject("driver"))
              if (auto name = drv->getString("name"))
                return *name == "fxscale";
    return false;
  }
  if (body.startswith("<!DOCTYPE html>")) {
    // the mark, or (reports written before it, 0.16.0) the version line fxscale's head opens with
    const llvm::StringRef head = body.take_front(8192);
    return head.contains(report::kHtmlGenerator) || head.contains("<p class=\"muted\" id=\"meta\">fxscale ");
  }
  const llvm::StringRef first = body.take_until([](char c) { return c == '\n'; });
  return first.startswith("fxscale diff: ") || first.startswith("machine time per call under target ") ||
         first.startswith("| value | range | origin | price |");
}

} // namespace

bool write_report(const std::string &path, const std::string &text, const std::vector<std::string> &inputs) {
  fs::file_status st;
  if (lstat(path, st)) {
    if (st.type() == fs::file_type::symlink_file)
      return fail("'" + path + "' is a symbolic link; fxscale does not write through links");
    if (st.type() == fs::file_type::directory_file)
      return fail("'" + path + "' is a directory; -o names the report file");
    for (const std::string &in : inputs) {
      bool same = false;
      if (!fs::equivalent(path, in, same) && same)
        return fail("'" + path + "' is an input file; fxscale does not overwrite its inputs (the sources and what they include)");
    }
    // code, whether or not this run read it: a report never replaces a source or a header
    const std::string ext = llvm::sys::path::extension(path).lower();
    for (const char *code : {".c", ".cc", ".cpp", ".cxx", ".c++", ".h", ".hh", ".hpp", ".hxx", ".inc", ".ipp",
                             ".fxir", ".target"})
      if (st.type() == fs::file_type::regular_file && ext == code)
        return fail("'" + path + "' is an existing " + ext + " file; a report never replaces code: pick another -o");
    // an existing report is replaced only when fxscale wrote it (or it is empty): a report
    // path that names someone's file is an error and the file stays as it was
    if (st.type() == fs::file_type::regular_file) {
      auto buf = llvm::MemoryBuffer::getFile(path);
      if (!buf)
        return fail("cannot read '" + path + "' (it exists): " + buf.getError().message());
      if (!(*buf)->getBuffer().trim().empty() && !fxscale_wrote((*buf)->getBuffer()))
        return fail("'" + path + "' exists and is not a report fxscale wrote; fxscale replaces only its own "
                    "reports: move it away or pick another -o (nothing was written)");
    }
    if (st.type() != fs::file_type::regular_file) { // a terminal, /dev/null, a pipe: as it is
      std::error_code ec;
      llvm::raw_fd_ostream os(path, ec, fs::OF_None);
      if (ec)
        return fail("cannot write '" + path + "': " + ec.message());
      os << text;
      return true;
    }
  }
  return write_via_temp(parent_of(path), path, text);
}

bool write_dir(const std::string &dir, const std::vector<OutFile> &files) {
  fs::file_status st;
  const bool existed = lstat(dir, st);
  if (existed) {
    if (st.type() == fs::file_type::symlink_file)
      return fail("'" + dir + "' is a symbolic link; fxscale writes only into a real directory (nothing was written)");
    if (st.type() != fs::file_type::directory_file)
      return fail("'" + dir + "' exists and is not a directory; emit -o names a directory (nothing was written)");
  }
  // What fxscale wrote here before, if anything.
  std::map<std::string, std::string> before;
  const std::string manifest = dir + "/" + kManifestName;
  if (existed && lstat(manifest, st)) {
    if (st.type() != fs::file_type::regular_file || !read_manifest(manifest, before))
      return fail("'" + manifest + "' is not a manifest fxscale wrote; nothing was written");
  }
  // Every conflict first: nothing is written unless all of it can be.
  std::set<std::string> writing;
  std::vector<std::string> conflicts;
  auto ours = [&](const std::string &name, std::string &why) {
    const std::string p = dir + "/" + name;
    fs::file_status fst;
    if (!lstat(p, fst))
      return true; // nothing there
    if (fst.type() == fs::file_type::symlink_file) {
      why = "a symbolic link";
      return false;
    }
    if (fst.type() != fs::file_type::regular_file) {
      why = "not a regular file";
      return false;
    }
    auto it = before.find(name);
    if (it == before.end()) {
      why = "not written by fxscale";
      return false;
    }
    auto buf = llvm::MemoryBuffer::getFile(p);
    if (!buf || hash_of((*buf)->getBuffer().str()) != it->second) {
      why = "changed since fxscale wrote it";
      return false;
    }
    return true;
  };
  for (const OutFile &f : files) {
    writing.insert(f.name);
    std::string why;
    if (!ours(f.name, why))
      conflicts.push_back("'" + dir + "/" + f.name + "' is " + why);
  }
  std::vector<std::string> stale;
  for (auto &[name, hash] : before) {
    if (writing.count(name))
      continue;
    std::string why;
    fs::file_status fst;
    if (!lstat(dir + "/" + name, fst))
      continue; // already gone
    if (!ours(name, why))
      conflicts.push_back("'" + dir + "/" + name + "' (an earlier output) is " + why);
    else
      stale.push_back(name);
  }
  if (!conflicts.empty()) {
    for (const std::string &c : conflicts)
      errs() << "fxscale: " << c << "\n";
    return fail("emit replaces only files it wrote itself: move those away or pick another -o DIR "
                "(nothing was written)");
  }
  if (!existed)
    // as mkdir does: every permission the umask leaves (0755 under umask 022)
    if (std::error_code ec = fs::create_directories(dir, /*IgnoreExisting=*/true, fs::all_all))
      return fail("cannot create '" + dir + "': " + ec.message());
  std::string man = "# fxscale emit manifest: files fxscale wrote here (name hash)\n";
  for (const OutFile &f : files) {
    if (!write_via_temp(dir, dir + "/" + f.name, f.text))
      return false;
    man += f.name + " " + hash_of(f.text) + "\n";
  }
  for (const std::string &name : stale) {
    fs::remove(dir + "/" + name);
    llvm::outs() << "fxscale: removed '" << dir << "/" << name
                 << "' (an earlier emit wrote it; this one does not: another unit or a kernel gone)\n";
  }
  return write_via_temp(dir, manifest, man);
}

} // namespace fx::driver
