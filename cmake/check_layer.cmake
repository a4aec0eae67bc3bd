# Fails when a source of the numerical core, through any header, includes an MPI, PETSc, HDF5,
# METIS or yaml-cpp header. The compiler's own dependency list (-M) decides, with every include
# directory of the project's dependencies on the path, so that such a header would be found.
#   cmake -DCXX=... -DFLAGS="-I..;-I.." -DSOURCES="a.cpp;b.hpp" -P check_layer.cmake
set(forbidden "/mpi\\.h|/mpi[a-z_]*\\.h|/petsc|/hdf5|/H5[A-Za-z]*\\.h|/metis\\.h|/yaml-cpp/")
set(bad "")
foreach(src IN LISTS SOURCES)
  execute_process(COMMAND ${CXX} -std=c++17 -M -x c++ ${FLAGS} ${src}
                  OUTPUT_VARIABLE deps ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cannot list the dependencies of ${src}:\n${err}")
  endif()
  string(REGEX MATCHALL "[^ \\\\\n]*(${forbidden})[^ \\\\\n]*" hits "${deps}")
  if(hits)
    list(REMOVE_DUPLICATES hits)
    string(REPLACE ";" "\n    " hits "${hits}")
    string(APPEND bad "  ${src} includes:\n    ${hits}\n")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "the numerical core must know no MPI, PETSc, HDF5, METIS or YAML:\n${bad}")
endif()
list(LENGTH SOURCES n)
message(STATUS "${n} files of the numerical core checked: no MPI, PETSc, HDF5, METIS or yaml-cpp header")
