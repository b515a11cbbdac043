# stabgeom under mpirun (tests/cluster/mpi_test.cpp): only where MPI was found. Labelled
# mpi: it runs in the Release pass only (Open MPI's own allocations are no sanitizer's
# business, and the sanitizer pass tests the same code without mpirun), so a sanitizer
# tree does not build it.
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE AND NOT STABGEOM_SANITIZE)
  add_executable(mpi_test mpi_test.cpp)
  target_link_libraries(mpi_test PRIVATE stabgeom_test_main nlohmann_json::nlohmann_json stabgeom_warnings)
  target_compile_definitions(mpi_test PRIVATE STABGEOM_EXE="$<TARGET_FILE:stabgeom>" MPIEXEC="${MPIEXEC_EXECUTABLE}"
                             STABGEOM_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
  add_dependencies(mpi_test stabgeom)
  catch_discover_tests(mpi_test EXTRA_ARGS --warn NoAssertions PROPERTIES LABELS mpi TIMEOUT 600)
endif()
