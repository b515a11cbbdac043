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
add_library(stabgeom_test_main OBJECT support/main.cpp support/run.cpp ${STABGEOM_LSAN_STARTUP})
if(STABGEOM_SANITIZE)
  # The runner's unit is Catch2's implementation (catch.hpp with CATCH_CONFIG_RUNNER), not
  # code under test: uninstrumented it compiles in 9 s instead of 19 s. The tests' own
  # units, and support/run.cpp, stay instrumented.
  set_source_files_properties(support/main.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=all)
endif()
target_include_directories(stabgeom_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stabgeom_test_main PUBLIC Catch2::Catch2)

if(STABGEOM_LSAN_STARTUP)
  # What lsan_startup.cpp ignores must end where our code begins: a program that leaks in a
  # static initialiser of its own and in main gets both leaks reported.
  add_executable(lsan_startup_check support/lsan_startup_check.cpp ${STABGEOM_LSAN_STARTUP})
  add_test(NAME lsan_startup_leaves_our_leaks_reported
           COMMAND sh -c "out=$($<TARGET_FILE:lsan_startup_check> 2>&1); echo \"$out\"; case $out in *'leak of 33 byte'*) ;; *) exit 1;; esac; case $out in *'leak of 77 byte'*) ;; *) exit 1;; esac")
endif()

function(stabgeom_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE stabgeom_test_main ${T_LIBS} stabgeom_warnings)
  if(STABGEOM_UNITY_BUILD)
    # One unit per test program: its files share catch.hpp, the layers' headers and most
    # template instantiations (geom_test's 11 files: 11.0 s of CPU instead of about 25 s).
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  catch_discover_tests(${name} EXTRA_ARGS --warn NoAssertions)
endfunction()

add_subdirectory(geom)
add_subdirectory(aero)
add_subdirectory(cli)
add_subdirectory(cluster)
add_subdirectory(faults)
add_subdirectory(proofs)
add_subdirectory(reports)
add_subdirectory(run)
add_subdirectory(install)
