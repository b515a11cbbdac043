# stabgeom_reports: the writers of plots (SVG), terminal text and verification reports
# (HTML, Markdown, JSON, JUnit; report.hpp), and the all-or-nothing file output they share.
add_library(stabgeom_reports svg.cpp output.cpp region_report.cpp report.cpp text.cpp)
target_include_directories(stabgeom_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stabgeom_reports PUBLIC stabgeom_geom stabgeom_proofs nlohmann_json::nlohmann_json
                      stabgeom_build_info PRIVATE fmt::fmt stabgeom_warnings)
target_compile_options(stabgeom_reports PRIVATE ${STABGEOM_SANITIZE_O0})
