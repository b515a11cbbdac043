# Every dependency is a Debian package found with find_package; nothing is downloaded.
# tools/install-deps.sh installs them.

find_package(CGAL 5.5 REQUIRED)           # libcgal-dev; also puts FindGMP & co. on the module path
find_package(GMP REQUIRED)                # CGAL's FindGMP
find_package(GMPXX REQUIRED)              # CGAL's FindGMPXX
find_package(MPFR REQUIRED)
find_package(Boost 1.74 REQUIRED)     # libboost-dev: Boost.Odeint (header-only) for the gyro models
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL 3 REQUIRED)           # libssl-dev: SHA-256 digests of the proof store's solver inputs
find_package(CLI11 2 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)     # libtomlplusplus-dev: claim files
find_package(PkgConfig REQUIRED)          # GiNaC (libginac-dev) ships only a pkg-config file
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)
pkg_check_modules(Z3 REQUIRED IMPORTED_TARGET z3>=4.8)   # libz3-dev: the decision procedure (proofs/solve_z3.cpp)

# Open MPI (libopenmpi-dev), optional: with it the stabgeom executable also runs under mpirun.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (the C++ bindings are gone from MPI 3)
find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(STATUS "stabgeom: MPI not found; stabgeom runs as one process only (install libopenmpi-dev)")
endif()

# Debian ships two NLoptConfig.cmake files (C and C++ builds); pin the C++ one.
find_package(NLopt 2.7 REQUIRED CONFIG
             PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)

if(STABGEOM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()
if(STABGEOM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Exact rationals: GMP's C++ interface.
add_library(stabgeom_gmp INTERFACE)
target_include_directories(stabgeom_gmp SYSTEM INTERFACE ${GMP_INCLUDE_DIR} ${GMPXX_INCLUDE_DIR})
target_link_libraries(stabgeom_gmp INTERFACE ${GMPXX_LIBRARIES} ${GMP_LIBRARIES})

# CGAL's algebraic kernels (Arr_algebraic_segment_traits_2) run on GMP + MPFI.
find_package(MPFI REQUIRED)
add_library(stabgeom_cgal_algebraic INTERFACE)
target_include_directories(stabgeom_cgal_algebraic SYSTEM INTERFACE ${MPFI_INCLUDE_DIR})
target_compile_definitions(stabgeom_cgal_algebraic INTERFACE CGAL_USE_GMP=1 CGAL_USE_MPFR=1 CGAL_USE_MPFI=1)
target_link_libraries(stabgeom_cgal_algebraic INTERFACE CGAL::CGAL ${MPFI_LIBRARIES} ${MPFR_LIBRARIES} ${GMP_LIBRARIES})
