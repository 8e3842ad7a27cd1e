#!/usr/bin/python3
"""Reads the .vtu files written by write_vtu_sample with meshio (and VTK's Python module when
available) and checks counts, cell type, connectivity and field values against values computed
here from the points.   check_vtu.py WRITER OUTDIR"""
import subprocess
import sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np

writer, outdir = sys.argv[1], sys.argv[2]
subprocess.run([writer, outdir], check=True)

NODES, ELEMS = 8 * 4 * 2 + 2, 8 * 4  # octahedron refined once: 32 quadratic triangles, 66 nodes
meshes = {}
for name in ("ascii", "binary"):
    m = meshio.read(f"{outdir}/{name}.vtu")
    assert m.points.shape == (NODES, 3), m.points.shape
    assert len(m.cells) == 1 and m.cells[0].type == "triangle6", [c.type for c in m.cells]
    conn = m.cells[0].data
    assert conn.shape == (ELEMS, 6), conn.shape
    r = np.linalg.norm(m.points, axis=1)
    assert np.allclose(r, 2.0, rtol=0, atol=1e-14), "nodes not on the sphere of radius 2"
    assert np.allclose(m.point_data["radius"], r, rtol=0, atol=1e-15)
    assert np.array_equal(m.point_data["position"], m.points)
    assert np.array_equal(m.cell_data["element"][0].ravel(), np.arange(ELEMS))
    cent = m.points[conn[:, :3]].mean(axis=1)
    assert np.allclose(m.cell_data["centroid"][0], cent, rtol=0, atol=1e-15)
    # node order: mid node 3 + k lies on the arc over edge (k, k+1)
    for k in range(3):
        mid = 0.5 * (m.points[conn[:, k]] + m.points[conn[:, (k + 1) % 3]])
        mid *= 2.0 / np.linalg.norm(mid, axis=1)[:, None]
        assert np.allclose(m.points[conn[:, 3 + k]], mid, atol=1e-14), f"mid node {3 + k}"
    meshes[name] = m
assert np.array_equal(meshes["ascii"].points, meshes["binary"].points), "ascii and binary differ"
assert np.array_equal(meshes["ascii"].cells[0].data, meshes["binary"].cells[0].data)

pvd = ET.parse(f"{outdir}/series.pvd").getroot()
sets = pvd.findall("./Collection/DataSet")
assert [(float(s.get("timestep")), s.get("file")) for s in sets] == [(0.0, "ascii.vtu"), (0.5, "binary.vtu")]

try:
    import vtk  # independent second reader, if Debian's python3-vtk is installed
except ImportError:
    vtk = None
if vtk is not None:
    for name in ("ascii", "binary"):
        rd = vtk.vtkXMLUnstructuredGridReader()
        rd.SetFileName(f"{outdir}/{name}.vtu")
        rd.Update()
        g = rd.GetOutput()
        assert g.GetNumberOfPoints() == NODES and g.GetNumberOfCells() == ELEMS
        assert all(g.GetCellType(i) == vtk.VTK_QUADRATIC_TRIANGLE for i in range(ELEMS))
        assert g.GetPointData().GetArray("radius").GetNumberOfTuples() == NODES
        assert abs(g.GetPointData().GetArray("radius").GetValue(5) - 2.0) < 1e-15
print("check_vtu: meshio" + (" and VTK" if vtk else "") + " read", NODES, "nodes,", ELEMS, "triangle6 cells: OK")
