#include "reports/output.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <ctime>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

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

constexpr const char* kMarkerFirstLine =
    "a stabgeom report: stabgeom verify --out / prove --out replace this directory, and only the files listed here";

// Every file and directory below `dir`, relative, sorted (the marker's list).
std::vector<std::string> entries_below(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string rel = fs::relative(it->path(), dir, ec).string();
    if (rel != kReportMarker) out.push_back(rel + (it->is_directory() && !it->is_symlink() ? "/" : ""));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The first entry of a report directory that stabgeom did not write: not in its marker's
// list (a marker without one, from before lists, allows the names a report has).
std::optional<std::string> foreign_entry(const std::string& dir) {
  std::string marker;
  if (!read_file(dir + "/" + kReportMarker, marker)) return std::string(kReportMarker);
  std::set<std::string> listed;
  std::istringstream in(marker);
  std::string line;
  std::getline(in, line);
  const bool has_list = line == kMarkerFirstLine;
  while (std::getline(in, line))
    if (!line.empty()) listed.insert(line);
  for (const std::string& e : entries_below(dir)) {
    if (e == kLockName) continue;  // a run killed right after its swap
    if (has_list ? listed.count(e) > 0 : (e.rfind("claims/", 0) == 0 || e == "index.html" || e == "report.json" ||
                                           e == "run.json" || e == "junit.xml" || e == "store.json"))
      continue;
    return e;
  }
  return std::nullopt;
}

// A mount point (or the root): renaming it away fails (EBUSY), so it is refused up front.
bool mount_point(const std::string& dir, const struct stat& st) {
  struct stat up;
  return ::stat((dir + "/..").c_str(), &up) == 0 && (up.st_dev != st.st_dev || up.st_ino == st.st_ino);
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
  if (mount_point(target, st))
    refuse(option, dir, "it is a mount point, which cannot be replaced", "a new path or a directory inside it");
  if (!is_report(target) && !empty_directory(target))
    refuse(option, dir,
           std::string("it holds files but no stabgeom report (no ") + kReportMarker +
               " marker); nothing is replaced but a report",
           "a new path, an empty directory or a stabgeom report directory");
  if (is_report(target))
    if (const auto e = foreign_entry(target))
      refuse(option, dir, "it holds " + *e + ", which stabgeom did not write (it is not in the report's " + kReportMarker +
                              "); replacing the report would delete it",
             "the file moved out of the report, or another directory");
  return target;
}

namespace {

// Temporary names carry the writer's host and process id, for a reader:
// ".NAME.stabgeom-HOST-PID-XXXXXX". Whether one is live is told by a lock, not by the id.
std::string temporary_prefix(const std::string& target) { return "." + fs::path(target).filename().string() + ".stabgeom-"; }

std::string host_name() {
  char h[256] = {};
  if (::gethostname(h, sizeof h - 1) != 0 || !h[0]) return "host";
  std::string s(h);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.') c = '_';
  return s;
}

// A temporary is made under an "init" name, locked, and only then renamed to its own name,
// so that every temporary under its own name carries its lock from the start.
constexpr const char* kInitTag = "init-";

// The mkdtemp / mkstemp template of a temporary beside `target`.
std::string temporary_template(const std::string& target, const char* tag = "") {
  return parent_of(target) + "/" + temporary_prefix(target) + host_name() + "-" + std::to_string(::getpid()) + "-" + tag +
         "XXXXXX";
}

// The init name of a temporary, and its own name: the same with the tag dropped.
std::string init_template(const std::string& target) {
  return parent_of(target) + "/" + temporary_prefix(target) + kInitTag + host_name() + "-" + std::to_string(::getpid()) +
         "-XXXXXX";
}
std::string own_name(const std::string& init, const std::string& target) {
  const std::string from = temporary_prefix(target) + kInitTag;
  const std::size_t at = init.rfind(from);
  return init.substr(0, at) + temporary_prefix(target) + init.substr(at + from.size());
}

// The live writer holds a write lock on its temporary (a file's own, a directory's
// DIR/.stabgeom-lock) for as long as it writes: an open-file-description lock (F_OFD_SETLK),
// which the file system shares between hosts (NFS, Lustre), which closing another
// descriptor does not drop, and which the kernel drops when the writer dies however it dies.
bool lock_fd(int fd) {
  struct flock l = {};
  l.l_type = F_WRLCK;
  l.l_whence = SEEK_SET;
#ifdef F_OFD_SETLK
  return ::fcntl(fd, F_OFD_SETLK, &l) == 0;
#else
  return ::fcntl(fd, F_SETLK, &l) == 0;
#endif
}

std::mutex held_mutex;
std::map<std::string, int>& held() {  // temporary -> the descriptor that holds its lock
  static std::map<std::string, int> m;
  return m;
}

void hold(const std::string& tmp, int fd) {
  std::lock_guard<std::mutex> g(held_mutex);
  held()[tmp] = fd;
}

void release(const std::string& tmp) {
  std::lock_guard<std::mutex> g(held_mutex);
  if (const auto it = held().find(tmp); it != held().end()) ::close(it->second), held().erase(it);
}

// A temporary whose writer is provably gone: its lock can be taken. (Under an init name,
// where a writer spends microseconds: one older than an hour.)
bool provably_dead(const fs::path& p, bool init) {
  struct stat st;
  if (::lstat(p.c_str(), &st) != 0) return false;
  if (init) return std::time(nullptr) - st.st_mtime > 3600;
  const std::string lock = S_ISDIR(st.st_mode) ? (p / kLockName).string() : S_ISREG(st.st_mode) ? p.string() : "";
  if (lock.empty()) return false;
  const int fd = ::open(lock.c_str(), O_RDWR | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;  // no lock file: not provably dead (an older stabgeom's): kept
  const bool dead = lock_fd(fd);
  ::close(fd);
  return dead;
}

// Temporaries left by a killed run are removed; a live run's (here or on another host) are not.
void remove_stale_temporaries(const std::string& target) {
  const std::string prefix = temporary_prefix(target);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent_of(target), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    if (provably_dead(e.path(), name.rfind(prefix + kInitTag, 0) == 0)) fs::remove_all(e.path(), ec);
  }
}

}  // namespace

std::string make_temporary_dir(const std::string& dir, const std::string& option) {
  remove_stale_temporaries(dir);
  std::string init = init_template(dir);
  if (!::mkdtemp(init.data()))
    refuse(option, dir, std::string("a temporary directory cannot be made beside it: ") + std::strerror(errno),
           "a path in a writable directory");
  const int fd = ::open((init + "/" + kLockName).c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  const std::string tmp = own_name(init, dir);
  if (fd < 0 || !lock_fd(fd) || std::rename(init.c_str(), tmp.c_str()) != 0) {
    if (fd >= 0) ::close(fd);
    std::error_code ec;
    fs::remove_all(init, ec);
    refuse(option, dir, "a temporary directory cannot be made and locked beside it", "a file system with fcntl locks");
  }
  hold(tmp, fd);
  return tmp;
}

void remove_temporary(const std::string& tmp) {
  std::error_code ec;
  fs::remove_all(tmp, ec);
  release(tmp);
}

namespace {
// The new report is in place: its lock file goes, then the lock.
void placed(const std::string& tmp, const std::string& dir) {
  ::unlink((dir + "/" + kLockName).c_str());
  release(tmp);
}
}  // namespace

void swap_into_place(const std::string& tmp, const std::string& dir, const std::string& option) {
  {
    // The marker lists what this run wrote: only those are replaced next time.
    std::string marker = std::string(kMarkerFirstLine) + "\n";
    for (const std::string& e : entries_below(tmp))
      if (e != std::string(kLockName)) marker += e + "\n";
    std::FILE* f = std::fopen((tmp + "/" + kReportMarker).c_str(), "w");
    const bool ok = f && std::fputs(marker.c_str(), f) >= 0;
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
        placed(tmp, dir);
        return;
      }
      if (errno == EEXIST) continue;  // a concurrent run was first: replace its report
      if (errno != EINVAL && errno != ENOSYS) break;
      if (std::rename(tmp.c_str(), dir.c_str()) == 0) {
        placed(tmp, dir);
        return;
      }
      break;
    }
    // Something is there now (perhaps a concurrent run's report): the same rules again.
    if (!S_ISDIR(st.st_mode) || (!is_report(dir) && !empty_directory(dir)) || (is_report(dir) && foreign_entry(dir))) {
      remove_temporary(tmp);
      refuse(option, dir, "it changed while the report was written, and is no stabgeom report now",
             "a new path or a stabgeom report directory");
    }
    // The old report is locked too before the exchange puts it at the temporary name, so
    // that a kill after the exchange leaves a temporary that is provably dead.
    const int old_lock = ::open((dir + "/" + kLockName).c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
    if (old_lock < 0 || !lock_fd(old_lock)) {
      if (old_lock >= 0) ::close(old_lock);
      ::usleep(100000);  // a concurrent run is replacing it: the same rules again, soon
      continue;
    }
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) == 0) {
      fsync_path(parent_of(dir), O_RDONLY | O_DIRECTORY);
      fault_point("report-swapped");
      placed(tmp, dir);
      std::error_code ec;
      fs::remove_all(tmp, ec);  // now the old report
      ::close(old_lock);
      return;
    }
    ::unlink((dir + "/" + kLockName).c_str());
    ::close(old_lock);
    if (errno == ENOENT) continue;  // it went away meanwhile
    if (errno != EINVAL && errno != ENOSYS) break;
    // No RENAME_EXCHANGE on this file system: two renames (not atomic; see output.hpp).
    std::string old = temporary_template(dir, "old-");
    if (!::mkdtemp(old.data()) || std::rename(dir.c_str(), old.c_str()) != 0) break;
    if (std::rename(tmp.c_str(), dir.c_str()) != 0) {
      std::rename(old.c_str(), dir.c_str());
      break;
    }
    std::error_code ec;
    fs::remove_all(old, ec);
    placed(tmp, dir);
    return;
  }
  const std::string why = std::strerror(errno);
  remove_temporary(tmp);
  refuse(option, dir, "the report cannot be put in place: " + why, "a writable directory");
}

