# stabgeom_aero: the physical models behind the applied claims (the standard atmosphere,
# the roll channel, the vertical gyro). Uses geom's exact numbers; knows nothing of claims.
add_library(stabgeom_aero
  atmosphere.cpp
  roll_channel.cpp
  fit.cpp
  gyro.cpp
)
target_include_directories(stabgeom_aero PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stabgeom_aero PUBLIC stabgeom_geom
                      PRIVATE PkgConfig::GINAC Eigen3::Eigen Boost::headers ${MPFR_LIBRARIES} fmt::fmt stabgeom_warnings)
target_include_directories(stabgeom_aero SYSTEM PRIVATE ${MPFR_INCLUDE_DIR})
