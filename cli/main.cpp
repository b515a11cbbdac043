// The stabgeom executable: parses options and calls the layers, nothing more.
//
// Exit codes: 0 the command ran; 2 bad input (message on stderr, nothing on stdout);
// 70 an internal error (a bug: message on stderr, nothing on stdout).
//
// Under mpirun every rank runs this; only rank 0 prints (cli/cluster.hpp).
#include <iostream>
#include <sstream>

#include "run/cluster.hpp"
#include "cli/commands.hpp"
#include "geom/error.hpp"
#include "stabgeom/build_info.hpp"

namespace {
constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 70;  // EX_SOFTWARE

int run(int argc, char** argv) {
  namespace cluster = stabgeom::run::cluster;
  const bool quiet = cluster::rank() != 0;  // other ranks: rank 0 says it all
  CLI::App app{"stabgeom: exact verification of claims about stability domains"};
  app.set_version_flag("--version", std::string("stabgeom ") + stabgeom::build::version + " (" +
                                        stabgeom::build::git_hash() + ")");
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
    return quiet ? app.exit(e, discard, discard) : app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return quiet ? app.exit(e, discard, discard) : app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return quiet ? app.exit(e, discard, discard) : app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (quiet) return kExitBadInput;
    // CLI11's own messages name what was read; the expected part points at the options table.
    std::string where = "stabgeom --help";
    for (const CLI::App* sub : app.get_subcommands()) where = "stabgeom " + sub->get_name() + " --help";
    const std::string what = e.what();
    std::cerr << "stabgeom: " << what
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
    if (!quiet) std::cout << out.str();
    return rc;
  } catch (const cluster::QuietExit& e) {
    return e.code;
  } catch (const stabgeom::Error& e) {
    if (!quiet) std::cerr << "stabgeom: " << e.what() << '\n';  // every rank read the same input
    return kExitBadInput;
  } catch (const std::exception& e) {
    // A bug or a limit of a library, never the user's fault: say so, write nothing.
    std::cerr << who << ": internal error: " << e.what() << " [internal]\n";
    return kExitInternal;
  } catch (...) {
    std::cerr << who << ": internal error: an unknown exception (from a library) [internal]\n";
    return kExitInternal;
  }
}

}  // namespace

int main(int argc, char** argv) {
  stabgeom::run::cluster::start(argc, argv);
  const int rc = run(argc, argv);
  stabgeom::run::cluster::finish();
  return rc;
}
