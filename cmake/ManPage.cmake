# Writes stabgeom.1 with help2man: the program's --help and --version, and a COMMANDS
# section holding every subcommand's own --help (read from the binary now, so the page
# lists exactly the options this build takes).
#   cmake -DHELP2MAN=... -DEXE=... -DOUT=... -DVERSION=... -DINCLUDE=cli/stabgeom.h2m -P cmake/ManPage.cmake
execute_process(COMMAND ${EXE} --help OUTPUT_VARIABLE top RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} --help failed (${rc})")
endif()
string(REGEX MATCH "Subcommands:\n.*" listing "${top}")
string(REGEX MATCHALL "\n  ([a-z]+) " names "${listing}")
file(READ ${INCLUDE} text)
string(APPEND text "\n[COMMANDS]\n")
foreach(entry ${names})
  string(STRIP "${entry}" name)
  execute_process(COMMAND ${EXE} ${name} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${EXE} ${name} --help failed (${rc})")
  endif()
  # roff: a leading dot or quote would start a request; backslashes are escaped.
  string(REPLACE "\\" "\\e" help "${help}")
  string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" help "\n${help}")
  string(REPLACE "${EXE}" "stabgeom" help "${help}")
  string(APPEND text ".SS \"stabgeom ${name}\"\n.nf\n${help}\n.fi\n")
endforeach()
get_filename_component(dir ${OUT} DIRECTORY)
file(WRITE ${dir}/stabgeom.generated.h2m "${text}")
# The version string is the project's alone (no git hash, no library versions): the same
# page for the same release.
execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1 --version-string=${VERSION}
                        "--name=exact verification of claims about the geometry of stability domains"
                        --include=${dir}/stabgeom.generated.h2m --output=${OUT} ${EXE}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed (${rc})")
endif()
