// Scale-out on MPI (Open MPI): one binary, many ranks, the same bytes as one process.
//
// `mpirun -n N stabgeom verify|prove|check ...` (or `srun` under Slurm) starts N copies of
// the same command. Each parses and validates its options; rank 0 then hands out the
// command's work units from a dynamic queue, longest expected first, runs units itself
// on a second thread, records each finished unit (the checkpoint), and merges the results
// in the units' fixed order. A unit may need others' results (a proof's verdict needs its
// back-ends' answers): it waits for them, and they travel with it to its rank. The other
// ranks only compute units and print nothing. Without mpirun (MPI's environment variables
// absent), or in a build without MPI, a process is one rank of one and runs the units in
// order, as it always did.
//
// Results travel as JSON text; what a unit computes must be rebuilt from it on rank 0
// (the callers check that the rebuilt verdict prints as the unit printed it).
#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace stabgeom::run::cluster {

// Starts MPI when this process is one rank of an MPI job; a no-op otherwise.
void start(int& argc, char**& argv);
// Ends MPI (after a barrier that sleeps rather than spins); a no-op when not started.
void finish();
// Ends every rank at once (MPI_Abort) when rank 0 cannot go on; a no-op when not started.
[[noreturn]] void abort_all(int code);

int rank();  // 0 alone
int size();  // 1 alone
bool built_with_mpi();

// Commands that share out work (verify, prove, check FILE...) say so when parsed; the
// other commands run on rank 0 only.
void set_distributed();
bool distributed();

// Thrown on ranks other than 0 when the run's set-up failed on rank 0: rank 0 prints the
// error, the others end with its exit code and print nothing.
struct QuietExit {
  int code;
};

// Runs `f`, the set-up of a distributed command (validation, input files), on every rank
// and agrees on its outcome: if it failed on rank 0, rank 0 rethrows and the others throw
// QuietExit{2}; if it failed only elsewhere, that rank rethrows and rank 0 fails with
// rank-failed. Collective: every rank must call it at the same point.
void agree_setup(const std::function<void()>& f);

// Rank 0's `v` on every rank (which of the units a checkpoint left to do). Collective.
void share(std::vector<std::uint64_t>& v);

// The work of a command, cut into units 0 … n-1.
struct Units {
  std::vector<double> cost;  // expected cost of each unit (only the order matters)
  // The units each unit needs the results of (indices smaller than its own; none where
  // `after` is empty or shorter). A unit is handed out once they are finished.
  std::vector<std::vector<std::size_t>> after;
  // Computes unit i on any rank, from the results of after[i] (in that order, as run()
  // returns them: {"ok": ...} or an error). An Error or another exception is caught and
  // travels as the unit's result ({"error": ...} or {"internal": ...}); raise() rethrows it.
  std::function<nlohmann::ordered_json(std::size_t, const std::vector<nlohmann::ordered_json>&)> work;
  // Rank 0, main thread: unit i is finished (in the order units finish).
  std::function<void(std::size_t, const nlohmann::ordered_json&)> done;
  // Set by a signal handler; rank 0 passes it on with each unit it hands out, so that a
  // stop reaches every rank even where the scheduler signals rank 0 alone.
  std::atomic<bool>* interrupt = nullptr;
};

// Runs every unit once across the ranks. On rank 0, the results by unit index, each with
// the unit's wall time ("seconds"); on the other ranks, an empty vector. Collective.
std::vector<nlohmann::ordered_json> run(const Units& units);

// A result that is an error: rethrows it (Error or InternalError); otherwise returns it.
const nlohmann::ordered_json& raise(const nlohmann::ordered_json& result);

}  // namespace stabgeom::run::cluster
