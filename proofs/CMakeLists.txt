# stabgeom_proofs: the claim model, the exact predicates the claims share, verdicts.
add_library(stabgeom_proofs
  certify.cpp
  claim.cpp
  claim_file.cpp
  formula.cpp
  formula_eval.cpp
  predicates.cpp
  search.cpp
  verify.cpp
)
target_include_directories(stabgeom_proofs PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(stabgeom_proofs PUBLIC stabgeom_geom stabgeom_aero PRIVATE NLopt::nlopt_cxx Threads::Threads Eigen3::Eigen
                      tomlplusplus::tomlplusplus PkgConfig::GINAC stabgeom_warnings)

# The built-in catalogue: one file per claim, each registering itself at start-up. An
# OBJECT library, because a static library would silently drop files nothing references.
file(GLOB STABGEOM_CATALOGUE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/catalogue/*.cpp)
add_library(stabgeom_catalogue OBJECT ${STABGEOM_CATALOGUE_SOURCES})
target_link_libraries(stabgeom_catalogue PUBLIC stabgeom_proofs PRIVATE stabgeom_warnings)
