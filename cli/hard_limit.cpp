#include "cli/hard_limit.hpp"

#include <csignal>
#include <cstring>
#include <optional>

#include <unistd.h>

#include "geom/stop.hpp"

namespace stabgeom::cli {
namespace {

[[noreturn]] void leave(const char* message, int code) {
  const ssize_t ignored = ::write(2, message, std::strlen(message));
  (void)ignored;
  ::_exit(code);
}

}  // namespace

HardLimit::HardLimit(double seconds) : thread_([this, seconds] { watch(seconds); }) {}

HardLimit::~HardLimit() {
  {
    std::lock_guard<std::mutex> g(m_);
    done_ = true;
  }
  done_cv_.notify_all();
  thread_.join();
}

void HardLimit::watch(double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  // The polls get a second to end the work cleanly before the watchdog does.
  const auto hard_deadline = deadline + std::chrono::seconds(1);
  std::optional<Clock::time_point> stop_seen;
  std::unique_lock<std::mutex> lock(m_);
  while (!done_cv_.wait_for(lock, std::chrono::milliseconds(50), [this] { return done_; })) {
    const auto now = Clock::now();
    if (seconds > 0 && now > hard_deadline)
      leave("stabgeom: --seconds: undecided: the time limit was reached before an answer (expected a longer --seconds, "
            "or a smaller problem) [time-limit]\n",
            3);
    if (stop_requested()) {
      if (!stop_seen) stop_seen = now;
      if (now - *stop_seen > kStopGrace) {
        const int sig = stop_signal();
        leave(sig == SIGINT ? "stabgeom: stopped by SIGINT\n" : "stabgeom: stopped by SIGTERM\n", 128 + (sig > 0 ? sig : SIGTERM));
      }
    }
  }
}

}  // namespace stabgeom::cli
