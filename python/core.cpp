// stabgeom._core: the one entry point the Python package calls, a command line of stabgeom
// run in this process (cli/app.hpp), its output and its messages captured. Everything
// else (JSON to Python objects, exact values as Fractions, errors as exceptions) is
// python/stabgeom/__init__.py.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cli/app.hpp"
#include "geom/stop.hpp"

namespace py = pybind11;

namespace {

// (exit code, stdout, stderr) of `stabgeom ARGS...`. The GIL is released while it runs.
std::tuple<int, std::string, std::string> run(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"stabgeom"};
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  int code = 0;
  {
    py::gil_scoped_release release;
    stabgeom::clear_stop();  // a stop requested in an earlier call is not this call's
    code = stabgeom::cli::run_command_line(static_cast<int>(argv.size()), argv.data(), out, err);
  }
  return {code, out.str(), err.str()};
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "stabgeom's command lines, run in this process";
  m.def("run", &run, py::arg("args"),
        "Runs `stabgeom ARGS...` in this process: returns (exit code, stdout, stderr)");
}
