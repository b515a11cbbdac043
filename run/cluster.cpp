// The MPI side of cluster.hpp. Only this file names MPI; built without it
// (STABGEOM_HAVE_MPI undefined), every process is rank 0 of 1.
//
// The protocol, on MPI_COMM_WORLD:
//   rank k > 0 -> 0   kResult: "<unit>\n<result JSON>", or "-1\n" for the first request;
//   rank 0 -> k       kAssign: "<unit or -1 (no more work)> <interrupt flag>\n<JSON array
//                     of the results the unit needs>".
// A rank asking while every unit left waits for others is answered when one is ready.
// Rank 0 polls with MPI_Iprobe and sleeps between polls, and every rank ends in a
// barrier that sleeps: Open MPI's blocking calls spin, which would take a core from the
// ranks still computing on a machine with few cores.
#include "run/cluster.hpp"

#include "geom/error.hpp"
#include "geom/stop.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>
#include <utility>

#ifdef STABGEOM_HAVE_MPI
#include <mpi.h>
#endif

namespace stabgeom::run::cluster {
namespace {

using nlohmann::ordered_json;

int g_rank = 0, g_size = 1;
bool g_distributed = false;

constexpr auto kPoll = std::chrono::milliseconds(1);

const std::vector<std::size_t>& needs(const Units& u, std::size_t i) {
  static const std::vector<std::size_t> none;
  return i < u.after.size() ? u.after[i] : none;
}

// Runs unit i from the results it needs, catching what it throws into the result.
ordered_json compute_unit(const Units& u, std::size_t i, const std::vector<ordered_json>& inputs) {
  try {
    return ordered_json{{"ok", u.work(i, inputs)}};
  } catch (const Error& e) {
    return ordered_json{{"error",
                         {{"id", e.id()}, {"place", e.place()}, {"read", e.read()}, {"reason", e.reason()}, {"expected", e.expected()}}}};
  } catch (const Stopped& s) {
    // A stop (SIGINT, SIGTERM, a deadline) inside the unit: raise() throws it again.
    return ordered_json{{"stopped", s.signal}};
  } catch (const std::exception& e) {
    return ordered_json{{"internal", e.what()}};
  } catch (...) {
    return ordered_json{{"internal", "an unknown exception (from a library)"}};
  }
}

// The same, with the unit's wall time beside its result ("seconds").
ordered_json compute(const Units& u, std::size_t i, const std::vector<ordered_json>& inputs) {
  const auto start = std::chrono::steady_clock::now();
  ordered_json r = compute_unit(u, i, inputs);
  r["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

#ifdef STABGEOM_HAVE_MPI
constexpr int kResult = 1, kAssign = 2;
bool g_started = false;

// Launched by mpirun (Open MPI) or srun (Slurm's PMI / PMIx)?
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

void polite_barrier() {
  MPI_Request r;
  MPI_Ibarrier(MPI_COMM_WORLD, &r);
  for (int flag = 0;;) {
    MPI_Test(&r, &flag, MPI_STATUS_IGNORE);
    if (flag) return;
    std::this_thread::sleep_for(kPoll);
  }
}

void worker(const Units& u) {
  std::string message = "-1\n";
  for (;;) {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
    MPI_Status st;
    MPI_Probe(0, kAssign, MPI_COMM_WORLD, &st);
    int count = 0;
    MPI_Get_count(&st, MPI_CHAR, &count);
    std::string assign(static_cast<std::size_t>(count), '\0');
    MPI_Recv(assign.data(), count, MPI_CHAR, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    long long unit = -1;
    int interrupt = 0;
    STABGEOM_CHECK(std::sscanf(assign.c_str(), "%lld %d", &unit, &interrupt) == 2, "an assignment from rank 0 has no header");
    if (unit < 0) return;
    if (interrupt && u.interrupt) *u.interrupt = true;
    const std::size_t newline = assign.find('\n');
    STABGEOM_CHECK(newline != std::string::npos, "an assignment from rank 0 has no inputs");
    const auto inputs = ordered_json::parse(assign.begin() + static_cast<long>(newline) + 1, assign.end())
                            .get<std::vector<ordered_json>>();
    const auto i = static_cast<std::size_t>(unit);
    message = std::to_string(i) + "\n" + compute(u, i, inputs).dump();
  }
}

std::vector<ordered_json> coordinate(const Units& u) {
  const std::size_t n = u.cost.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return u.cost[a] > u.cost[b]; });

  // Guarded by m: which units are handed out and finished, and their results (rank 0's
  // computing thread copies the inputs of what it takes).
  std::mutex m;
  std::vector<char> taken(n, 0), finished_unit(n, 0);
  std::size_t handed = 0;
  std::vector<ordered_json> results(n);
  std::deque<std::pair<std::size_t, ordered_json>> local;  // rank 0's finished units
  constexpr long long kNone = -1, kWait = -2;  // no unit left; none ready yet
  // The longest unit whose inputs are finished, with them.
  auto take = [&](std::vector<ordered_json>& inputs) -> long long {
    std::lock_guard<std::mutex> lock(m);
    if (handed == n) return kNone;
    for (const std::size_t i : order) {
      if (taken[i]) continue;
      const auto& need = needs(u, i);
      if (!std::all_of(need.begin(), need.end(), [&](std::size_t j) { return finished_unit[j] != 0; })) continue;
      taken[i] = 1, ++handed;
      inputs.clear();
      for (const std::size_t j : need) inputs.push_back(results[j]);
      return static_cast<long long>(i);
    }
    return kWait;
  };

  // Rank 0 computes too, on a thread of its own; this thread only talks MPI.
  std::thread own([&] {
    std::vector<ordered_json> inputs;
    for (long long i; (i = take(inputs)) != kNone;) {
      if (i == kWait) {
        std::this_thread::sleep_for(kPoll);
        continue;
      }
      ordered_json r = compute(u, static_cast<std::size_t>(i), inputs);
      std::lock_guard<std::mutex> lock(m);
      local.emplace_back(static_cast<std::size_t>(i), std::move(r));
    }
  });

  std::size_t remaining = n;
  int working = g_size - 1;  // ranks that have not been told "no more work"
  std::deque<int> idle;      // ranks waiting for a unit
  std::exception_ptr failure;
  auto finished = [&](std::size_t i, ordered_json r) {
    {
      std::lock_guard<std::mutex> lock(m);
      results[i] = std::move(r);
      finished_unit[i] = 1;
    }
    --remaining;
    if (failure) return;
    try {
      if (u.done) u.done(i, results[i]);
    } catch (...) {  // e.g. the checkpoint cannot be written: stop, and say why at the end
      failure = std::current_exception();
      // Units not handed out yet never will be: nothing waits for them.
      std::lock_guard<std::mutex> lock(m);
      for (std::size_t k = 0; k < n; ++k)
        if (!taken[k]) taken[k] = 1, ++handed, --remaining;
    }
  };
  while (remaining > 0 || working > 0) {
    bool busy = false;
    std::deque<std::pair<std::size_t, ordered_json>> ours;
    {
      std::lock_guard<std::mutex> lock(m);
      ours.swap(local);
    }
    for (auto& [i, r] : ours) finished(i, std::move(r)), busy = true;
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      busy = true;
      int count = 0;
      MPI_Get_count(&st, MPI_CHAR, &count);
      std::string message(static_cast<std::size_t>(count), '\0');
      MPI_Recv(message.data(), count, MPI_CHAR, st.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      const std::size_t newline = message.find('\n');
      STABGEOM_CHECK(newline != std::string::npos, "a unit result from rank " + std::to_string(st.MPI_SOURCE) + " has no header");
      const long long unit = std::stoll(message.substr(0, newline));
      if (unit >= 0) {
        STABGEOM_CHECK(static_cast<std::size_t>(unit) < n && taken[static_cast<std::size_t>(unit)] &&
                           !finished_unit[static_cast<std::size_t>(unit)],
                       "rank " + std::to_string(st.MPI_SOURCE) + " returned a unit it was not given");
        finished(static_cast<std::size_t>(unit), ordered_json::parse(message.begin() + static_cast<long>(newline) + 1, message.end()));
      }
      idle.push_back(st.MPI_SOURCE);
    }
    // Every waiting rank gets the longest ready unit, or "no more work".
    while (!idle.empty()) {
      std::vector<ordered_json> inputs;
      const long long i = take(inputs);
      if (i == kWait) break;
      const std::string assign = std::to_string(i) + " " + (u.interrupt && u.interrupt->load() ? "1" : "0") + "\n" +
                                 ordered_json(inputs).dump();
      if (i == kNone) --working;
      MPI_Send(assign.data(), static_cast<int>(assign.size()), MPI_CHAR, idle.front(), kAssign, MPI_COMM_WORLD);
      idle.pop_front();
      busy = true;
    }
    if (!busy) std::this_thread::sleep_for(kPoll);
  }
  own.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}
#endif

}  // namespace

void start([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef STABGEOM_HAVE_MPI
  if (!launched_by_mpi()) return;
  int provided = 0;
  // Only the main thread calls MPI (rank 0's computing thread never does).
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  g_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
#endif
}

void finish() {
#ifdef STABGEOM_HAVE_MPI
  if (!g_started) return;
  polite_barrier();
  MPI_Finalize();
  g_started = false;
#endif
}

void abort_all(int code) {
#ifdef STABGEOM_HAVE_MPI
  if (g_started) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

int rank() { return g_rank; }
int size() { return g_size; }
bool built_with_mpi() {
#ifdef STABGEOM_HAVE_MPI
  return true;
#else
  return false;
#endif
}

void set_distributed() { g_distributed = true; }
bool distributed() { return g_distributed; }

void agree_setup(const std::function<void()>& f) {
  std::exception_ptr mine;
  try {
    f();
  } catch (...) {
    mine = std::current_exception();
  }
  if (g_size == 1) {
    if (mine) std::rethrow_exception(mine);
    return;
  }
#ifdef STABGEOM_HAVE_MPI
  // The lowest rank that failed, or g_size when none did.
  int failed = mine ? g_rank : g_size, lowest = g_size;
  MPI_Allreduce(&failed, &lowest, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (lowest == g_size) return;
  if (lowest == 0 && g_rank != 0) throw QuietExit{2};
  if (mine && g_rank == 0) std::rethrow_exception(mine);
  if (mine) {  // this rank alone: it says why (main prints nothing for ranks other than 0)
    try {
      std::rethrow_exception(mine);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "stabgeom (rank %d): %s\n", g_rank, e.what());
    }
    throw QuietExit{2};
  }
  if (g_rank == 0)
    fail("rank-failed", "rank " + std::to_string(lowest), "", "that rank could not set up the run (its message is above)",
         "every rank to read the same options and files");
  throw QuietExit{2};
#endif
}

void share([[maybe_unused]] std::vector<std::uint64_t>& v) {
#ifdef STABGEOM_HAVE_MPI
  if (g_size == 1) return;
  std::uint64_t n = v.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  v.resize(n);
  MPI_Bcast(v.data(), static_cast<int>(n), MPI_UINT64_T, 0, MPI_COMM_WORLD);
#endif
}

std::vector<ordered_json> run(const Units& u) {
  const std::size_t n = u.cost.size();
  if (g_size == 1) {  // one process: the units in order, as a plain run
    std::vector<ordered_json> results(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<ordered_json> inputs;
      for (const std::size_t j : needs(u, i)) {
        STABGEOM_CHECK(j < i, "a unit needs a later one");
        inputs.push_back(results[j]);
      }
      results[i] = compute(u, i, inputs);
      if (u.done) u.done(i, results[i]);
    }
    return results;
  }
#ifdef STABGEOM_HAVE_MPI
  if (g_rank != 0) {
    worker(u);
    return {};
  }
  return coordinate(u);
#else
  return {};
#endif
}

const ordered_json& raise(const ordered_json& result) {
  if (result.contains("error")) {
    const ordered_json& e = result["error"];
    throw Error(e.at("id").get<std::string>(), e.at("place").get<std::string>(), e.at("read").get<std::string>(),
                e.at("reason").get<std::string>(), e.at("expected").get<std::string>());
  }
  if (result.contains("stopped")) throw Stopped{result["stopped"].get<int>()};
  if (result.contains("internal")) throw InternalError(result["internal"].get<std::string>());
  STABGEOM_CHECK(result.contains("ok"), "a unit's result is neither ok nor an error");
  return result["ok"];
}

}  // namespace stabgeom::run::cluster
