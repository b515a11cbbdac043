# Test programs mirror the layers. Each links the shared runner, which prints the seed.
# Under the sanitizers the test programs' own code compiles at -O0 (the libraries stay at
# the build's -O1): their 28 units then build in 129 s instead of 209 s, and the pass runs
# 308 s instead of 265 s, a net 37 s less per CI run. -O0 hides no sanitizer check.
# In a Release tree they compile at -O1 (the libraries and stabgeom stay at -O3, and they
# are what the tests test): 108 s of CPU instead of 151 s (bench/README.md).
if(STABGEOM_SANITIZE)
  add_compile_options(-O0)
elseif(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O1)
endif()
add_library(stabgeom_test_main OBJECT support/main.cpp support/run.cpp)
target_include_directories(stabgeom_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stabgeom_test_main PUBLIC Catch2::Catch2)

function(stabgeom_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE stabgeom_test_main ${T_LIBS} stabgeom_warnings)
  catch_discover_tests(${name} EXTRA_ARGS --warn NoAssertions)
endfunction()

add_subdirectory(geom)
add_subdirectory(aero)
add_subdirectory(cli)
add_subdirectory(cluster)
add_subdirectory(faults)
add_subdirectory(proofs)
add_subdirectory(reports)
