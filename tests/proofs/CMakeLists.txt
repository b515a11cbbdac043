stabgeom_add_test(proofs_test
  SOURCES catalogue_test.cpp claim_file_test.cpp formula_test.cpp instances_test.cpp positivity_test.cpp hermite_test.cpp prove_test.cpp samplers_test.cpp scaling_test.cpp search_test.cpp symmetry_test.cpp
  LIBS stabgeom_catalogue stabgeom_proofs stabgeom_reports)
target_compile_definitions(proofs_test PRIVATE
                           STABGEOM_REGRESSION_FILE="${PROJECT_SOURCE_DIR}/tests/regression/certificates.txt")
target_compile_definitions(proofs_test PRIVATE STABGEOM_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
target_compile_definitions(proofs_test PRIVATE STABGEOM_FUZZ="${PROJECT_SOURCE_DIR}/fuzz")
target_compile_definitions(proofs_test PRIVATE STABGEOM_README="${PROJECT_SOURCE_DIR}/README.md")
