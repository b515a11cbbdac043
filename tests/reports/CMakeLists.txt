# The HTML in a real browser (skipped only without chromium), and the committed report
# reproduced exactly by a fresh run (labelled "report": it verifies the whole catalogue).
add_test(NAME report_renders_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh $<TARGET_FILE:stabgeom>)
set_tests_properties(report_renders_in_chromium PROPERTIES SKIP_RETURN_CODE 77 LABELS browser TIMEOUT 600)
add_test(NAME committed_report_is_reproduced
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-report.sh $<TARGET_FILE:stabgeom>)
# COST: the longest test (the whole catalogue) starts first, also in a fresh clone, where
# ctest has no timings yet and would otherwise start it last, as a serial tail.
set_tests_properties(committed_report_is_reproduced PROPERTIES LABELS report TIMEOUT 1200 COST 1000)
# Every re-check command of the committed report, run (labelled "report" too: once, in the
# Release pass, so a sanitizer tree does not build it).
if(NOT STABGEOM_SANITIZE)
  add_executable(witness_test witness_test.cpp)
  target_link_libraries(witness_test PRIVATE stabgeom_test_main nlohmann_json::nlohmann_json stabgeom_warnings)
  target_compile_definitions(witness_test PRIVATE STABGEOM_EXE="$<TARGET_FILE:stabgeom>"
                             STABGEOM_REPORTS="${PROJECT_SOURCE_DIR}/reports/generated/catalogue"
                             STABGEOM_PROOFS="${PROJECT_SOURCE_DIR}/reports/generated/proofs"
                             STABGEOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(witness_test stabgeom)
  catch_discover_tests(witness_test EXTRA_ARGS --warn NoAssertions PROPERTIES LABELS report TIMEOUT 1200)
endif()
# The SVG writer on its own (cheap: small grids).
add_executable(svg_test svg_test.cpp)
target_link_libraries(svg_test PRIVATE stabgeom_test_main stabgeom_reports stabgeom_warnings)
catch_discover_tests(svg_test EXTRA_ARGS --warn NoAssertions)
# The claim language's region predicates against region --json (cheap: small grids).
add_executable(region_predicates_test region_predicates_test.cpp)
target_link_libraries(region_predicates_test PRIVATE stabgeom_test_main stabgeom_reports stabgeom_warnings)
catch_discover_tests(region_predicates_test EXTRA_ARGS --warn NoAssertions)
# docs/prove.md's table of the catalogue's proofs is the one tools/proofs_table.py makes from
# the committed proofs report (cheap: one JSON file read).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT STABGEOM_SANITIZE)
  add_test(NAME docs_proofs_table_matches_the_report
           COMMAND bash -c "set -o pipefail; diff <(\"$0\" \"$1/tools/proofs_table.py\" \"$1/reports/generated/proofs/report.json\") \
<(awk '/^[|] claim [|] proved for/,/^$/' \"$1/docs/prove.md\" | sed '/^$/d')"
                   ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR})
  # tools/probe_portfolio.py (issue 40's measure of a wider portfolio) reruns a committed
  # proof as written and changed, z3 shuffled and QEPCAD B in the reverse order, and refuses
  # a file that no prove wrote (cheap: one small input, well under a second).
  find_program(STABGEOM_Z3_PROGRAM z3)
  find_program(STABGEOM_QEPCAD_PROGRAM qepcad)
  if(STABGEOM_Z3_PROGRAM AND STABGEOM_QEPCAD_PROGRAM)
    add_test(NAME probe_portfolio_reruns_a_committed_proof
             COMMAND bash -c "set -o pipefail; in=\"$1/reports/generated/proofs/claims/nik22.n4.lemma1.fixed-degree.lienard-chipart\"; \
z=$(SEEDS=0,1 CAP=60 JOBS=1 \"$0\" \"$1/tools/probe_portfolio.py\" z3 \"$in.smt2\") && \
grep -q '| as written | proof | [0-9]' <<<\"$z\" && grep -q '| shuffle_vars, seed 1 | proof | [0-9]' <<<\"$z\" && \
grep -qx 'decided by a changed run: 1 of 1 inputs' <<<\"$z\" && \
q=$(CAP=60 \"$0\" \"$1/tools/probe_portfolio.py\" qepcad \"$in.qepcad\") && \
grep -q '| as written | proof |' <<<\"$q\" && grep -q '| reversed order | proof |' <<<\"$q\" && \
{ \"$0\" \"$1/tools/probe_portfolio.py\" qepcad \"$in.smt2\" 2>/dev/null; test $? = 2; }"
                     ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR})
  endif()
endif()
