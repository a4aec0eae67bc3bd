cmake_minimum_required(VERSION 3.20)
project(mrmps VERSION 0.1.0 LANGUAGES C CXX)

# mrmps: MPI-parallel multi-resolution improved MPS (Tang, Wan et al. 2016).
# Dependencies come from Debian's packages; scripts/run and scripts/test install them.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra)
option(MRMPS_WERROR "Treat warnings as errors" OFF)
if(MRMPS_WERROR)
  add_compile_options(-Werror)
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# HDF5 must be the parallel (MPI-IO) build: the output is written collectively.
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR
    "mrmps needs the parallel build of HDF5 (H5_HAVE_PARALLEL), but CMake found a serial "
    "one (${HDF5_INCLUDE_DIRS}). On Debian install libhdf5-openmpi-dev, and remove "
    "libhdf5-dev from the search path or set HDF5_ROOT to the openmpi build.")
endif()

# Debian's PETSc is built without METIS, so METIS is linked here on its own.
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)

add_library(mrmps_core STATIC
  src/case_config.cpp
  src/geometry.cpp
  src/kernel.cpp
  src/neighbor_search.cpp
  src/domain.cpp
  src/balance.cpp
  src/operators.cpp
  src/free_surface.cpp
  src/collision.cpp
  src/ppe.cpp
  src/io.cpp
  src/series.cpp
  src/probes.cpp
  src/gauges.cpp
  src/body.cpp
  src/checkpoint.cpp
  src/run_control.cpp
  src/timers.cpp
  src/solver.cpp
  src/solver_checkpoint.cpp
)
target_include_directories(mrmps_core PUBLIC include ${METIS_INCLUDE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(mrmps_core PUBLIC
  MPI::MPI_CXX PkgConfig::PETSC Eigen3::Eigen yaml-cpp ${HDF5_C_LIBRARIES} ${METIS_LIBRARY})
target_compile_definitions(mrmps_core PUBLIC MRMPS_VERSION="${PROJECT_VERSION}")

add_executable(mrmps src/main.cpp)
target_link_libraries(mrmps PRIVATE mrmps_core)
set_target_properties(mrmps PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(MRMPS_TESTS "Build the tests" ON)
if(MRMPS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
