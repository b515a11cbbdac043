#include "run/options.hpp"

#include <cstdio>

#include "geom/error.hpp"

namespace stabgeom::run {

void check_budget(long budget) {
  if (budget < 1 || budget > kMaxBudget)
    fail("bad-usage", "--budget", std::to_string(budget), "out of range", "1 <= N <= " + std::to_string(kMaxBudget));
}

void check_threads(int threads) {
  if (threads < 0 || threads > 256)
    fail("bad-usage", "--threads", std::to_string(threads), "out of range", "0 (all cores) <= N <= 256");
}

void check_seconds(double seconds) {
  if (!(seconds >= 0) || seconds > 1e6)
    fail("bad-usage", "--seconds", seconds_text(seconds), "out of range", "0 (no limit) <= S <= 1e6");
}

void check_effort(long rlimit) {
  if (rlimit < 1 || rlimit > 4000000000L)
    fail("bad-usage", "--prove-effort", std::to_string(rlimit), "out of range", "1 <= N <= 4000000000 (z3's rlimit)");
}

std::string seconds_text(double s) {
  char b[40];
  std::snprintf(b, sizeof b, "%.15g", s);
  return b;
}

}  // namespace stabgeom::run
