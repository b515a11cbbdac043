// Stopping long exact work: a stop that SIGINT or SIGTERM requests (the handler calls
// request_stop, which is async-signal-safe), and a deadline per thread (a run's --seconds).
// Long exact loops (Routh rows, Sturm chains, compositions, arrangements) call poll_stop(),
// which throws Stopped once either is due; the run catches it where a claim or a unit
// ends, and reports the work as interrupted. Stopped is no Error: nothing that handles a
// bad point (a degenerate polynomial) swallows it.
#pragma once

#include <chrono>
#include <optional>

namespace stabgeom {

struct Stopped {
  int signal = 0;  // SIGINT or SIGTERM; 0: a deadline passed
};

// Requests a stop on every thread: async-signal-safe (a lock-free atomic store).
void request_stop(int signal) noexcept;
// The signal that requested the stop (0: none).
int stop_signal() noexcept;
inline bool stop_requested() noexcept { return stop_signal() != 0; }
// For a new run in the same process (tests): forget an earlier request.
void clear_stop() noexcept;

// Throws Stopped when a stop was requested, or this thread's deadline has passed. Cheap:
// one atomic load, and a clock read every 64 calls while a deadline is set.
void poll_stop();

// The calling thread's deadline while it lives (nested ones: the earlier holds).
class StopDeadline {
 public:
  explicit StopDeadline(std::chrono::steady_clock::time_point at);
  ~StopDeadline();
  StopDeadline(const StopDeadline&) = delete;
  StopDeadline& operator=(const StopDeadline&) = delete;

 private:
  std::optional<std::chrono::steady_clock::time_point> saved_;
};

}  // namespace stabgeom
