stabgeom_add_test(cli_test SOURCES cli_test.cpp LIBS stabgeom_run)
target_compile_definitions(cli_test PRIVATE STABGEOM_EXE="$<TARGET_FILE:stabgeom>"
                           STABGEOM_README="${PROJECT_SOURCE_DIR}/README.md"
                           STABGEOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           STABGEOM_REPORTS="${PROJECT_SOURCE_DIR}/reports/generated/catalogue"
                           STABGEOM_PROOFS="${PROJECT_SOURCE_DIR}/reports/generated/proofs"
                           STABGEOM_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
                           STABGEOM_REGRESSION_FILE="${PROJECT_SOURCE_DIR}/tests/regression/certificates.txt")
add_dependencies(cli_test stabgeom)