std::string file_target(const std::string& given, const std::string& option) {
  if (given.empty()) fail("bad-usage", option, given, "an empty path", "a file to write");
  // A symbolic link is written through: its target is replaced, the link stays.
  std::string path = given;
  struct stat st;
  // Followed link by link, so that a link to a file not yet written (a first checkpoint)
  // resolves too; a relative target is read from the link's directory.
  for (int hops = 0; ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode); ++hops) {
    std::error_code ec;
    const fs::path target = fs::read_symlink(path, ec);
    if (ec || hops == 40) refuse(option, given, "its symbolic link cannot be resolved", "a file path");
    path = (target.is_absolute() ? target : fs::path(path).parent_path() / target).lexically_normal().string();
    if (path.empty()) path = ".";
  }
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) refuse(option, given, "it is a directory", "a file path");
    // A device, a FIFO or a socket (/dev/null, /dev/stdout) is never replaced by a file.
    if (!S_ISREG(st.st_mode))
      refuse(option, given, "it is not a regular file (a device, a FIFO or a socket), which a file would replace",
             "a new path or a regular file");
  } else if (errno != ENOENT) {
    refuse(option, given, std::string("it cannot be read: ") + std::strerror(errno), "a file path");
  }
  struct stat up;
  const std::string parent = parent_of(path);
  if (::stat(parent.c_str(), &up) != 0 || !S_ISDIR(up.st_mode))
    refuse(option, given, "its directory " + parent + " does not exist", "a path in an existing directory");
  if (!writable_directory(parent, up))
    refuse(option, given, "its directory " + parent + " is not writable", "a path in a writable directory");
  return path;
}

