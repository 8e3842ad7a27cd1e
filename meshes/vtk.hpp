#pragma once
// VTK XML output: .vtu unstructured grids of VTK_QUADRATIC_TRIANGLE (type 22) cells — VTK's node
// order is ours (vertices, then mid nodes of edges 01, 12, 20) — with named point and cell fields,
// and .pvd collections for time series. Files are written atomically (write_atomic).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "meshes/surface_mesh.hpp"

namespace capsflow::meshes {

// A named field: one row per point (or cell), 1 column (scalar) or 3 (vector).
struct VtkField {
  std::string name;
  Eigen::MatrixXd values;
};

enum class VtkEncoding { Ascii, Binary };  // Binary: inline base64, UInt64 byte-count header

struct VtkData {
  std::vector<VtkField> point_data;
  std::vector<VtkField> cell_data;
  void add_point(const std::string& name, const Eigen::MatrixXd& v) { point_data.push_back({name, v}); }
  void add_cell(const std::string& name, const Eigen::MatrixXd& v) { cell_data.push_back({name, v}); }
};

// Throws capsflow::Error on bad field sizes or an unwritable path.
void write_vtu(const std::string& path, const SurfaceMesh& m, const VtkData& data = {},
               VtkEncoding enc = VtkEncoding::Binary);

// base64 (RFC 4648, with padding), exposed for tests.
std::string base64_encode(const unsigned char* data, std::size_t n);

// A ParaView .pvd collection: entries (time, file relative to the .pvd's folder). Constructing it
// on an existing .pvd keeps its entries (a resumed run appends); add() rewrites the file.
class PvdCollection {
 public:
  explicit PvdCollection(std::string path, bool keep_existing = true);
  // Appends (time, file) — entries at times >= time are dropped first (a restart overwrites).
  void add(double time, const std::string& file);
  void write() const;
  struct Entry {
    double time;
    std::string file;
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace capsflow::meshes
