// Runs a program as a user would and captures what it printed and its exit code.
#pragma once

#include <string>
#include <vector>

namespace stabgeom::test {

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};

// Runs `program` with `args` (no shell), standard input empty.
RunResult run(const std::string& program, const std::vector<std::string>& args);

}  // namespace stabgeom::test
