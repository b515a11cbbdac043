// The Catch2 runner shared by every test program: prints the seed of the run.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <iostream>

#include "tests/support/seed.hpp"

int main(int argc, char** argv) {
  Catch::Session session;
  if (const int rc = session.applyCommandLine(argc, argv); rc != 0) return rc;
  std::cout << "stabgeom test seed: " << stabgeom::test::seed()
            << " (set STABGEOM_TEST_SEED to replay)\n";
  return session.run();
}
