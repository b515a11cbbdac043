# The commands as a library (stabgeom_cli: option tables, calls into the layers, printing),
# shared by the stabgeom executable and the Python module (python/).
add_library(stabgeom_cli STATIC
  app.cpp
  hard_limit.cpp
  hurwitz_command.cpp
  region_command.cpp
  curve_command.cpp
  section_options.cpp
  claims_command.cpp
)
target_include_directories(stabgeom_cli PUBLIC ${PROJECT_SOURCE_DIR})
# The proof store verify reads by default: the committed proofs report of this checkout
# (an installed stabgeom finds its own copy under share/, cli/claims_command.cpp).
target_compile_definitions(stabgeom_cli PRIVATE STABGEOM_PROOF_STORE="${PROJECT_SOURCE_DIR}/reports/generated/proofs")
target_compile_options(stabgeom_cli PRIVATE ${STABGEOM_SANITIZE_O0})
target_link_libraries(stabgeom_cli PUBLIC stabgeom_build_info stabgeom_catalogue stabgeom_run stabgeom_proofs stabgeom_geom
                      stabgeom_reports CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE stabgeom_warnings)

# The stabgeom executable: the face.
add_executable(stabgeom main.cpp ${STABGEOM_LSAN_STARTUP})
target_compile_options(stabgeom PRIVATE ${STABGEOM_SANITIZE_O0})
# The catalogue (an object library) directly: its claims register themselves at start-up,
# and from stabgeom_cli's archive the linker would drop them as unreferenced.
target_link_libraries(stabgeom PRIVATE stabgeom_catalogue stabgeom_cli stabgeom_warnings)
