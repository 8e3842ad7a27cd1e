# coupling: the bodies, the immersed boundary between shell and fluid, the time integration and the
# driver of runs. Sees both shell and fluid; its folders depend one way: run -> time, bodies, ib;
#   ib/      transfer kernels, spreading/interpolation, indicator, background flows, flow adapters
#   bodies/  a body (mesh, shell structure, diagnostics, volume control) and the set of them
#   time/    velocity model, integrators (one file each, a registry), step controller, dense output
#   run/     scene schema, simulation (set-up, loop, outputs, summary), observers, checkpoints
set(COUPLING_SOURCES
  ib/background_flow.cpp
  ib/ib_model.cpp
  ib/indicator.cpp
  ib/interface.cpp
  ib/slab_stokes_flow.cpp
  ib/spreading.cpp
  ib/stokes_flow.cpp
  ib/unsteady_flow.cpp
  bodies/body.cpp
  bodies/body_set.cpp
  bodies/contact.cpp
  bodies/placement.cpp
  bodies/diagnostics.cpp
  bodies/element_family.cpp
  bodies/shell_structure.cpp
  bodies/stresslet.cpp
  bodies/subdivision_structure.cpp
  bodies/volume_correction.cpp
  time/dense_output.cpp
  time/euler.cpp
  time/gmres.cpp
  time/implicit_midpoint.cpp
  time/preconditioned.cpp
  time/registry.cpp
  time/rk2.cpp
  time/rkc.cpp
  time/rkc_integrator.cpp
  time/step_controller.cpp
  run/checkpoint.cpp
  run/flow_snapshots.cpp
  run/h5_file.cpp
  run/hdf5_snapshots.cpp
  run/ib_physics.cpp
  run/progress.cpp
  run/resources.cpp
  run/run_checks.cpp
  run/run_directory.cpp
  run/scene_cell.cpp
  run/scene_keys.cpp
  run/scene_parse.cpp
  run/scene_rules.cpp
  run/scene_schema.cpp
  run/scene_text.cpp
  run/simulation.cpp
  run/simulation_output.cpp
  run/simulation_setup.cpp
  run/simulation_summary.cpp
  run/snapshots.cpp
  run/suspension.cpp
  run/timeseries.cpp
)
set(COUPLING_HEADERS
  binary_io.hpp
  scene.hpp
  ib/background_flow.hpp
  ib/ib_kernel.hpp
  ib/ib_model.hpp
  ib/indicator.hpp
  ib/interface.hpp
  ib/spreading.hpp
  ib/stokes_flow.hpp
  ib/unsteady_flow.hpp
  bodies/body.hpp
  bodies/body_set.hpp
  bodies/contact.hpp
  bodies/placement.hpp
  bodies/diagnostics.hpp
  bodies/element_family.hpp
  bodies/global_constraints.hpp
  bodies/shell_structure.hpp
  bodies/stresslet.hpp
  bodies/subdivision_structure.hpp
  bodies/volume_correction.hpp
  time/dense_output.hpp
  time/explicit_steps.hpp
  time/gmres.hpp
  time/implicit_midpoint.hpp
  time/integrator.hpp
  time/norms.hpp
  time/preconditioned.hpp
  time/rkc.hpp
  time/rkc_integrator.hpp
  time/step_controller.hpp
  time/velocity_model.hpp
  run/checkpoint.hpp
  run/flow_snapshots.hpp
  run/h5_file.hpp
  run/hdf5_snapshots.hpp
  run/ib_physics.hpp
  run/output.hpp
  run/physics.hpp
  run/progress.hpp
  run/resources.hpp
  run/run_checks.hpp
  run/run_directory.hpp
  run/scene_schema.hpp
  run/simulation.hpp
  run/simulation_parts.hpp
  run/snapshots.hpp
  run/suspension.hpp
  run/timeseries.hpp
)
set(COUPLING_DEPS capsflow::fluid capsflow::shell capsflow::meshes capsflow::common Eigen3::Eigen capsflow_suitesparse
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
if(TARGET OpenMP::OpenMP_CXX)
  list(APPEND COUPLING_DEPS OpenMP::OpenMP_CXX)
endif()
capsflow_add_module(coupling SOURCES ${COUPLING_SOURCES} HEADERS ${COUPLING_HEADERS} DEPS ${COUPLING_DEPS}
  PRIVATE_DEPS ${HDF5_C_LIBRARY})
target_include_directories(capsflow_coupling PRIVATE ${HDF5_INCLUDE_DIRS})  # (run/h5_file.cpp only)

set(COUPLING_UNIT_TESTS
  tests/test_spreading.cpp
  tests/test_diagnostics.cpp
  tests/test_gmres.cpp
  tests/test_scene.cpp
  tests/test_scene_cell.cpp
  tests/test_volume_correction.cpp
  tests/test_run_checks.cpp
  tests/test_subdivision_structure.cpp
  tests/test_rkc.cpp
  tests/test_step_controller.cpp
  tests/test_background.cpp
  tests/test_contact.cpp
  tests/test_stresslet.cpp
  tests/test_placement.cpp
  tests/test_hdf5_output.cpp
)
capsflow_add_tests(coupling_unit LABEL unit SOURCES ${COUPLING_UNIT_TESTS} DEPS capsflow::coupling)

capsflow_add_tests(coupling_runs LABEL verification TIMEOUT 600
  SOURCES tests/test_capsule_run.cpp DEPS capsflow::coupling)
