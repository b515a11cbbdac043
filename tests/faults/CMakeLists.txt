# The fault suite (tests/faults/fault_test.cpp): runs the executable under injected faults.
stabgeom_add_test(fault_test SOURCES fault_test.cpp)
target_link_libraries(fault_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(fault_test PRIVATE STABGEOM_EXE="$<TARGET_FILE:stabgeom>")
add_dependencies(fault_test stabgeom)
