# stabgeom_proofs: the claim model, the exact predicates the claims share, verdicts.
add_library(stabgeom_proofs
  certify.cpp
  claim.cpp
  claim_file.cpp
  digest.cpp
  forms.cpp
  formula.cpp
  formula_eval.cpp
  samplers.cpp
  predicates.cpp
  proof_store.cpp
  prove.cpp
  recheck.cpp
  scaling.cpp
  symmetry.cpp
  expansion.cpp
  positivity.cpp
  hermite.cpp
  search.cpp
  solve_names.cpp
  solve_qepcad.cpp
  solve_z3.cpp
  subprocess.cpp
  verdict_json.cpp
  verify.cpp
)
target_include_directories(stabgeom_proofs PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(stabgeom_proofs PUBLIC stabgeom_geom nlohmann_json::nlohmann_json PRIVATE NLopt::nlopt_cxx Threads::Threads
                      tomlplusplus::tomlplusplus PkgConfig::Z3 OpenSSL::Crypto stabgeom_warnings)
set_source_files_properties(claim_file.cpp PROPERTIES COMPILE_OPTIONS "${STABGEOM_SANITIZE_O0}")

# The built-in catalogue: one file per claim, each registering itself at start-up. An
# OBJECT library, because a static library would silently drop files nothing references.
file(GLOB STABGEOM_CATALOGUE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/catalogue/*.cpp)
# The claims stated as data: every catalogue/*.toml, embedded in the binary.
file(GLOB STABGEOM_CATALOGUE_DATA CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/catalogue/*.toml)
set(STABGEOM_CATALOGUE_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/catalogue_data_files.cpp)
add_custom_command(OUTPUT ${STABGEOM_CATALOGUE_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/catalogue -DOUT=${STABGEOM_CATALOGUE_EMBEDDED}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${STABGEOM_CATALOGUE_DATA} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the catalogue's data files")
add_library(stabgeom_catalogue OBJECT ${STABGEOM_CATALOGUE_SOURCES} ${STABGEOM_CATALOGUE_EMBEDDED})
# Only the applied claims (gk23_gyro.cpp, nik22_roll.cpp) use the physical models of aero/.
target_link_libraries(stabgeom_catalogue PUBLIC stabgeom_proofs stabgeom_aero PRIVATE stabgeom_warnings)
if(STABGEOM_UNITY_BUILD)
  # The 18 claim files compile as one unit: they share common.hpp, the claim model and its
  # std::function instantiations, so one unit costs 11 s of CPU where 18 cost 48 s
  # (Release). Each file keeps its helpers in a namespace named after it.
  set_target_properties(stabgeom_catalogue PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
endif()
