// Unit sphere (the equal-volume radius a = 1), second-order triangles of target size h.
//   gmsh -2 -setnumber h 0.2 sphere.geo      or capsflow mesh --geo sphere.geo --size 0.2
SetFactory("OpenCASCADE");
DefineConstant[ h = {0.2, Min 1e-3, Max 1, Name "Parameters/h"} ];
Sphere(1) = {0, 0, 0, 1};
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.ElementOrder = 2;
