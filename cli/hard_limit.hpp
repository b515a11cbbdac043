// A hard bound on a command whose exact work may sit inside a library call that polls
// nothing (CGAL's root isolation at degree 200): a watchdog thread that ends the process
// when --seconds has passed (exit 3, [time-limit]), or a few seconds after SIGINT/SIGTERM
// asked for a stop that the work has not reached (exit 128 + the signal). Output is
// buffered until the command returns and files are written atomically, so such an exit
// leaves nothing half-written (a temporary beside a target is removed by the next write).
// The polls of geom/stop.hpp end the work sooner and cleanly where they are reached.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace stabgeom::cli {

class HardLimit {
 public:
  // seconds <= 0: no time limit (the stop grace still applies).
  explicit HardLimit(double seconds);
  ~HardLimit();
  HardLimit(const HardLimit&) = delete;
  HardLimit& operator=(const HardLimit&) = delete;

  static constexpr std::chrono::seconds kStopGrace{3};

 private:
  void watch(double seconds);
  std::mutex m_;
  std::condition_variable done_cv_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace stabgeom::cli
