# stabgeom_regenerate: rewrites what follows from the committed report (tools/regenerate.sh).
add_executable(stabgeom_regenerate regenerate.cpp)
target_link_libraries(stabgeom_regenerate PRIVATE nlohmann_json::nlohmann_json stabgeom_warnings)
