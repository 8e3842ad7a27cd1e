# coupling: the immersed boundary between shell and fluid — discrete delta, spreading/interpolation,
# indicator function, capsule diagnostics (and the time integrators). Sees both shell and fluid.
set(COUPLING_SOURCES
  spreading.cpp
  indicator.cpp
  diagnostics.cpp
  shell_structure.cpp
  subdivision_structure.cpp
  capsule_body.cpp
  stokes_flow.cpp
  unsteady_flow.cpp
  ib_system.cpp
  gmres.cpp
  integrators.cpp
  local_mobility.cpp
  rkc.cpp
  stokeslet_mobility.cpp
  scene.cpp
  capsule_run.cpp
  volume_correction.cpp
  checkpoint.cpp
  dense_output.cpp
  run_checks.cpp
  resources.cpp
)
set(COUPLING_HEADERS
  ib_kernel.hpp
  spreading.hpp
  indicator.hpp
  diagnostics.hpp
  interface.hpp
  shell_structure.hpp
  subdivision_structure.hpp
  capsule_body.hpp
  stokes_flow.hpp
  unsteady_flow.hpp
  ib_system.hpp
  gmres.hpp
  integrators.hpp
  local_mobility.hpp
  rkc.hpp
  stokeslet_mobility.hpp
  scene.hpp
  capsule_run.hpp
  volume_correction.hpp
  checkpoint.hpp
  dense_output.hpp
  run_checks.hpp
  resources.hpp
)
set(COUPLING_DEPS capsflow::fluid capsflow::shell capsflow::meshes capsflow::common Eigen3::Eigen capsflow_suitesparse
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
if(TARGET OpenMP::OpenMP_CXX)
  list(APPEND COUPLING_DEPS OpenMP::OpenMP_CXX)
endif()
capsflow_add_module(coupling SOURCES ${COUPLING_SOURCES} HEADERS ${COUPLING_HEADERS} DEPS ${COUPLING_DEPS})

set(COUPLING_UNIT_TESTS
  tests/test_spreading.cpp
  tests/test_diagnostics.cpp
  tests/test_gmres.cpp
  tests/test_scene.cpp
  tests/test_volume_correction.cpp
  tests/test_run_checks.cpp
  tests/test_subdivision_structure.cpp
  tests/test_local_mobility.cpp
  tests/test_rkc.cpp
  tests/test_stokeslet_mobility.cpp
)
capsflow_add_tests(coupling_unit LABEL unit SOURCES ${COUPLING_UNIT_TESTS} DEPS capsflow::coupling)

capsflow_add_tests(coupling_runs LABEL verification TIMEOUT 600
  SOURCES tests/test_capsule_run.cpp DEPS capsflow::coupling)
capsflow_add_tests(coupling_spectrum LABEL verification TIMEOUT 600
  SOURCES tests/test_mobility_spectrum.cpp DEPS capsflow::coupling)
