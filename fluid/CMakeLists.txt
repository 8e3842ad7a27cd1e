# fluid: MAC-grid flow solvers (paper's projection/ADI scheme, exact FFT Stokes fast paths,
# variable-viscosity Krylov, indicator function). Depends only on capsflow::common.
find_package(LAPACK REQUIRED)
set(FLUID_SOURCES grid.cpp field.cpp viscosity.cpp operators.cpp fft.cpp banded.cpp stokes_fft.cpp stokes_modes.cpp stokes_banded.cpp poisson.cpp
  stokes_varmu.cpp stokes_varmu_local.cpp stokes_window.cpp stokes_window_modes.cpp poisson_window.cpp adi.cpp projection.cpp unsteady.cpp manufactured.cpp verify.cpp)
set(FLUID_HEADERS stepper_state.hpp grid.hpp field.hpp viscosity.hpp operators.hpp fft.hpp banded.hpp tridiag.hpp stokes_fft.hpp stokes_modes.hpp stokes_banded.hpp stokes_window.hpp stokes_window_modes.hpp simd_lanes.hpp poisson_window.hpp threads.hpp viscous_stencil.hpp
  poisson.hpp stokes_varmu.hpp gmres_cycle.hpp adi.hpp projection.hpp unsteady.hpp manufactured.hpp verify.hpp)
set(FLUID_DEPS capsflow::common Eigen3::Eigen PkgConfig::FFTW3 ${FFTW3_THREADS_LIBRARY} ${LAPACK_LIBRARIES})
if(TARGET OpenMP::OpenMP_CXX)
  list(APPEND FLUID_DEPS OpenMP::OpenMP_CXX)
endif()
set(FLUID_PRIVATE "")
list(APPEND FLUID_HEADERS stokes_slab.hpp)
if(CAPSFLOW_HAVE_MPI)  # the distributed exact Stokes solve (MPI runs); without MPI a stub that refuses
  list(APPEND FLUID_SOURCES stokes_slab.cpp)
  set(FLUID_PRIVATE ${FFTW3_MPI_LIBRARY} ${MPI_C_LIBRARIES})
else()
  list(APPEND FLUID_SOURCES stokes_slab_none.cpp)
endif()
capsflow_add_module(fluid SOURCES ${FLUID_SOURCES} HEADERS ${FLUID_HEADERS} DEPS ${FLUID_DEPS} PRIVATE_DEPS ${FLUID_PRIVATE})
if(CAPSFLOW_HAVE_MPI)
  target_include_directories(capsflow_fluid PRIVATE ${MPI_C_INCLUDE_DIRS} ${FFTW3_MPI_INCLUDE_DIR})
  target_compile_definitions(capsflow_fluid PUBLIC CAPSFLOW_HAVE_MPI PRIVATE OMPI_SKIP_MPICXX)
endif()
# complex products without the C99 inf/NaN recovery branch (our values are finite)
target_compile_options(capsflow_fluid PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fcx-limited-range>)
# the mode kernels are built for two instruction sets and must agree bit for bit: no FMA contraction
# whatever -march says (CAPSFLOW_NATIVE)
set_source_files_properties(stokes_modes.cpp stokes_window_modes.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

capsflow_add_tests(fluid_unit LABEL unit
  SOURCES tests/test_stokes_fft.cpp tests/test_grid_operators.cpp tests/test_solvers.cpp tests/test_noncubic.cpp
  DEPS capsflow::fluid)
capsflow_add_tests(fluid_verification LABEL verification TIMEOUT 300
  SOURCES tests/test_verification.cpp tests/test_noncubic_order.cpp
  DEPS capsflow::fluid)

# The distributed solve against the serial one, on 1, 2 and 3 ranks (MPI builds).
if(CAPSFLOW_BUILD_TESTS AND CAPSFLOW_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  add_executable(test_stokes_slab tests/test_stokes_slab.cpp)
  target_link_libraries(test_stokes_slab PRIVATE capsflow_warnings capsflow::fluid ${MPI_C_LIBRARIES})
  target_include_directories(test_stokes_slab PRIVATE ${MPI_C_INCLUDE_DIRS})
  target_compile_definitions(test_stokes_slab PRIVATE OMPI_SKIP_MPICXX)
  foreach(np 1 2 3)
    add_test(NAME fluid_mpi:stokes_slab_np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np ${np} $<TARGET_FILE:test_stokes_slab>)
    set_tests_properties(fluid_mpi:stokes_slab_np${np} PROPERTIES LABELS "unit;mpi" TIMEOUT 120 PROCESSORS ${np})
  endforeach()
endif()

# The CLI's reduced verification run (`capsflow verify fluid`), as CI runs it.
if(CAPSFLOW_BUILD_TESTS AND CAPSFLOW_BUILD_APPS)
  add_test(NAME fluid_verify_cli COMMAND capsflow verify fluid)
  set_tests_properties(fluid_verify_cli PROPERTIES LABELS verification TIMEOUT 300)
endif()
