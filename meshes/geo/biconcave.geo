// Biconcave disc of eq. (74): x = R x0, y = R y0, z = 0.5 R z0 (C0 + C1 r^2 + C2 r^4) on the unit
// sphere (r^2 = x0^2 + y0^2), R chosen for the volume 4 pi / 3:
//   V(R = 1) = pi (2 C0/3 + 4 C1/15 + 16 C2/105).
// The profile, parametrised by the polar angle, is two splines (upper and lower half, np odd)
// through np points in the xz plane, revolved about z. Second-order triangles of size h.
// gmsh's own curved mid-node placement on this surface is slow (seconds); capsflow's
// `mesh --shape biconcave --size h` sets linear = 1 and projects onto the exact surface instead.
SetFactory("OpenCASCADE");
DefineConstant[ h = {0.15, Min 1e-3, Max 1, Name "Parameters/h"},
                linear = {0, Choices {0, 1}, Name "Parameters/linear"},
                np = {121, Min 9, Max 2001, Step 2, Name "Parameters/np"} ];
C0 = 0.2072; C1 = 2.0026; C2 = -1.1228;
R = (4 / 3 / (2 * C0 / 3 + 4 * C1 / 15 + 16 * C2 / 105))^(1/3);
For i In {0 : np - 1}
  phi = Pi * i / (np - 1);
  s = Sin(phi); c = Cos(phi);
  If (i == 0 || i == np - 1)
    s = 0;
  EndIf
  Point(i + 1) = {R * s, 0, 0.5 * R * c * (C0 + C1 * s^2 + C2 * s^4)};
EndFor
m = (np - 1) / 2;
Spline(1) = {1 : m + 1};
Spline(2) = {m + 1 : np};
Extrude {{0, 0, 1}, {0, 0, 0}, 2 * Pi} { Curve{1, 2}; }
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.ElementOrder = 2;
Mesh.SecondOrderLinear = linear;  // 1: straight mid nodes (capsflow then projects onto the exact surface)
