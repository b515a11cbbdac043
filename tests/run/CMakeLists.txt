stabgeom_add_test(run_test SOURCES run_test.cpp LIBS stabgeom_run stabgeom_catalogue)
target_compile_definitions(run_test PRIVATE STABGEOM_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
                           STABGEOM_REPORTS="${PROJECT_SOURCE_DIR}/reports/generated/catalogue"
                           STABGEOM_PROOFS="${PROJECT_SOURCE_DIR}/reports/generated/proofs")
