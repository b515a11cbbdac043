# stabgeom_regenerate: rewrites what follows from the committed report (tools/regenerate.sh,
# from build/). No test runs it, so a sanitizer tree does not build it.
if(NOT STABGEOM_SANITIZE)
  add_executable(stabgeom_regenerate regenerate.cpp)
  target_link_libraries(stabgeom_regenerate PRIVATE nlohmann_json::nlohmann_json stabgeom_warnings)
endif()
