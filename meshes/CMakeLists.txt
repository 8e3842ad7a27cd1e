# meshes: 6-node triangle surface meshes — generators, shape maps, gmsh I/O, checks, geometry, VTK.
capsflow_add_module(meshes
  SOURCES surface_mesh.cpp triangle_quadrature.cpp p2_basis.cpp sphere.cpp
  HEADERS surface_mesh.hpp triangle_quadrature.hpp p2_basis.hpp sphere.hpp
  DEPS capsflow::common Eigen3::Eigen)

capsflow_add_tests(meshes_unit LABEL unit
  SOURCES tests/test_sphere.cpp tests/test_basis_quadrature.cpp
  DEPS capsflow::meshes)
