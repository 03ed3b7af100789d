#include "synth/io/atomic_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "common/input_error.h"
#include "synth/io/interrupt_cleanup.h"

namespace synth {
namespace {

namespace fs = std::filesystem;

enum class Kind { kStaged, kWrittenInto };

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

Kind check_one(const OutputFile& f, const std::vector<std::string>& inputs) {
  if (f.path.empty()) throw InputError(f.option, "''", "must name a file");
  std::error_code ec;
  const fs::path p(f.path);
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(parent, ec)) throw InputError(f.option, f.path, "the folder " + parent.string() + " does not exist");
  for (const std::string& in : inputs) {
    if (!in.empty() && same_file(in, f.path)) throw InputError(f.option, f.path, "is an input of this command: refusing to overwrite it");
  }
  const fs::file_status st = fs::status(p, ec);  // follows symbolic links
  if (!fs::exists(st)) return Kind::kStaged;
  switch (st.type()) {
    case fs::file_type::regular: return Kind::kStaged;
    case fs::file_type::directory: throw InputError(f.option, f.path, "is a directory");
    case fs::file_type::character:
    case fs::file_type::fifo: return Kind::kWrittenInto;
    default: throw InputError(f.option, f.path, "is not a regular file, a character device or a FIFO");
  }
}

// Where a staged file goes: the target of a symbolic link, not the link.
std::string staged_destination(const std::string& path) {
  std::error_code ec;
  if (fs::is_symlink(path, ec)) {
    const fs::path real = fs::canonical(path, ec);
    if (!ec) return real.string();
  }
  return path;
}

std::vector<Kind> check_all(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs) {
  std::vector<Kind> kinds;
  for (size_t i = 0; i < outputs.size(); ++i) {
    kinds.push_back(check_one(outputs[i], inputs));
    for (size_t k = 0; k < i; ++k) {
      if (same_file(outputs[k].path, outputs[i].path)) {
        throw InputError(outputs[i].option, outputs[i].path, "is also the file of " + outputs[k].option);
      }
    }
  }
  return kinds;
}

std::vector<OutputFile> requested(const std::vector<OutputFile>& outputs) {
  std::vector<OutputFile> r;
  for (const OutputFile& f : outputs) {
    if (!f.path.empty()) r.push_back(f);
  }
  return r;
}

}  // namespace

void check_outputs(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs) {
  check_all(requested(outputs), inputs);
}

void write_outputs(const std::vector<OutputFile>& all, const std::vector<std::string>& inputs) {
  const std::vector<OutputFile> outputs = requested(all);
  const std::vector<Kind> kinds = check_all(outputs, inputs);
  std::vector<std::string> tmps(outputs.size()), dests(outputs.size());
  std::vector<std::unique_ptr<RemoveOnInterrupt>> guards;
  auto remove_staged = [&] {
    for (const std::string& t : tmps) {
      if (!t.empty()) std::remove(t.c_str());
    }
  };
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (kinds[i] != Kind::kStaged) continue;
    dests[i] = staged_destination(outputs[i].path);
    tmps[i] = dests[i] + ".tmp";
    guards.push_back(std::make_unique<RemoveOnInterrupt>(tmps[i], false));
    std::ofstream f(tmps[i], std::ios::binary | std::ios::trunc);
    if (!f) {
      tmps[i].clear();  // not created
      remove_staged();
      throw InputError(outputs[i].option, outputs[i].path, "cannot create the output file");
    }
    f << outputs[i].text;
    f.flush();
    if (!f) {
      remove_staged();
      throw InputError(outputs[i].option, outputs[i].path, "write failed");
    }
  }
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (kinds[i] != Kind::kWrittenInto) continue;
    std::ofstream f(outputs[i].path, std::ios::binary);
    f << outputs[i].text;
    f.flush();
    if (!f) {
      remove_staged();
      throw InputError(outputs[i].option, outputs[i].path, "write failed");
    }
  }
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (tmps[i].empty()) continue;
    if (std::rename(tmps[i].c_str(), dests[i].c_str()) != 0) {
      remove_staged();
      throw InputError(outputs[i].option, outputs[i].path, "cannot rename the finished file into place");
    }
    tmps[i].clear();
  }
}

void write_file_atomically(const std::string& path, const std::string& text, const std::string& option) {
  write_outputs({{option, path, text}}, {});
}

}  // namespace synth
