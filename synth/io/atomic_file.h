#pragma once
// Output files. Every file a command writes goes through write_outputs:
// all of them or none. Each destination is checked before any is written
// (the option that names it is in every error): not empty, its folder
// exists, not a directory, not one of the command's inputs, not another
// output. A regular (or new) file is written to a temporary beside it,
// created exclusively under a random name (.FILE.synth-XXXXXX: a prepared
// file or link is never followed), and renamed into place once every file is complete; a
// symbolic link is followed to the end of its chain (its target is
// replaced or, for a dangling link, created; a loop is refused); a
// character device or a FIFO is written into, never replaced; anything
// else is refused. Every write and close is checked.
#include <string>
#include <vector>

namespace synth {

// What the name of every temporary holds, after a dot and the file's name.
constexpr const char* kTemporaryMark = ".synth-";

struct OutputFile {
  std::string option;  // e.g. "-o", "--csv"
  std::string path;    // empty: not requested
  std::string text;
};

// The checks write_outputs makes first, for a command to run before its
// work (text ignored). `inputs` are the files the command reads.
void check_outputs(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs);

// Writes every requested file, or (on any failure) none: temporaries are
// removed, and the InputError names the option and path.
void write_outputs(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs);

// One file (the staging folder of synth design uses it).
void write_file_atomically(const std::string& path, const std::string& text, const std::string& option = "-o");

}  // namespace synth
