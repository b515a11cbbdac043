#include "geom/stop.hpp"

#include <atomic>

namespace stabgeom {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "request_stop must be async-signal-safe");

thread_local std::optional<std::chrono::steady_clock::time_point> t_deadline;
thread_local unsigned t_calls = 0;

}  // namespace

void request_stop(int signal) noexcept { g_signal.store(signal == 0 ? -1 : signal, std::memory_order_relaxed); }
int stop_signal() noexcept { return g_signal.load(std::memory_order_relaxed); }
void clear_stop() noexcept { g_signal.store(0, std::memory_order_relaxed); }

void poll_stop() {
  if (const int s = stop_signal()) throw Stopped{s > 0 ? s : 0};
  if (t_deadline && (++t_calls & 63u) == 0 && std::chrono::steady_clock::now() > *t_deadline) throw Stopped{0};
}

StopDeadline::StopDeadline(std::chrono::steady_clock::time_point at) : saved_(t_deadline) {
  if (!t_deadline || at < *t_deadline) t_deadline = at;
}
StopDeadline::~StopDeadline() { t_deadline = saved_; }

}  // namespace stabgeom
