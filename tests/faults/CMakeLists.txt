# The fault suite (tests/faults/fault_test.cpp): runs the executable under injected faults.
stabgeom_add_test(fault_test SOURCES fault_test.cpp)
target_link_libraries(fault_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(fault_test PRIVATE STABGEOM_EXE="$<TARGET_FILE:stabgeom>")
add_dependencies(fault_test stabgeom)
# Reliability 3 (issue 39): F1 ... F19, against the executable (and the run library, for a
# forged checkpoint).
stabgeom_add_test(reliability_test SOURCES reliability_test.cpp LIBS stabgeom_run stabgeom_catalogue)
target_link_libraries(reliability_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(reliability_test PRIVATE STABGEOM_EXE="$<TARGET_FILE:stabgeom>")
add_dependencies(reliability_test stabgeom)
