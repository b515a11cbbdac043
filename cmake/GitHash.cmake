# Run at every build (cmake -P): writes OUT with the checkout's git hash (and "-dirty"
# when the work tree differs from HEAD), only when that changed, so that a stale build
# tree never reports an old hash and an unchanged one relinks nothing.
set(hash "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${SRC}
                  OUTPUT_VARIABLE h OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc ERROR_QUIET)
  if(rc EQUAL 0)
    set(hash "${h}")
    execute_process(COMMAND ${GIT_EXECUTABLE} diff --quiet HEAD -- WORKING_DIRECTORY ${SRC}
                    RESULT_VARIABLE dirty ERROR_QUIET)
    if(NOT dirty EQUAL 0)
      string(APPEND hash "-dirty")
    endif()
  endif()
endif()
set(content "// Generated at build time by cmake/GitHash.cmake; do not edit.\n#include \"stabgeom/build_info.hpp\"\n\nconst char* stabgeom::build::git_hash() { return \"${hash}\"; }\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
else()
  set(old "")
endif()
if(NOT old STREQUAL content)
  file(WRITE ${OUT} "${content}")
endif()
