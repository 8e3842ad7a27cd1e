#include "coupling/run/suspension.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "common/atomic_write.hpp"

namespace capsflow::coupling {

SuspensionStress::SuspensionStress(std::string path, double box_volume, bool channel, bool resume, double t_resume)
    : path_(std::move(path)), V_(box_volume), channel_(channel) {
  if (!resume) return;
  std::ifstream in(path_);
  std::string line;
  std::getline(in, line);  // (the header)
  while (std::getline(in, line)) {
    const double t = std::strtod(line.c_str(), nullptr);
    if (t <= t_resume + 1e-12) rows_.emplace_back(t, line);
  }
}

void SuspensionStress::add(double t, const std::vector<BodyOutput>& bodies, double flow_rate) {
  Eigen::Matrix3d Sigma = Eigen::Matrix3d::Zero();
  double Vb = 0;
  for (const BodyOutput& b : bodies) {
    Sigma += b.report.volume * b.stresslet / V_;  // (the stresslets are over mu gammadot V_b)
    Vb += b.report.volume;
  }
  std::ostringstream l;
  l << std::setprecision(10) << t << ',' << Vb / V_ << ',' << 1 + Sigma(0, 2) << ',' << Sigma(0, 0) - Sigma(2, 2) << ','
    << Sigma(2, 2) - Sigma(1, 1);
  if (channel_) l << ',' << flow_rate;
  rows_.emplace_back(t, l.str());
  const double phi = Vb / V_;
  last_ = {{"t", t}, {"volume_fraction", phi}, {"effective_viscosity", 1 + Sigma(0, 2)},
           {"intrinsic_viscosity", Sigma(0, 2) / phi}, {"N1", Sigma(0, 0) - Sigma(2, 2)}, {"N2", Sigma(2, 2) - Sigma(1, 1)}};
  if (channel_) last_["flow_rate_ratio"] = flow_rate;
  write();
}

void SuspensionStress::truncate(double t) {
  while (!rows_.empty() && rows_.back().first > t + 1e-12) rows_.pop_back();
}

void SuspensionStress::write() const {
  write_atomic(path_, [&](std::ostream& os) {
    os << "t,volume_fraction,effective_viscosity,N1,N2" << (channel_ ? ",flow_rate_ratio" : "") << '\n';
    for (const auto& r : rows_) os << r.second << '\n';
  });
}

}  // namespace capsflow::coupling
