#include "common/atomic_write.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "common/comm.hpp"
#include "common/error.hpp"
#include "common/profile.hpp"

namespace capsflow {

void write_atomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (!comm::root()) return;  // (an MPI job's files are rank 0's)
  const profile::Scope prof(profile::kIO);
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw Error(path, 0, "cannot create directory: " + ec.message());
  }
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw Error(path, 0, "cannot open for writing");
    write(os);
    os.flush();
    if (!os) {
      std::remove(tmp.c_str());
      throw Error(path, 0, "write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(path, 0, "cannot move into place: " + ec.message());
  }
}

void write_atomic(const std::string& path, const std::string& content) {
  write_atomic(path, [&](std::ostream& os) { os << content; });
}

}  // namespace capsflow
