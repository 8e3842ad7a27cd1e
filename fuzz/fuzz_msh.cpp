// Fuzzing harness: the .msh reader (gmsh's reader through meshes::read_msh, then our extraction of
// the 6-node triangles and meshes::check_mesh). Any input may fail only with capsflow::Error.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "meshes/checks.hpp"
#include "meshes/gmsh_io.hpp"

using namespace capsflow;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/capsflow-fuzz-" + std::to_string(getpid()) + ".msh";
  {
    std::ofstream o(path, std::ios::binary);
    o.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    meshes::SurfaceMesh m = meshes::read_msh(path);
    (void)meshes::check_mesh(m);
  } catch (const Error&) {
  }
  return 0;
}
