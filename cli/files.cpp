#include "cli/files.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "geom/error.hpp"
#include "reports/output.hpp"

namespace stabgeom::cli {

void write_file(const std::string& path, const std::string& content, const std::string& option) {
  reports::write_file_atomically(path, content, option);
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
