# The stabgeom executable: the face. Option tables, calls into the layers, printing.
add_executable(stabgeom
  main.cpp
  hurwitz_command.cpp
  region_command.cpp
  curve_command.cpp
  section_options.cpp
  claims_command.cpp
  ${STABGEOM_LSAN_STARTUP}
)
target_link_libraries(stabgeom PRIVATE stabgeom_build_info)
target_compile_options(stabgeom PRIVATE ${STABGEOM_SANITIZE_O0})
target_link_libraries(stabgeom PRIVATE stabgeom_catalogue stabgeom_run stabgeom_proofs stabgeom_geom stabgeom_reports CLI11::CLI11
                      nlohmann_json::nlohmann_json stabgeom_warnings)
