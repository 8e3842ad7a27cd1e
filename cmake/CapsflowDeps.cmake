# Third-party dependencies, all from Debian 12 packages (scripts/bootstrap.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

# SuiteSparse 5.x on Debian ships no CMake config: find CHOLMOD / UMFPACK by hand.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(lib cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
endforeach()
if(NOT TARGET capsflow_suitesparse)
  add_library(capsflow_suitesparse INTERFACE)
  target_include_directories(capsflow_suitesparse INTERFACE ${SUITESPARSE_INCLUDE_DIR})
  target_link_libraries(capsflow_suitesparse INTERFACE
    ${SUITESPARSE_cholmod_LIBRARY} ${SUITESPARSE_umfpack_LIBRARY} ${SUITESPARSE_amd_LIBRARY}
    ${SUITESPARSE_colamd_LIBRARY} ${SUITESPARSE_camd_LIBRARY} ${SUITESPARSE_ccolamd_LIBRARY}
    ${SUITESPARSE_suitesparseconfig_LIBRARY})
  install(TARGETS capsflow_suitesparse EXPORT capsflowTargets)
endif()

pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_library(FFTW3_THREADS_LIBRARY fftw3_threads REQUIRED)

# MPI (Open MPI) with FFTW's MPI transposes: distributed runs under mpirun (common/comm.hpp,
# fluid/stokes_slab.hpp). AUTO: on when both are installed; a serial build works without them.
set(CAPSFLOW_HAVE_MPI OFF)
if(NOT CAPSFLOW_MPI STREQUAL "OFF")
  enable_language(C)  # (MPI's C interface: the C++ bindings are deprecated)
  find_package(MPI COMPONENTS C)
  find_library(FFTW3_MPI_LIBRARY fftw3_mpi)
  find_path(FFTW3_MPI_INCLUDE_DIR fftw3-mpi.h)
  if(MPI_C_FOUND AND FFTW3_MPI_LIBRARY AND FFTW3_MPI_INCLUDE_DIR)
    set(CAPSFLOW_HAVE_MPI ON)
  elseif(CAPSFLOW_MPI STREQUAL "ON")
    message(FATAL_ERROR "CAPSFLOW_MPI=ON needs libopenmpi-dev and libfftw3-mpi-dev")
  endif()
  find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec)
endif()
message(STATUS "capsflow: MPI ${CAPSFLOW_HAVE_MPI}")

if(CAPSFLOW_WITH_GMSH)
  find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
  find_library(GMSH_LIBRARY gmsh REQUIRED)
endif()

if(CAPSFLOW_OPENMP)
  find_package(OpenMP)
endif()

# HDF5 (serial) for snapshots as run.h5 + XDMF (coupling/run/h5_file.cpp): by pkg-config, as FFTW
pkg_check_modules(HDF5 REQUIRED hdf5)
find_library(HDF5_C_LIBRARY hdf5 HINTS ${HDF5_LIBRARY_DIRS} REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)   # scene files (coupling)
if(CAPSFLOW_BUILD_APPS)
  find_package(CLI11 REQUIRED)
endif()
if(CAPSFLOW_BUILD_TESTS)
  find_package(doctest REQUIRED)
  include(doctest)
endif()
# Plots and read-back tests use Debian's python3 (matplotlib, numpy, meshio live there), not a
# python that may come first on PATH.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "python with numpy/matplotlib/meshio")
endif()
find_package(Python3 COMPONENTS Interpreter)
