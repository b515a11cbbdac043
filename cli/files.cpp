#include "cli/files.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "geom/error.hpp"
#include "reports/output.hpp"

namespace stabgeom::cli {

void write_file(const std::string& path, const std::string& content, const std::string& option) {
  reports::write_file_atomically(path, content, option);
}

namespace {

// A unique scratch file in TMPDIR, removed when this goes out of scope.
struct Scratch {
  std::string path;
  Scratch() {
    const char* dir = std::getenv("TMPDIR");
    path = std::string(dir && *dir ? dir : "/tmp") + "/stabgeom-png-XXXXXX";
    const int fd = ::mkstemp(path.data());
    if (fd < 0) path.clear();
    else ::close(fd);
  }
  ~Scratch() {
    if (!path.empty()) std::remove(path.c_str());
  }
};

}  // namespace

void write_png(const std::string& path, const std::string& svg, const std::string& option) {
  const Scratch in, out;
  if (in.path.empty() || out.path.empty()) fail("cannot-write", option, path, "no scratch file for the conversion", "a writable TMPDIR");
  write_file(in.path, svg, option);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, in.path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.path.c_str(), O_WRONLY | O_TRUNC, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  char prog[] = "rsvg-convert", format[] = "--format=png";
  char* argv[] = {prog, format, nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, prog, &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    fail("cannot-write", option, path, "rsvg-convert cannot be run (" + std::string(std::strerror(rc)) + ")",
         "rsvg-convert on the PATH (Debian package librsvg2-bin; tools/install-deps.sh installs it)");
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::string png;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !read_file(out.path, png) || png.empty())
    fail("cannot-write", option, path, "rsvg-convert could not render the plot", "a working rsvg-convert");
  write_file(path, png, option);
}

bool read_file(const std::string& path, std::string& content) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  content = s.str();
  return true;
}

}  // namespace stabgeom::cli