void write_file_atomically(const std::string& given, const std::string& content, const std::string& option) {
  const std::string path = file_target(given, option);
  struct stat st;
  remove_stale_temporaries(path);
  std::string init = init_template(path);
  const int fd = ::mkstemp(init.data());
  if (fd < 0) refuse(option, given, "the file cannot be written", "a path in a writable directory");
  const std::string tmp = own_name(init, path);
  if (!lock_fd(fd) || std::rename(init.c_str(), tmp.c_str()) != 0) {  // locked while it is a temporary
    ::close(fd);
    std::remove(init.c_str());
    refuse(option, given, "the file cannot be written (no lock for its temporary)", "a file system with fcntl locks");
  }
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
  fault_point("file-written");
  // Renamed while its lock is held, so no cleaner can take it for a dead run's.
  ok = ok && std::rename(tmp.c_str(), path.c_str()) == 0;
  if (!ok) std::remove(tmp.c_str());
  ok = (::close(fd) == 0) && ok;
  if (!ok) refuse(option, given, "the file cannot be written", "a writable path");
}

namespace {

// The plot converted by rsvg-convert to `format` (png, pdf), written as write_file_atomically.
void write_converted(const std::string& path, const std::string& svg, const std::string& option, const char* format) {
  const proofs::ProgramRun r = proofs::run_program({"rsvg-convert", std::string("--format=") + format}, svg, 0, false);
  if (!r.started && r.spawn_error != 0)
    fail("cannot-write", option, path, "rsvg-convert cannot be run (" + std::string(std::strerror(r.spawn_error)) + ")",
         "rsvg-convert on the PATH (Debian package librsvg2-bin; tools/install-deps.sh installs it)");
  if (!r.started) fail("cannot-write", option, path, "no scratch file for the conversion", "a writable TMPDIR");
  if (!r.exited_cleanly() || r.output.empty())
    fail("cannot-write", option, path, "rsvg-convert could not render the plot", "a working rsvg-convert");
  write_file_atomically(path, r.output, option);
}

}  // namespace

void write_png(const std::string& path, const std::string& svg, const std::string& option) {
  write_converted(path, svg, option, "png");
}

void write_pdf(const std::string& path, const std::string& svg, const std::string& option) {
  write_converted(path, svg, option, "pdf");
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
