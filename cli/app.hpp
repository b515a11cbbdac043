// One command line of stabgeom, as the executable runs it (cli/main.cpp) and as the Python
// module calls it (python/): parse, run, print, and the exit code. Exit codes: 0 the command
// ran; 1 an expectation failed (check); 2 bad input (message on stderr, nothing on stdout);
// 3 a time limit (--seconds) left the answer undecided; 70 an internal error; 130 / 143
// stopped by SIGINT / SIGTERM. Everything printed passes reports::visible().
#pragma once

#include <ostream>

namespace stabgeom::cli {

// argv[0] is the program's name. Output goes to `out` only once the command succeeded (on
// an error nothing is half-written); messages go to `err`.
int run_command_line(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace stabgeom::cli
