// The stabgeom executable: parses options and calls the layers, nothing more.
//
// Exit codes: 0 the command ran; 2 bad input (message on stderr, nothing on stdout);
// 70 an internal error (a bug: message on stderr, nothing on stdout).
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "geom/error.hpp"
#include "stabgeom/build_info.hpp"

namespace {
constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 70;  // EX_SOFTWARE
}

int main(int argc, char** argv) {
  CLI::App app{"stabgeom: exact verification of claims about stability domains"};
  app.set_version_flag("--version", std::string("stabgeom ") + stabgeom::build::version + " (" +
                                        stabgeom::build::git_hash() + ")");
  app.require_subcommand(1);
  stabgeom::cli::Action action;
  stabgeom::cli::add_hurwitz_command(app, action);
  stabgeom::cli::add_region_command(app, action);
  stabgeom::cli::add_curve_command(app, action);
  stabgeom::cli::add_claims_commands(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own messages name what was read; the expected part points at the options table.
    std::string where = "stabgeom --help";
    for (const CLI::App* sub : app.get_subcommands()) where = "stabgeom " + sub->get_name() + " --help";
    const std::string what = e.what();
    std::cerr << "stabgeom: " << what
              << (what.find("expected ") == std::string::npos ? " (expected the options of " + where + ")" : std::string())
              << " [bad-usage]\n";
    return kExitBadInput;
  }

  // Buffer the output: on an error nothing is half-written to stdout.
  std::ostringstream out;
  try {
    const int rc = action(out);
    std::cout << out.str();
    return rc;
  } catch (const stabgeom::Error& e) {
    std::cerr << "stabgeom: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    // A bug or a limit of a library, never the user's fault: say so, write nothing.
    std::cerr << "stabgeom: internal error: " << e.what() << " [internal]\n";
    return kExitInternal;
  } catch (...) {
    std::cerr << "stabgeom: internal error: an unknown exception (from a library) [internal]\n";
    return kExitInternal;
  }
}
