#include "synth/io/standard_streams.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace synth {

void guard_standard_streams() {
  for (int fd = 0; fd <= 2; ++fd) {
    // The lowest free number is the closed one (the lower ones are open
    // by now). A directory opened read-only: every write to it fails with
    // EBADF, as it did on the closed descriptor.
    if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) ::open("/", O_RDONLY | O_DIRECTORY);
  }
  std::signal(SIGXFSZ, SIG_IGN);
}

std::string stdout_failure() {
  errno = 0;
  std::cout.flush();
  const bool stream_failed = std::cout.fail();
  const int stream_errno = errno;
  errno = 0;
  const bool flush_failed = std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!stream_failed && !flush_failed) return "";
  const int e = errno ? errno : stream_errno;
  return std::string("write failed") + (e ? std::string(": ") + std::strerror(e) : "");
}

}  // namespace synth
