#pragma once
// Runs a plot script of verification/plots/ with Debian's python3 (matplotlib). A missing
// python or matplotlib is reported, never fatal: the CSV and JSON results are already written.
#include <string>

namespace capsflow::verification {

// Returns true if the plot was made. `args` is appended to the command line (quote paths).
bool run_plot(const std::string& script, const std::string& args);
// Directory of the plot scripts (source tree, or the installed share/capsflow/plots).
std::string plot_dir();

}  // namespace capsflow::verification
