# cmake --install and cpack -G DEB (issue 41). What an installed stabgeom needs beside its
# binary lives under share/: the committed proofs report (the proof store that `verify`
# reads by default, found next to the binary as ../share/stabgeom/proofs), the examples,
# the docs, the man page and the bash completion.
include(GNUInstallDirs)

install(TARGETS stabgeom RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/reports/generated/proofs
        DESTINATION ${CMAKE_INSTALL_DATADIR}/stabgeom)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/reports/SCHEMA.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/tools/completion/stabgeom.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME stabgeom)

# stabgeom(1), generated from the CLI's own --help and --version by help2man, so that it
# cannot drift from the options (tests/install checks it against every command's --help).
# Not in a sanitizer tree, whose instrumented binary the build would run (its pages are the
# same, and its tests do not need them).
find_program(HELP2MAN_PROGRAM help2man)
set(STABGEOM_MAN_PAGE OFF)
if(HELP2MAN_PROGRAM AND NOT STABGEOM_SANITIZE)
  set(STABGEOM_MAN_PAGE ON)
  set(_man ${CMAKE_BINARY_DIR}/man/stabgeom.1)
  add_custom_command(
    OUTPUT ${_man}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${HELP2MAN_PROGRAM} -DEXE=$<TARGET_FILE:stabgeom> -DOUT=${_man} -DVERSION=${PROJECT_VERSION}
            -DINCLUDE=${PROJECT_SOURCE_DIR}/cli/stabgeom.h2m -P ${PROJECT_SOURCE_DIR}/cmake/ManPage.cmake
    DEPENDS stabgeom ${PROJECT_SOURCE_DIR}/cli/stabgeom.h2m ${PROJECT_SOURCE_DIR}/cmake/ManPage.cmake
    COMMENT "stabgeom.1 (help2man)"
    VERBATIM)
  add_custom_target(stabgeom_man ALL DEPENDS ${_man})
  install(FILES ${_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
elseif(NOT HELP2MAN_PROGRAM)
  message(STATUS "help2man not found: no man page (tools/install-deps.sh installs it)")
endif()

# The Debian package: stabgeom_VERSION_amd64.deb. Depends lists the run-time packages:
# the shared libraries the binary links (`ldd build/cli/stabgeom`, each file's package by
# `dpkg -S`; CGAL, Eigen, Boost and CLI11 are header-only) and the programs it runs (qepcad,
# z3, rsvg-convert, mpirun).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME stabgeom)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "stabgeom developers <stabgeom@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libc6, libstdc++6, libgcc-s1, libgmp10, libmpfr6, libmpfi0, libnlopt-cxx0, libz3-4, libginac11, libcln6, libssl3, libtomlplusplus3, libfmt9, libopenmpi3, openmpi-bin, qepcad, z3, librsvg2-bin")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
