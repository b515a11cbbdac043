// One command line of stabgeom, run as the executable runs it, with its output and its
// messages written to the given streams: the executable (cli/main.cpp) and the Python
// module (python/) share it.
#include "cli/app.hpp"

#include <csignal>
#include <cstdlib>
#include <cxxabi.h>
#include <sstream>
#include <typeinfo>

#include "cli/commands.hpp"
#include "geom/error.hpp"
#include "geom/stop.hpp"
#include "proofs/solve.hpp"
#include "reports/escape.hpp"
#include "run/cluster.hpp"
#include "stabgeom/build_info.hpp"

namespace stabgeom::cli {
namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitUndecided = 3;  // a time limit
constexpr int kExitInternal = 70;  // EX_SOFTWARE

// stabgeom VERSION (git HASH), then the libraries and programs that decide: their versions
// as this build uses them (QEPCAD B's read off its banner; "not found" when it is absent).
std::string version_text() {
  namespace build = stabgeom::build;
  const std::string qepcad = stabgeom::proofs::solve::qepcad_version();
  return std::string("stabgeom ") + build::version + " (git " + build::git_hash() + ")\n" +
         "CGAL " + build::cgal_version + ", " + stabgeom::proofs::solve::z3_version() + ", " +
         (qepcad.empty() ? std::string("qepcad B not found") : qepcad) + ", NLopt " + build::nlopt_version + ", Eigen " +
         build::eigen_version;
}

}  // namespace

int run_command_line(int argc, const char* const* argv, std::ostream& printed, std::ostream& messages) {
  namespace cluster = stabgeom::run::cluster;
  const bool quiet = cluster::rank() != 0;  // other ranks: rank 0 says it all
  CLI::App app{"stabgeom: exact verification of claims about stability domains"};
  app.set_version_flag("--version", version_text, "Print the version, the git hash and the versions of CGAL, z3 and QEPCAD B, and exit");
  app.require_subcommand(1);
  stabgeom::cli::Action action;
  stabgeom::cli::add_hurwitz_command(app, action);
  stabgeom::cli::add_region_command(app, action);
  stabgeom::cli::add_curve_command(app, action);
  stabgeom::cli::add_claims_commands(app, action);

  std::ostringstream discard;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return quiet ? app.exit(e, discard, discard) : app.exit(e, printed, messages);
  } catch (const CLI::CallForAllHelp& e) {
    return quiet ? app.exit(e, discard, discard) : app.exit(e, printed, messages);
  } catch (const CLI::CallForVersion& e) {
    return quiet ? app.exit(e, discard, discard) : app.exit(e, printed, messages);
  } catch (const CLI::ParseError& e) {
    if (quiet) return kExitBadInput;
    // CLI11's own messages name what was read; the expected part points at the options table.
    std::string where = "stabgeom --help";
    for (const CLI::App* sub : app.get_subcommands()) where = "stabgeom " + sub->get_name() + " --help";
    const std::string what = e.what();
    messages << "stabgeom: " << what
              << (what.find("expected ") == std::string::npos ? " (expected the options of " + where + ")" : std::string())
              << " [bad-usage]\n";
    return kExitBadInput;
  }

  // A command that does not share out its work runs on rank 0 alone.
  if (quiet && !cluster::distributed()) return 0;
  const std::string who = quiet ? "stabgeom (rank " + std::to_string(cluster::rank()) + ")" : "stabgeom";
  // Buffer the output: on an error nothing is half-written to stdout.
  std::ostringstream out;
  try {
    const int rc = action(out);
    if (!quiet) printed << stabgeom::reports::visible(out.str());
    return rc;
  } catch (const cluster::QuietExit& e) {
    return e.code;
  } catch (const stabgeom::Error& e) {
    if (!quiet) messages << "stabgeom: " << stabgeom::reports::visible(e.what()) << '\n';  // every rank read the same input
    return kExitBadInput;
  } catch (const stabgeom::Stopped& s) {
    if (s.signal == 0) {
      const auto e = stabgeom::Error("time-limit", "--seconds", "", "undecided: the time limit was reached before an answer",
                              "a longer --seconds, or a smaller problem");
      if (!quiet) messages << "stabgeom: " << e.what() << '\n';
      return kExitUndecided;
    }
    if (!quiet) messages << "stabgeom: stopped by " << (s.signal == SIGINT ? "SIGINT" : "SIGTERM") << '\n';
    return 128 + s.signal;
  } catch (const std::exception& e) {
    // A bug or a limit of a library, never the user's fault: say so, write nothing.
    messages << who << ": internal error: " << e.what() << " [internal]\n";
    return kExitInternal;
  } catch (...) {
    // Its type's name, demangled, says which library threw it.
    const std::type_info* type = abi::__cxa_current_exception_type();
    std::string name = type ? type->name() : "unknown";
    int status = 0;
    if (char* d = type ? abi::__cxa_demangle(type->name(), nullptr, nullptr, &status) : nullptr) name = d, std::free(d);
    messages << who << ": internal error: an exception of type " << stabgeom::reports::visible(name) << " (from a library) [internal]\n";
    return kExitInternal;
  }
}

}  // namespace stabgeom::cli
