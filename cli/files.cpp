#include "cli/files.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

#include "geom/error.hpp"
#include "proofs/subprocess.hpp"
#include "reports/output.hpp"

namespace stabgeom::cli {

void write_file(const std::string& path, const std::string& content, const std::string& option) {
  reports::write_file_atomically(path, content, option);
}

void write_png(const std::string& path, const std::string& svg, const std::string& option) {
  const proofs::ProgramRun r = proofs::run_program({"rsvg-convert", "--format=png"}, svg, 0, false);
  if (!r.started && r.spawn_error != 0)
    fail("cannot-write", option, path, "rsvg-convert cannot be run (" + std::string(std::strerror(r.spawn_error)) + ")",
         "rsvg-convert on the PATH (Debian package librsvg2-bin; tools/install-deps.sh installs it)");
  if (!r.started) fail("cannot-write", option, path, "no scratch file for the conversion", "a writable TMPDIR");
  if (!r.exited_cleanly() || r.output.empty())
    fail("cannot-write", option, path, "rsvg-convert could not render the plot", "a working rsvg-convert");
  write_file(path, r.output, option);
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
