#pragma once
// suspension.csv (time.stress): the suspension's particle stress at every output — the volume
// fraction phi of the bodies in the box, the effective viscosity mu_eff / mu = 1 + Sigma^p_xz /
// (mu gammadot) and the normal-stress differences N1, N2 over mu gammadot (Sigma^p = the sum of
// the bodies' stresslets over the box's volume; bodies/stresslet.hpp); in a channel also the mean
// flow rate over the one without bodies (its inverse: the apparent viscosity). Rewritten atomically
// at every output; on resume its rows up to the checkpoint are kept.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "coupling/run/output.hpp"

namespace capsflow::coupling {

class SuspensionStress {
public:
  SuspensionStress(std::string path, double box_volume, bool channel, bool resume, double t_resume);
  // The bodies' stresslets (over mu gammadot V_b) and volumes V_b at time t; flow_rate: Q / Q0 (channel).
  void add(double t, const std::vector<BodyOutput>& bodies, double flow_rate);
  void truncate(double t);  // rows after t go (a rollback)
  // The latest row for summary.json: t, volume fraction, effective viscosity, N1, N2 (and the flow
  // rate ratio in a channel), and the intrinsic viscosity (mu_eff / mu - 1) / phi.
  nlohmann::json last() const { return last_; }

private:
  void write() const;
  std::string path_;
  double V_;
  bool channel_;
  std::vector<std::pair<double, std::string>> rows_;
  nlohmann::json last_;
};

}  // namespace capsflow::coupling
