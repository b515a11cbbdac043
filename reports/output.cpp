#include "reports/output.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include "geom/error.hpp"
#include "proofs/subprocess.hpp"

namespace stabgeom::reports {
namespace fs = std::filesystem;
namespace {

std::string strip_slashes(std::string s) {
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

std::string parent_of(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : ".";
}

bool empty_directory(const std::string& dir) {
  DIR* d = ::opendir(dir.c_str());
  if (!d) return false;
  bool empty = true;
  while (const dirent* e = ::readdir(d))
    if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) {
      empty = false;
      break;
    }
  ::closedir(d);
  return empty;
}

bool is_report(const std::string& dir) {
  struct stat st;
  return ::lstat((dir + "/" + kReportMarker).c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// A directory the process may create entries in. Root passes access() everywhere, so the
// mode bits are read too: a directory nobody may write is read-only to stabgeom as well.
bool writable_directory(const std::string& dir, const struct stat& st) {
  return ::access(dir.c_str(), W_OK | X_OK) == 0 && (st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) != 0;
}

[[noreturn]] void refuse(const std::string& option, const std::string& dir, const std::string& reason,
                         const std::string& expected) {
  fail("cannot-write", option, dir, reason, expected);
}

void fsync_path(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd >= 0) ::fsync(fd), ::close(fd);
}

}  // namespace

void fault_point(const char* name) {
  const char* f = std::getenv("STABGEOM_FAULT");
  if (!f) return;
  const std::string spec = f;
  const std::size_t colon = spec.find(':');
  if (spec.substr(0, colon) != name) return;
  // Only in one rank of an MPI job (Open MPI's or PMIx's rank variable), if asked.
  if (const char* want = std::getenv("STABGEOM_FAULT_RANK")) {
    const char* r = std::getenv("OMPI_COMM_WORLD_RANK");
    if (!r) r = std::getenv("PMIX_RANK");
    if (!r || std::strcmp(r, want) != 0) return;
  }
  static std::atomic<long> passed{0};
  const long at = colon == std::string::npos ? 1 : std::atol(spec.c_str() + colon + 1);
  if (++passed >= at) ::kill(::getpid(), SIGKILL);
}

std::string check_report_dir(const std::string& dir, const std::string& option) {
  if (dir.empty()) fail("bad-usage", option, dir, "an empty path", "a directory to write the report to");
  const std::string target = strip_slashes(dir);
  const std::string name = fs::path(target).filename().string();
  if (target == "/" || name == "." || name == "..")
    fail("bad-usage", option, dir, "not a directory that can be replaced", "a path such as reports/run1");
  const std::string parent = parent_of(target);
  struct stat st;
  if (::stat(parent.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    refuse(option, dir, "its parent directory " + parent + " does not exist", "a path in an existing directory");
  if (!writable_directory(parent, st))
    refuse(option, dir, "its parent directory " + parent + " is not writable", "a path in a writable directory");
  if (::lstat(target.c_str(), &st) != 0) {
    if (errno == ENOENT) return target;  // a new directory
    refuse(option, dir, std::string("it cannot be read: ") + std::strerror(errno), "a new path or a stabgeom report");
  }
  if (S_ISLNK(st.st_mode))
    refuse(option, dir, "it is a symbolic link, which would be replaced by the report",
           "a new path or a stabgeom report directory");
  if (!S_ISDIR(st.st_mode))
    refuse(option, dir, "it is a file, not a stabgeom report; nothing is replaced but a report",
           "a new path or a stabgeom report directory");
  if (!writable_directory(target, st)) refuse(option, dir, "it is read-only", "a writable directory or a new path");
  if (!is_report(target) && !empty_directory(target))
    refuse(option, dir,
           std::string("it holds files but no stabgeom report (no ") + kReportMarker +
               " marker); nothing is replaced but a report",
           "a new path, an empty directory or a stabgeom report directory");
  return target;
}

namespace {

// Temporary names carry the writer's process id: ".NAME.stabgeom-PID-XXXXXX".
std::string temporary_prefix(const std::string& target) { return "." + fs::path(target).filename().string() + ".stabgeom-"; }

// The mkdtemp / mkstemp template of a temporary beside `target`: "DIR/.NAME.stabgeom-PID-TAGXXXXXX".
std::string temporary_template(const std::string& target, const char* tag = "") {
  return parent_of(target) + "/" + temporary_prefix(target) + std::to_string(::getpid()) + "-" + tag + "XXXXXX";
}

// Temporaries left by a killed run (their process is gone) are removed; a live run's are not.
void remove_stale_temporaries(const std::string& target) {
  const std::string prefix = temporary_prefix(target);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent_of(target), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
  }
}

}  // namespace

std::string make_temporary_dir(const std::string& dir, const std::string& option) {
  remove_stale_temporaries(dir);
  std::string tmp = temporary_template(dir);
  if (!::mkdtemp(tmp.data()))
    refuse(option, dir, std::string("a temporary directory cannot be made beside it: ") + std::strerror(errno),
           "a path in a writable directory");
  return tmp;
}

void remove_temporary(const std::string& tmp) {
  std::error_code ec;
  fs::remove_all(tmp, ec);
}

void swap_into_place(const std::string& tmp, const std::string& dir, const std::string& option) {
  {
    std::FILE* f = std::fopen((tmp + "/" + kReportMarker).c_str(), "w");
    const bool ok = f && std::fputs("a stabgeom report: stabgeom verify --out / prove --out replace this directory\n", f) >= 0;
    if (f) std::fclose(f);
    if (!ok) {
      remove_temporary(tmp);
      refuse(option, dir, "the report cannot be written", "a writable directory");
    }
  }
  fsync_path(tmp, O_RDONLY | O_DIRECTORY);
  fault_point("report-written");
  for (int attempt = 0; attempt < 8; ++attempt) {
    struct stat st;
    if (::lstat(dir.c_str(), &st) != 0) {
      // A new directory: in place only if nobody made one meanwhile.
      if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_NOREPLACE) == 0) {
        fsync_path(parent_of(dir), O_RDONLY | O_DIRECTORY);
        return;
      }
      if (errno == EEXIST) continue;  // a concurrent run was first: replace its report
      if (errno != EINVAL && errno != ENOSYS) break;
      if (std::rename(tmp.c_str(), dir.c_str()) == 0) return;
      break;
    }
    // Something is there now (perhaps a concurrent run's report): the same rules again.
    if (!S_ISDIR(st.st_mode) || (!is_report(dir) && !empty_directory(dir))) {
      remove_temporary(tmp);
      refuse(option, dir, "it changed while the report was written, and is no stabgeom report now",
             "a new path or a stabgeom report directory");
    }
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) == 0) {
      fsync_path(parent_of(dir), O_RDONLY | O_DIRECTORY);
      fault_point("report-swapped");
      remove_temporary(tmp);  // now the old report
      return;
    }
    if (errno == ENOENT) continue;  // it went away meanwhile
    if (errno != EINVAL && errno != ENOSYS) break;
    // No RENAME_EXCHANGE on this file system: two renames (not atomic; see output.hpp).
    std::string old = temporary_template(dir, "old-");
    if (!::mkdtemp(old.data()) || std::rename(dir.c_str(), old.c_str()) != 0) break;
    if (std::rename(tmp.c_str(), dir.c_str()) != 0) {
      std::rename(old.c_str(), dir.c_str());
      break;
    }
    remove_temporary(old);
    return;
  }
  const std::string why = std::strerror(errno);
  remove_temporary(tmp);
  refuse(option, dir, "the report cannot be put in place: " + why, "a writable directory");
}

