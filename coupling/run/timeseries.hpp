#pragma once
// timeseries.csv: one row per output (per output and body when there are several bodies: a
// `body` column after t), written atomically at every output, so that a killed run keeps its rows;
// the rows go into checkpoints, and a damaged file is restored from them on resume.
#include <string>
#include <vector>

#include "coupling/run/output.hpp"

namespace capsflow::coupling {

class Timeseries {
public:
  // compression: the columns min_tension_over_Gs, compressed_area_fraction at the end; positions
  // (several bodies, a channel): centroid_x, centroid_y, centroid_z, min_gap, wall_gap.
  // stress: S_xx, S_yy, S_zz, S_xy, S_xz, S_yz (the stresslet over mu gammadot V).
  Timeseries(std::string path, int bodies, bool compression = false, bool positions = false, bool stress = false)
      : path_(std::move(path)), bodies_(bodies), compression_(compression), positions_(positions), stress_(stress) {}
  std::string header() const;
  // Appends the event's rows and rewrites the file.
  void add(const OutputEvent& e);
  const std::vector<std::string>& rows() const { return rows_; }
  std::size_t size() const { return rows_.size(); }
  void truncate(std::size_t n) { rows_.resize(n); }  // a rollback
  // The checkpoint's rows: the file is checked against them and rewritten from them (a damaged
  // file is reported); rows after the checkpoint are dropped (redone).
  void restore(const std::vector<std::string>& rows);
  // The numbers of the rows (t, D_xz, theta, volume and area change) per body, for the summary
  // of a resumed run; a malformed row is a capsflow::Error naming `where`.
  std::vector<std::vector<OutputSample>> samples(const std::string& where) const;
  static std::vector<std::vector<OutputSample>> samples(const std::vector<std::string>& rows, int bodies,
                                                        const std::string& where);

private:
  void write() const;
  std::string path_;
  int bodies_;
  bool compression_, positions_, stress_;
  std::vector<std::string> rows_;
};

}  // namespace capsflow::coupling
