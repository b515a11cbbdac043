// Running an external program (QEPCAD B, rsvg-convert) on an input and capturing what it
// writes: one place for posix_spawn, scratch files and timeouts.
#pragma once

#include <string>
#include <vector>

namespace stabgeom::proofs {

struct ProgramRun {
  bool started = false;    // false: it never ran (no scratch directory, or spawn_error)
  int spawn_error = 0;     // posix_spawnp's error number when the program could not start
  bool timed_out = false;  // killed (with its whole process group) at the timeout
  bool stopped = false;    // killed (the same) because stabgeom was asked to stop (geom/stop.hpp)
  int status = 0;          // waitpid's status
  std::string output;      // its standard output, and its standard error with merge_stderr
  bool exited_cleanly() const;  // started, not timed out or stopped, exit status 0
};

// Runs argv (argv[0] looked up on the PATH) with `input` on its standard input. Input and
// output pass through files in a fresh directory under TMPDIR, removed afterwards. With
// The program runs in its own process group; with timeout > 0 (seconds) the group is killed
// when the time is up, and always when a stop is requested (SIGINT, SIGTERM: its scratch
// files are removed all the same; the caller sees `stopped`). Without merge_stderr its
// standard error goes to /dev/null.
ProgramRun run_program(const std::vector<std::string>& argv, const std::string& input, double timeout, bool merge_stderr);

}  // namespace stabgeom::proofs
