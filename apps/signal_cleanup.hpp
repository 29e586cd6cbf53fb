// SPDX-License-Identifier: MIT
#pragma once
// Interruption without leftovers: the temporary files being written are registered here, and
// SIGINT / SIGTERM / SIGHUP remove them and end the process with 128 + the signal (130, 143, 129).
// The handler is async-signal-safe: it only reads fixed static buffers and calls unlink() and
// _exit(). Finished files (renamed into place) are never touched.

#include <signal.h>
#include <unistd.h>

#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

namespace aug::apps {

namespace signal_detail {

constexpr int kSlots = 8;
constexpr std::size_t kPathMax = 4096;

struct Slot {
  char path[kPathMax];
  volatile sig_atomic_t used;
};

inline Slot slots[kSlots] = {};

extern "C" inline void remove_temporaries_and_exit(int sig) {
  for (auto& s : slots)
    if (s.used) ::unlink(s.path);
  ::_exit(128 + sig);
}

}  // namespace signal_detail

/// Registers a temporary file to be removed on a signal; returns its slot (for unregister).
inline int register_temporary(const std::string& path) {
  using namespace signal_detail;
  if (path.size() >= kPathMax) throw std::runtime_error("path too long: " + path);
  for (int i = 0; i < kSlots; ++i) {
    if (slots[i].used) continue;
    std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
    slots[i].used = 1;  // set last: the handler sees the slot only once the path is complete
    return i;
  }
  throw std::runtime_error("too many temporary files open at once");
}

inline void unregister_temporary(int slot) noexcept {
  if (slot >= 0 && slot < signal_detail::kSlots) signal_detail::slots[slot].used = 0;
}

/// Installs the handlers (SIGINT -> exit 130, SIGTERM -> 143, SIGHUP -> 129). A signal the
/// process was started ignoring (nohup, a background job's SIGINT) stays ignored.
inline void remove_temporaries_on_signal() {
  struct sigaction sa {};
  sa.sa_handler = signal_detail::remove_temporaries_and_exit;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    sigaddset(&sa.sa_mask, sig);  // one handler at a time
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &sa, nullptr);
  }
}

}  // namespace aug::apps
