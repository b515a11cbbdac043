stabgeom_add_test(geom_test
  SOURCES rational_test.cpp polynomial_test.cpp homogeneous_sign_test.cpp hurwitz_test.cpp region_test.cpp gamma_test.cpp region_geometry_test.cpp roots_test.cpp curve_test.cpp curve_sweep_test.cpp error_ids_test.cpp
  LIBS stabgeom_geom)
target_compile_definitions(geom_test PRIVATE STABGEOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
