// Waits until `fd` has something to read or `timeout_s` passed (microsecond resolution).
#pragma once

#include <poll.h>

#include <cerrno>
#include <ctime>

namespace tandem::host {

inline bool waitReadable(int fd, double timeout_s) {
  if (timeout_s < 0) timeout_s = 0;
  timespec t;
  t.tv_sec = static_cast<time_t>(timeout_s);
  t.tv_nsec = static_cast<long>((timeout_s - static_cast<double>(t.tv_sec)) * 1e9);
  pollfd p{fd, POLLIN, 0};
  int ready;
  do {
    ready = ppoll(&p, 1, &t, nullptr);
  } while (ready < 0 && errno == EINTR);
  return ready > 0;
}

}  // namespace tandem::host
