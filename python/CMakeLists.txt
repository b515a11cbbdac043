# The Python module `stabgeom` (issue 41): the package python/stabgeom/ and its extension
# stabgeom._core (pybind11), which runs stabgeom's command lines in the process. In the
# build tree it is importable with PYTHONPATH=BUILD/python; `cmake --install` puts it in
# the Debian python3 path (lib/python3/dist-packages). Debian's python3 is the one found
# (/usr/bin/python3, whose pybind11, NumPy, Matplotlib and pytest are Debian's packages).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pybind11 or Python 3 headers not found: no Python module (tools/install-deps.sh installs them)")
  return()
endif()
set(STABGEOM_PYTHON_MODULE ON PARENT_SCOPE)
set(STABGEOM_PYTHON ${Python3_EXECUTABLE} PARENT_SCOPE)  # for the tests (tests/install)

pybind11_add_module(stabgeom_python_core MODULE core.cpp)
set_target_properties(stabgeom_python_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/stabgeom)
# The catalogue is an object library: linked here directly, so that its claims, which register
# themselves at start-up, are in the module (from the archive the linker would drop them).
target_link_libraries(stabgeom_python_core PRIVATE stabgeom_catalogue stabgeom_cli stabgeom_warnings)

# The package's Python files beside the extension, as links to the sources: the build tree
# imports as installed, and an edit is live without a rebuild.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/python/stabgeom)
foreach(f __init__.py plot.py)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/stabgeom/${f} ${CMAKE_BINARY_DIR}/python/stabgeom/${f} SYMBOLIC)
endforeach()

install(TARGETS stabgeom_python_core LIBRARY DESTINATION lib/python3/dist-packages/stabgeom)
install(FILES stabgeom/__init__.py stabgeom/plot.py DESTINATION lib/python3/dist-packages/stabgeom)