void write_file_atomically(const std::string& path, const std::string& content, const std::string& option) {
  if (path.empty()) fail("bad-usage", option, path, "an empty path", "a file to write");
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    refuse(option, path, "it is a directory", "a file path");
  remove_stale_temporaries(path);
  std::string tmp = temporary_template(path);
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) refuse(option, path, "the file cannot be written", "a path in a writable directory");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, ::stat(path.c_str(), &st) == 0 ? (st.st_mode & 07777) : (0666 & ~mask));  // as a plain write would
  std::size_t done = 0;
  bool ok = true;
  while (ok && done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<std::size_t>(n);
  }
  ok = ok && ::fsync(fd) == 0;
  ok = (::close(fd) == 0) && ok;
  fault_point("file-written");
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    refuse(option, path, "the file cannot be written", "a writable path");
  }
}

void write_png(const std::string& path, const std::string& svg, const std::string& option) {
  const proofs::ProgramRun r = proofs::run_program({"rsvg-convert", "--format=png"}, svg, 0, false);
  if (!r.started && r.spawn_error != 0)
    fail("cannot-write", option, path, "rsvg-convert cannot be run (" + std::string(std::strerror(r.spawn_error)) + ")",
         "rsvg-convert on the PATH (Debian package librsvg2-bin; tools/install-deps.sh installs it)");
  if (!r.started) fail("cannot-write", option, path, "no scratch file for the conversion", "a writable TMPDIR");
  if (!r.exited_cleanly() || r.output.empty())
    fail("cannot-write", option, path, "rsvg-convert could not render the plot", "a working rsvg-convert");
  write_file_atomically(path, r.output, option);
}

bool read_file(const std::string& path, std::string& content) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  content = s.str();
  return true;
}

}  // namespace stabgeom::reports
