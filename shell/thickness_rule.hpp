#pragma once
// Through-thickness integration: Simpson's rule over xi^3 in [-h/2, h/2] (text after eq. 65).
// 3 points is the paper's rule; 5 points is composite Simpson on two halves.
#include <vector>

namespace capsflow::shell {

struct ThicknessPoint {
  double xi3;  // reference thickness coordinate
  double w;    // weight (sums to h)
};

inline std::vector<ThicknessPoint> simpson_rule(double h, int points) {
  if (points == 5)
    return {{-h / 2, h / 12}, {-h / 4, h / 3}, {0, h / 6}, {h / 4, h / 3}, {h / 2, h / 12}};
  return {{-h / 2, h / 6}, {0, 2 * h / 3}, {h / 2, h / 6}};
}

}  // namespace capsflow::shell
