#include "proofs/subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "geom/stop.hpp"

extern char** environ;

namespace stabgeom::proofs {

bool ProgramRun::exited_cleanly() const {
  return started && !timed_out && !stopped && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

ProgramRun run_program(const std::vector<std::string>& argv, const std::string& input, double timeout, bool merge_stderr) {
  ProgramRun r;
  const char* tmp = std::getenv("TMPDIR");
  std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/stabgeom-run-XXXXXX";
  if (argv.empty() || !::mkdtemp(dir.data())) return r;
  const std::string in = dir + "/input", out = dir + "/output";
  bool written = false;
  {
    std::ofstream f(in, std::ios::binary);
    f << input;
    written = static_cast<bool>(f);
  }
  if (written) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, in.c_str(), O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (merge_stderr) posix_spawn_file_actions_adddup2(&actions, 1, 2);
    else posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    // Its own group: a timeout or a stop (SIGINT, SIGTERM to stabgeom) kills all of it.
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
    std::vector<std::string> args = argv;
    std::vector<char*> cargs;
    for (auto& a : args) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    pid_t pid = 0;
    r.spawn_error = posix_spawnp(&pid, cargs[0], &actions, &attr, cargs.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (r.spawn_error == 0) {
      r.started = true;
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout > 0 ? timeout : 0);
      for (;;) {
        const pid_t w = ::waitpid(pid, &r.status, WNOHANG);
        if (w == pid || (w < 0 && errno != EINTR)) break;
        const bool late = timeout > 0 && std::chrono::steady_clock::now() > deadline;
        if (late || stop_requested()) {
          r.timed_out = late;
          r.stopped = !late;
          ::kill(-pid, SIGKILL);
          while (::waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
          }
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      std::ifstream f(out, std::ios::binary);
      std::ostringstream s;
      s << f.rdbuf();
      r.output = s.str();
    }
  }
  std::remove(in.c_str());
  std::remove(out.c_str());
  ::rmdir(dir.c_str());
  return r;
}

}  // namespace stabgeom::proofs
