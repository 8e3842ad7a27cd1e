#include "verification/plotting.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "common/comm.hpp"

namespace capsflow::verification {

std::string plot_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("CAPSFLOW_PLOT_DIR")) return env;
  const fs::path src = fs::path(CAPSFLOW_SOURCE_DIR) / "verification" / "plots";
  if (fs::exists(src)) return src.string();
  return (fs::path(CAPSFLOW_INSTALL_DATADIR) / "capsflow" / "plots").string();
}

bool run_plot(const std::string& script, const std::string& args) {
  namespace fs = std::filesystem;
  if (!capsflow::comm::root()) return true;  // (an MPI job's plots are rank 0's, as its files)
  const fs::path path = fs::path(plot_dir()) / script;
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (!fs::exists(path)) {
    std::cerr << "note: plot script " << path << " not found; no plot made\n";
    return false;
  }
  const std::string cmd = python + " '" + path.string() + "' " + args;
  const int rc = std::system(cmd.c_str());
  if (rc != 0) std::cerr << "note: plotting failed (" << cmd << "); results are in the CSV/JSON files\n";
  return rc == 0;
}

}  // namespace capsflow::verification
