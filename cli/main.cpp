// The stabgeom executable: the signal handlers, the cluster (MPI) around one command line
// (cli/app.hpp), nothing more.
//
// Exit codes: 0 the command ran; 2 bad input (message on stderr, nothing on stdout);
// 3 a time limit (--seconds) left the answer undecided; 70 an internal error (a bug:
// message on stderr, nothing on stdout); 130 / 143 stopped by SIGINT / SIGTERM (long
// exact work polls for it; a second signal kills at once).
//
// Under mpirun every rank runs this; only rank 0 prints (run/cluster.hpp).
#include <csignal>
#include <iostream>

#include "cli/app.hpp"
#include "geom/stop.hpp"
#include "run/cluster.hpp"

namespace {

// The first SIGINT / SIGTERM asks long work to stop (geom/stop.hpp); a second one, while
// the first is still being honoured, kills at once.
extern "C" void on_stop_signal(int sig) {
  if (stabgeom::stop_requested()) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  stabgeom::request_stop(sig);
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  stabgeom::run::cluster::start(argc, argv);
  const int rc = stabgeom::cli::run_command_line(argc, argv, std::cout, std::cerr);
  stabgeom::run::cluster::finish();
  return rc;
}
