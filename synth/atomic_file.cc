#include "synth/atomic_file.h"

#include <cstdio>
#include <fstream>

#include "common/input_error.h"
#include "synth/interrupt_cleanup.h"

namespace synth {

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  const RemoveOnInterrupt guard(tmp, false);
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw InputError("-o", path, "cannot create output file");
    f << text;
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      throw InputError("-o", path, "write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError("-o", path, "cannot rename the finished file into place");
  }
}

}  // namespace synth
