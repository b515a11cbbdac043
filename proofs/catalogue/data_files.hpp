// The catalogue's data files (proofs/catalogue/*.toml), embedded in the binary at build
// time (cmake/EmbedFiles.cmake), so that the built-in claims need no files at run time.
#pragma once

#include <string_view>
#include <vector>

namespace stabgeom::proofs::builtin {

struct DataFile {
  std::string_view name;  // e.g. "nik22_n5_mu2.toml"
  std::string_view text;
};

// Sorted by name.
const std::vector<DataFile>& data_files();

}  // namespace stabgeom::proofs::builtin
