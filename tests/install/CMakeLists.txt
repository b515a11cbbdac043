# The installed tree: cmake --install into a DESTDIR, the installed binary run alone, the
# man page and the completion checked against every command's --help. It needs the man
# page, so it exists where the page is built (help2man, outside the sanitizer trees).
if(STABGEOM_MAN_PAGE)
  add_test(NAME "cmake --install gives a stabgeom that works from the installed files alone"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/destdir)
endif()
# The .deb (cpack) and the CI recipe of docs/ci.md run from its unpacked files (not under
# the sanitizers: a package of an instrumented binary says nothing more, and costs 35 s).
# Alone: cpack first builds the tree (its preinstall step), which relinks build/cli/stabgeom
# where the tree is out of date (a commit or an edit since the build changes its git hash), and
# a test running that binary beside it then fails to start it (seen: the pytest below).
if(STABGEOM_MAN_PAGE)
  add_test(NAME "cpack builds a .deb whose files alone run the CI recipe of docs/ci.md"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb)
  set_tests_properties("cpack builds a .deb whose files alone run the CI recipe of docs/ci.md" PROPERTIES RUN_SERIAL TRUE)
endif()
# The Python module: pytest on python/tests, with the build tree's package; the example
# script (the notebook's twin) runs to its end.
if(STABGEOM_PYTHON_MODULE)
  add_test(NAME "the Python module answers as the command line does (pytest)"
           COMMAND ${STABGEOM_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties("the Python module answers as the command line does (pytest)" PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;STABGEOM_EXE=$<TARGET_FILE:stabgeom>;STABGEOM_EXAMPLES=${PROJECT_SOURCE_DIR}/examples;MPLBACKEND=Agg")
endif()
