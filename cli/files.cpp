#include "cli/files.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "geom/error.hpp"

namespace stabgeom::cli {

void write_file(const std::string& path, const std::string& content, const std::string& option) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    if (!out.flush()) {
      std::remove(tmp.c_str());
      fail("cannot-write", option, path, "the file cannot be written", "a writable path");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    fail("cannot-write", option, path, "the file cannot be written", "a writable path");
  }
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
