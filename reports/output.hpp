// Writing what a user asked for without losing what was there: report directories
// (--out DIR), single files (--svg FILE, --checkpoint FILE).
//
//  - A report directory carries a marker file (kReportMarker). --out DIR writes into a new
//    directory, an empty one, or one that holds a stabgeom report; anything else at DIR (a
//    file, a link, a user's directory, a read-only directory) is refused with exit 2, and
//    check_report_dir says so before any claim is judged.
//  - Temporary names are unique (mkdtemp / mkstemp beside the target,
//    ".NAME.stabgeom-PID-XXXXXX"), so a user's NAME.tmp or NAME.old is never touched and
//    concurrent runs cannot collide.
//  - The swap is atomic: renameat2(RENAME_EXCHANGE) puts the new report in place and the old
//    one at the temporary name in one step, so after a SIGKILL at any moment DIR holds the
//    old report or the new one, never neither. (A file system without RENAME_EXCHANGE gets
//    two renames, and then that guarantee does not hold; the README says so.)
//  - A SIGKILL can leave a temporary beside the target; the next write to that target
//    removes those whose process is gone (never a live run's).
#pragma once

#include <string>

namespace stabgeom::reports {

inline constexpr const char* kReportMarker = ".stabgeom-report";
// Inside a temporary report directory: the file whose lock says its writer is alive.
inline constexpr const char* kLockName = ".stabgeom-lock";

// Checks that a report can be written to `dir` (the rules above), before any work is done.
// Returns the normalised path (trailing slashes dropped). Throws Error naming `option`:
// bad-usage for an empty path or ".", "..", "/"; cannot-write for everything else.
std::string check_report_dir(const std::string& dir, const std::string& option);

// Writes a finished report directory: `fill` writes the files into the temporary directory
// it is given; the marker is added and the directory swapped into place. Throws Error
// (cannot-write) naming `option`; a failure leaves DIR as it was.
template <typename Fill>
void write_report_dir(const std::string& dir, const std::string& option, Fill fill);

// Writes `content` to a unique temporary file beside `path`, flushes it to disk and renames
// it over `path`: all or nothing. A symbolic link is written through (its target replaced,
// the link kept); a directory, a device, a FIFO or a socket at `path` is refused, as is a
// missing or read-only directory. Throws Error (cannot-write) naming `option`.
void write_file_atomically(const std::string& path, const std::string& content, const std::string& option);
// The path write_file_atomically would replace (the symbolic link resolved), or the same
// error: for checking an option (--checkpoint, --svg) before any work is done.
std::string file_target(const std::string& path, const std::string& option);

// Renders `svg` to PNG with rsvg-convert (Debian's librsvg2-bin) and writes it as
// write_file_atomically does. Throws Error (cannot-write) naming `option` when rsvg-convert
// is missing or fails.
void write_png(const std::string& path, const std::string& svg, const std::string& option);
// The same as PDF (rsvg-convert --format=pdf).
void write_pdf(const std::string& path, const std::string& svg, const std::string& option);

// The whole file into `content`; false when it cannot be read.
bool read_file(const std::string& path, std::string& content);

// Fault injection for the fault suite (tests/faults): when the environment variable
// STABGEOM_FAULT names this point, the process kills itself (SIGKILL) here. NAME:K kills
// at the K-th passage instead of the first; with STABGEOM_FAULT_RANK=R, only the process
// that is rank R of an MPI job does.
void fault_point(const char* name);

// ---- implementation detail of write_report_dir ----
std::string make_temporary_dir(const std::string& dir, const std::string& option);
void swap_into_place(const std::string& tmp, const std::string& dir, const std::string& option);
void remove_temporary(const std::string& tmp);

template <typename Fill>
void write_report_dir(const std::string& dir, const std::string& option, Fill fill) {
  const std::string target = check_report_dir(dir, option);
  const std::string tmp = make_temporary_dir(target, option);
  try {
    fill(tmp);
  } catch (...) {
    remove_temporary(tmp);
    throw;
  }
  swap_into_place(tmp, target, option);
}

}  // namespace stabgeom::reports
