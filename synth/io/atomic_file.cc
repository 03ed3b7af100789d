#include "synth/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "common/input_error.h"
#include "synth/io/interrupt_cleanup.h"

namespace synth {
namespace {

namespace fs = std::filesystem;

enum class Kind { kStaged, kWrittenInto };

struct Destination {
  Kind kind;
  std::string path;  // where the bytes go: a symbolic link's final target
};

// One file under two names: the same device and inode when both exist
// (fs::equivalent refuses FIFOs and devices), else the same path.
bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ec;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

// The end of a chain of symbolic links, which need not exist yet (a
// dangling link names the file to create); a loop is an error.
fs::path link_target(const OutputFile& f) {
  fs::path p(f.path);
  std::error_code ec;
  for (int hops = 0; fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    if (hops == 40) throw InputError(f.option, f.path, "is a symbolic link that loops");
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) throw InputError(f.option, f.path, "cannot read the symbolic link: " + ec.message());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p;
}

Destination check_one(const OutputFile& f, const std::vector<std::string>& inputs) {
  if (f.path.empty()) throw InputError(f.option, "''", "must name a file");
  std::error_code ec;
  const fs::path p = link_target(f);
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(parent, ec)) throw InputError(f.option, f.path, "the folder " + parent.string() + " does not exist");
  for (const std::string& in : inputs) {
    if (!in.empty() && same_file(in, f.path)) throw InputError(f.option, f.path, "is an input of this command: refusing to overwrite it");
  }
  const fs::file_status st = fs::symlink_status(p, ec);
  if (!fs::exists(st)) return {Kind::kStaged, p.string()};
  switch (st.type()) {
    case fs::file_type::regular: return {Kind::kStaged, p.string()};
    case fs::file_type::directory: throw InputError(f.option, f.path, "is a directory");
    case fs::file_type::character:
    case fs::file_type::fifo: return {Kind::kWrittenInto, p.string()};
    default: throw InputError(f.option, f.path, "is not a regular file, a character device or a FIFO");
  }
}

std::vector<Destination> check_all(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs) {
  std::vector<Destination> destinations;
  for (size_t i = 0; i < outputs.size(); ++i) {
    destinations.push_back(check_one(outputs[i], inputs));
    for (size_t k = 0; k < i; ++k) {
      if (same_file(destinations[k].path, destinations[i].path)) {
        throw InputError(outputs[i].option, outputs[i].path, "is also the file of " + outputs[k].option);
      }
    }
  }
  return destinations;
}

std::vector<OutputFile> requested(const std::vector<OutputFile>& outputs) {
  std::vector<OutputFile> r;
  for (const OutputFile& f : outputs) {
    if (!f.path.empty()) r.push_back(f);
  }
  return r;
}

// All of `text` to `fd`; false (errno set) on the first failed write.
bool write_all(int fd, const std::string& text) {
  for (size_t at = 0; at < text.size();) {
    const ssize_t n = ::write(fd, text.data() + at, text.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += static_cast<size_t>(n);
  }
  return true;
}

std::string failure(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

// Closes `fd` after writing to it: "" if the writes and the close
// succeeded, else why not (a full disk may show only at the close).
std::string closed_after(int fd, bool written) {
  const std::string why = written ? "" : failure("write failed");
  if (::close(fd) != 0 && why.empty()) return failure("write failed");
  return why;
}

// A new file beside `dest` (.NAME.synth-XXXXXX, hidden) under a name
// nobody can have prepared (mkstemp: O_CREAT | O_EXCL, random suffix),
// holding `text`, with the permissions a new file gets (0666 less the
// umask). Returns its path.
std::string write_temporary(const OutputFile& f, const std::string& dest, std::unique_ptr<RemoveOnInterrupt>* guard) {
  const fs::path d(dest);
  std::string name = (d.parent_path() / ("." + d.filename().string() + kTemporaryMark + "XXXXXX")).string();
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw InputError(f.option, f.path, failure("cannot create the output file"));
  *guard = std::make_unique<RemoveOnInterrupt>(name, false);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const bool written = ::fchmod(fd, 0666 & ~mask) == 0 && write_all(fd, f.text);
  const std::string why = closed_after(fd, written);
  if (!why.empty()) {
    std::remove(name.c_str());
    throw InputError(f.option, f.path, why);
  }
  return name;
}

// Into a device or a FIFO, which is written into and never replaced.
void write_into(const OutputFile& f, const std::string& dest) {
  const int fd = ::open(dest.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw InputError(f.option, f.path, failure("cannot open the output file"));
  const std::string why = closed_after(fd, write_all(fd, f.text));
  if (!why.empty()) throw InputError(f.option, f.path, why);
}

}  // namespace

void check_outputs(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs) {
  check_all(requested(outputs), inputs);
}

void write_outputs(const std::vector<OutputFile>& all, const std::vector<std::string>& inputs) {
  const std::vector<OutputFile> outputs = requested(all);
  const std::vector<Destination> dests = check_all(outputs, inputs);
  std::vector<std::string> tmps(outputs.size());
  std::vector<std::unique_ptr<RemoveOnInterrupt>> guards(outputs.size());
  auto remove_staged = [&] {
    for (std::string& t : tmps) {
      if (!t.empty()) std::remove(t.c_str());
      t.clear();
    }
  };
  try {
    for (size_t i = 0; i < outputs.size(); ++i) {
      if (dests[i].kind == Kind::kStaged) tmps[i] = write_temporary(outputs[i], dests[i].path, &guards[i]);
    }
    for (size_t i = 0; i < outputs.size(); ++i) {
      if (dests[i].kind == Kind::kWrittenInto) write_into(outputs[i], dests[i].path);
    }
  } catch (...) {
    remove_staged();
    throw;
  }
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (tmps[i].empty()) continue;
    if (std::rename(tmps[i].c_str(), dests[i].path.c_str()) != 0) {
      const std::string why = failure("cannot rename the finished file into place");
      remove_staged();
      throw InputError(outputs[i].option, outputs[i].path, why);
    }
    tmps[i].clear();
  }
}

void write_file_atomically(const std::string& path, const std::string& text, const std::string& option) {
  write_outputs({{option, path, text}}, {});
}

}  // namespace synth
