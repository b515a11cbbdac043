# The re-check command lines (command_lines.hpp): linked by proofs/ and reports/ too.
add_library(stabgeom_command_lines STATIC command_lines.cpp)
target_include_directories(stabgeom_command_lines PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stabgeom_command_lines PUBLIC stabgeom_geom PRIVATE stabgeom_warnings)

add_executable(stabgeom
  main.cpp
  hurwitz_command.cpp
  region_command.cpp
  curve_command.cpp
  section_options.cpp
  claims_command.cpp
  files.cpp
  cluster.cpp
  ${STABGEOM_LSAN_STARTUP}
)
target_link_libraries(stabgeom PRIVATE stabgeom_build_info)
target_compile_options(stabgeom PRIVATE ${STABGEOM_SANITIZE_O0})
target_link_libraries(stabgeom PRIVATE stabgeom_catalogue stabgeom_proofs stabgeom_geom stabgeom_reports CLI11::CLI11 nlohmann_json::nlohmann_json
                      stabgeom_warnings)

# MPI (Open MPI: libopenmpi-dev): `mpirun -n N stabgeom verify|prove|check ...` shares out
# the work (cluster.cpp). Without it the same binary runs as one process.
if(MPI_CXX_FOUND)
  target_compile_definitions(stabgeom PRIVATE STABGEOM_HAVE_MPI=1)
  target_link_libraries(stabgeom PRIVATE MPI::MPI_CXX)
endif()
