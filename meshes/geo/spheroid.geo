// Oblate spheroid of aspect ratio b/a ("ratio"): x = R x0, y = R y0, z = ratio R z0 on the unit
// sphere, R = (1/ratio)^(1/3) so that the volume is 4 pi / 3. Second-order triangles of size h.
SetFactory("OpenCASCADE");
DefineConstant[ h = {0.2, Min 1e-3, Max 1, Name "Parameters/h"},
                linear = {0, Choices {0, 1}, Name "Parameters/linear"},
                ratio = {0.5, Min 0.05, Max 1, Name "Parameters/ratio"} ];
R = (1 / ratio)^(1/3);
Sphere(1) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {R, R, ratio * R}} { Volume{1}; }
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.ElementOrder = 2;
Mesh.SecondOrderLinear = linear;  // 1: straight mid nodes (capsflow then projects onto the exact surface)
