# common: the few utilities every module shares (errors with context, atomic file output, timing,
# the per-phase wall-time split).
set(COMMON_PRIVATE "")
if(CAPSFLOW_HAVE_MPI)
  set(COMMON_PRIVATE ${MPI_C_LIBRARIES})
endif()
capsflow_add_module(common
  SOURCES atomic_write.cpp comm.cpp profile.cpp validate.cpp units.cpp
  HEADERS error.hpp atomic_write.hpp comm.hpp timer.hpp profile.hpp validate.hpp units.hpp
  PRIVATE_DEPS ${COMMON_PRIVATE})
if(CAPSFLOW_HAVE_MPI)
  target_compile_definitions(capsflow_common PRIVATE CAPSFLOW_HAVE_MPI OMPI_SKIP_MPICXX)
  target_include_directories(capsflow_common PRIVATE ${MPI_C_INCLUDE_DIRS})
endif()

capsflow_add_tests(common_unit LABEL unit
  SOURCES tests/test_units.cpp
  DEPS capsflow::common)
