# stabgeom_geom: the mathematics. Knows nothing of claims, NLopt or reports,
# and must not link them.
# The root regions Γ: one file per model and the registry (geom/gamma/registry.cpp).
file(GLOB STABGEOM_GAMMA_MODELS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gamma/*.cpp)
add_library(stabgeom_geom
  error.cpp
  stop.cpp
  rational.cpp
  polynomial.cpp
  homogeneous_sign.cpp
  hurwitz_exact.cpp
  hurwitz_float.cpp
  companion.cpp
  sector.cpp
  gamma.cpp
  ${STABGEOM_GAMMA_MODELS}
  section.cpp
  roots.cpp
  region_exact.cpp
  region_boundary.cpp
  region_summary.cpp
  region_geometry.cpp
  curve.cpp
  curve_exact.cpp
  polyline.cpp
)
target_include_directories(stabgeom_geom PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stabgeom_geom
  PUBLIC stabgeom_gmp
  PRIVATE CGAL::CGAL stabgeom_cgal_algebraic Eigen3::Eigen stabgeom_warnings)

if(STABGEOM_SANITIZE)
  # CGAL 5.5's algebraic kernel copies members of default-constructed reps before they are
  # ever set (Curve_analysis_2_rep's Degeneracy_strategy enum, the bool flags of
  # Status_line_CA_1 and Status_line_CPA_1), which UBSan's enum and bool checks report
  # inside CGAL's headers; and its DCEL iterators downcast base records to Vertex, which
  # the vptr check reports. Its curve cache hashes a polynomial by casting the double of
  # its trailing coefficients' sum to size_t (Poly_hasher, LRU_hashed_map.h:390), negative
  # ones too, which clang's float-cast-overflow check (part of clang's "undefined", not of
  # GCC's) reports in the fuzz build. Only those checks, only in the three files that
  # include them.
  set_source_files_properties(region_exact.cpp region_boundary.cpp curve_exact.cpp PROPERTIES COMPILE_OPTIONS
                              "-fno-sanitize=enum,bool,vptr,float-cast-overflow;${STABGEOM_SANITIZE_O0}")
endif()
