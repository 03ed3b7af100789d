#include "synth/io/interrupt_cleanup.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <mutex>

namespace synth {
namespace {

// Fixed storage: the handler may only read memory and make
// async-signal-safe calls (unlink, rmdir, signal, raise).
constexpr int kSlots = 32;
constexpr size_t kPathBytes = 4096;
struct Slot {
  char path[kPathBytes];
  bool directory;
  std::atomic<long> order{0};  // 0: free; else registration order
};
Slot slots[kSlots];
std::atomic<long> next_order{1};
std::mutex registry;  // between threads registering; never taken by the handler

void on_signal(int sig) {
  for (;;) {  // newest first
    int newest = -1;
    long best = 0;
    for (int i = 0; i < kSlots; ++i) {
      const long o = slots[i].order.load();
      if (o > best) {
        best = o;
        newest = i;
      }
    }
    if (newest < 0) break;
    if (slots[newest].directory) {
      ::rmdir(slots[newest].path);
    } else {
      ::unlink(slots[newest].path);
    }
    slots[newest].order.store(0);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

void install_interrupt_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, on_signal);
}

RemoveOnInterrupt::RemoveOnInterrupt(const std::string& path, bool directory) {
  if (path.size() + 1 > kPathBytes) return;  // too long to register: left to the caller's own cleanup
  std::lock_guard<std::mutex> lock(registry);
  for (int i = 0; i < kSlots; ++i) {
    if (slots[i].order.load() != 0) continue;
    std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
    slots[i].directory = directory;
    slots[i].order.store(next_order++);
    slot_ = i;
    return;
  }
}

RemoveOnInterrupt::~RemoveOnInterrupt() {
  if (slot_ < 0) return;
  std::lock_guard<std::mutex> lock(registry);
  slots[slot_].order.store(0);
}

}  // namespace synth
