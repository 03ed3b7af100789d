#pragma once
// What an interrupted run must not leave behind. While a RemoveOnInterrupt
// lives, SIGINT, SIGTERM or SIGHUP removes its path (a file, or an empty
// directory) before the process dies of the signal; the newest paths go
// first, so files registered inside a directory go before it. SIGKILL
// cannot be caught: the staging folders it may leave are hidden, and the
// next `synth design` into the same folder removes them.
#include <string>

namespace synth {

// Installs the handlers (main calls it once).
void install_interrupt_cleanup();

class RemoveOnInterrupt {
 public:
  RemoveOnInterrupt(const std::string& path, bool directory);
  ~RemoveOnInterrupt();  // forgets the path (it is not removed)
  RemoveOnInterrupt(const RemoveOnInterrupt&) = delete;
  RemoveOnInterrupt& operator=(const RemoveOnInterrupt&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace synth
