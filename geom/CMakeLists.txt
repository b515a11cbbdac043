# stabgeom_geom: the mathematics. Knows nothing of claims, NLopt or reports,
# and must not link them.
add_library(stabgeom_geom
  error.cpp
  rational.cpp
  polynomial.cpp
  hurwitz_exact.cpp
  hurwitz_float.cpp
  section.cpp
  roots.cpp
  region_exact.cpp
  region_summary.cpp
)
target_include_directories(stabgeom_geom PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stabgeom_geom
  PUBLIC stabgeom_gmp
  PRIVATE CGAL::CGAL stabgeom_cgal_algebraic Eigen3::Eigen stabgeom_warnings)
