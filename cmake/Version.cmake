# The build identity that every report records: version and library versions at configure
# time, the git hash at build time (cmake/GitHash.cmake, target stabgeom_build_info).
configure_file(${CMAKE_SOURCE_DIR}/cmake/build_info.hpp.in
               ${CMAKE_BINARY_DIR}/generated/stabgeom/build_info.hpp @ONLY)
set(_git_hash_cpp ${CMAKE_BINARY_DIR}/generated/stabgeom/git_hash.cpp)
add_custom_target(stabgeom_git_hash
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${_git_hash_cpp} -P ${CMAKE_SOURCE_DIR}/cmake/GitHash.cmake
  BYPRODUCTS ${_git_hash_cpp}
  COMMENT "git hash of the checkout"
  VERBATIM)
add_library(stabgeom_build_info STATIC ${_git_hash_cpp})
add_dependencies(stabgeom_build_info stabgeom_git_hash)
target_include_directories(stabgeom_build_info PUBLIC ${CMAKE_BINARY_DIR}/generated)
