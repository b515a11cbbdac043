// Files the CLI writes: all or nothing.
#pragma once

#include <string>

namespace stabgeom::cli {

// Writes to a unique temporary file beside path and renames it over path (reports/output.hpp):
// a failure or a kill leaves nothing half-written, and no user's file is touched.
// Throws Error (cannot-write) naming `option` when the file cannot be written.
void write_file(const std::string& path, const std::string& content, const std::string& option);

// Renders `svg` to PNG with rsvg-convert (Debian's librsvg2-bin) and writes it as write_file
// does. Throws Error (cannot-write) naming `option` when rsvg-convert is missing or fails.
void write_png(const std::string& path, const std::string& svg, const std::string& option);

// The whole file, or nullopt-like empty result with ok == false when it cannot be read.
bool read_file(const std::string& path, std::string& content);

}  // namespace stabgeom::cli
