# stabgeom_run: a run as data, between the writers (reports/) and the face (cli/): the plan
# and its work units (sampling pieces, search runs, prover steps), the checkpoint, and the
# MPI transport that shares the units out (cluster.cpp, the only file that names MPI).
add_library(stabgeom_run
  checkpoint.cpp
  cluster.cpp
  execute.cpp
  options.cpp
  plan.cpp
  prove_units.cpp
  sampling.cpp
)
target_include_directories(stabgeom_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stabgeom_run PUBLIC stabgeom_proofs stabgeom_reports nlohmann_json::nlohmann_json
                      PRIVATE Boost::headers stabgeom_warnings)
# MPI (Open MPI: libopenmpi-dev): `mpirun -n N stabgeom verify|prove|check ...` shares out
# the work. Without it the same library runs every unit in one process.
if(MPI_CXX_FOUND)
  target_compile_definitions(stabgeom_run PRIVATE STABGEOM_HAVE_MPI=1)
  target_link_libraries(stabgeom_run PRIVATE MPI::MPI_CXX)
endif()
