# Test programs mirror the layers. Each links the shared runner, which prints the seed.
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
