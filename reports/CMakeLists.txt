# stabgeom_reports: writers (SVG now; Markdown, HTML, JSON, JUnit with the report issue).
add_library(stabgeom_reports svg.cpp)
target_include_directories(stabgeom_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stabgeom_reports PUBLIC stabgeom_geom PRIVATE fmt::fmt stabgeom_warnings)
