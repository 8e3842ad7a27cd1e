#include "meshes/gmsh_io.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <unordered_map>
#include <vector>

#include <gmsh.h>

#include "common/error.hpp"
#include "meshes/checks.hpp"

namespace capsflow::meshes {
namespace {

std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}

// One gmsh session: lock, initialise quietly, finalise on scope exit (also on exceptions).
class GmshSession {
 public:
  explicit GmshSession(bool verbose) : lock_(gmsh_mutex()) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
    gmsh::option::setNumber("General.Verbosity", verbose ? 5 : 1);
    // gmsh 4.8 throws from inside its parser on an error when AbortOnError = 2 (the API default),
    // leaving stale input in the lexer that breaks every later parse. So: no throwing, and errors
    // are collected from the logger instead (gmsh_call).
    gmsh::option::setNumber("General.AbortOnError", 0);
    gmsh::logger::start();
  }
  ~GmshSession() {
    try {
      gmsh::logger::stop();
      gmsh::finalize();
    } catch (...) {
    }
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
};

// gmsh 4.8 throws a non-std exception; its message is in the logger.
std::string last_gmsh_error() {
  std::string s;
  try {
    gmsh::logger::getLastError(s);
  } catch (...) {
  }
  return s.empty() ? "gmsh failed" : s;
}

std::size_t log_size() {
  std::vector<std::string> log;
  gmsh::logger::get(log);
  return log.size();
}

// Runs f and throws capsflow::Error if it threw or if gmsh logged an error meanwhile.
template <class F>
void gmsh_call(const std::string& path, const std::string& what, F&& f) {
  const std::size_t n0 = log_size();
  try {
    f();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path, 0, what + ": " + e.what());
  } catch (...) {
    throw Error(path, 0, what + ": " + last_gmsh_error());
  }
  std::vector<std::string> log;
  gmsh::logger::get(log);
  std::string errors;
  for (std::size_t i = n0; i < log.size(); ++i)
    if (log[i].rfind("Error", 0) == 0)
      errors += (errors.empty() ? "" : "; ") + log[i].substr(std::min<std::size_t>(7, log[i].size()));
  if (!errors.empty()) throw Error(path, 0, what + ": " + errors);
}

void require_readable(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw Error(path, 0, "cannot open file (missing or unreadable)");
}

// Our local node k = gmsh local node perm[k], found from gmsh's reference coordinates.
std::array<int, 6> tri6_permutation() {
  std::string name;
  int dim = 0, order = 0, nn = 0, np = 0;
  std::vector<double> lc;
  gmsh::model::mesh::getElementProperties(9, name, dim, order, nn, lc, np);
  if (nn != 6 || dim != 2) throw Error("gmsh: element type 9 is not a 6-node triangle");
  const double ours[6][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
  std::array<int, 6> perm{};
  for (int k = 0; k < 6; ++k) {
    perm[k] = -1;
    for (int g = 0; g < 6; ++g)
      if (std::abs(lc[2 * g] - ours[k][0]) < 1e-12 && std::abs(lc[2 * g + 1] - ours[k][1]) < 1e-12)
        perm[k] = g;
    if (perm[k] < 0) throw Error("gmsh: unexpected reference node layout of the 6-node triangle");
  }
  return perm;
}

// The type-9 triangles of the current model, compactly renumbered.
SurfaceMesh extract_tri6(const std::string& path) {
  SurfaceMesh m;
  m.source = path;
  std::vector<int> types;
  std::vector<std::size_t> etags, enodes, ntags;
  std::vector<double> xyz, par;
  std::array<int, 6> perm{};
  gmsh_call(path, "reading the mesh", [&] {
    gmsh::model::mesh::getElementTypes(types, 2);
    perm = tri6_permutation();
    gmsh::model::mesh::getElementsByType(9, etags, enodes);
    gmsh::model::mesh::getNodes(ntags, xyz, par, -1, -1, false, false);
  });
  if (etags.empty()) {
    std::string found;
    for (int t : types) {
      std::string name;
      int dim = 0, order = 0, nn = 0, np = 0;
      std::vector<double> lc;
      gmsh_call(path, "reading the mesh",
                [&] { gmsh::model::mesh::getElementProperties(t, name, dim, order, nn, lc, np); });
      found += (found.empty() ? "" : ", ") + name + " (type " + std::to_string(t) + ")";
    }
    throw Error(path, 0,
                "no second-order triangles (gmsh element type 9) in the mesh" +
                    (found.empty() ? std::string(" — it has no surface elements at all")
                                   : "; surface elements found: " + found +
                                         " — mesh with Mesh.ElementOrder = 2 (or gmsh -2)"));
  }
  std::unordered_map<std::size_t, std::size_t> where;  // gmsh node tag -> position in xyz
  where.reserve(ntags.size());
  for (std::size_t i = 0; i < ntags.size(); ++i) where.emplace(ntags[i], i);
  std::unordered_map<std::size_t, int> ours;  // gmsh node tag -> our compact index
  std::vector<std::size_t> used;
  m.elems.resize(etags.size());
  for (std::size_t e = 0; e < etags.size(); ++e)
    for (int k = 0; k < 6; ++k) {
      const std::size_t tag = enodes[6 * e + perm[k]];
      auto [it, inserted] = ours.try_emplace(tag, static_cast<int>(used.size()));
      if (inserted) {
        if (!where.count(tag))
          throw Error(path, 0,
                      "element " + std::to_string(etags[e]) + " refers to node " + std::to_string(tag) +
                          " which the file does not define");
        used.push_back(tag);
      }
      m.elems[e][k] = it->second;
    }
  m.x.resize(static_cast<Eigen::Index>(used.size()), 3);
  for (std::size_t i = 0; i < used.size(); ++i) {
    const std::size_t p = where.at(used[i]);
    for (int c = 0; c < 3; ++c) m.x(static_cast<Eigen::Index>(i), c) = xyz[3 * p + c];
  }
  if (!m.x.allFinite()) throw Error(path, 0, "node coordinates are not finite numbers");
  return m;
}

void set_parameters(const GmshOptions& opt, const std::string& path) {
  if (opt.size < 0 || !std::isfinite(opt.size))
    throw Error(path, 0, "--size: must be positive, got " + std::to_string(opt.size));
  gmsh_call(path, "setting parameters", [&] {
    if (opt.size > 0) gmsh::onelab::setNumber("Parameters/h", {opt.size});
    for (const auto& [name, value] : opt.numbers) gmsh::onelab::setNumber("Parameters/" + name, {value});
  });
}

void generate(const std::string& geo_path, const GmshOptions& opt) {
  require_readable(geo_path);
  set_parameters(opt, geo_path);
  gmsh_call(geo_path, "gmsh could not load the script", [&] { gmsh::open(geo_path); });
  gmsh_call(geo_path, "gmsh could not mesh the geometry", [&] {
    gmsh::model::mesh::generate(2);
    gmsh::model::mesh::setOrder(2);
  });
}

}  // namespace

SurfaceMesh mesh_geo(const std::string& geo_path, const GmshOptions& opt) {
  GmshSession session(opt.verbose);
  generate(geo_path, opt);
  SurfaceMesh m = extract_tri6(geo_path);
  m.source = geo_path + (opt.size > 0 ? " (h=" + std::to_string(opt.size) + ")" : "");
  return m;
}

SurfaceMesh read_msh_in_process(const std::string& msh_path, bool verbose) {
  require_readable(msh_path);
  GmshSession session(verbose);
  gmsh_call(msh_path, "gmsh could not read the mesh file", [&] { gmsh::open(msh_path); });
  return extract_tri6(msh_path);
}

namespace {
// The child's answer through the pipe: 0 + mesh, or 1 + message.
void put_all(int fd, const void* p, std::size_t n) {
  const char* c = static_cast<const char*>(p);
  while (n > 0) {
    const ssize_t w = ::write(fd, c, n);
    if (w <= 0) _exit(3);
    c += w, n -= static_cast<std::size_t>(w);
  }
}
void put_text(int fd, const std::string& t) {
  const uint64_t n = t.size();
  put_all(fd, &n, sizeof n);
  put_all(fd, t.data(), t.size());
}
struct Bytes {
  std::string b;
  std::size_t pos = 0;
  template <class T>
  bool take(T* v, std::size_t count = 1) {
    const std::size_t n = sizeof(T) * count;
    if (n > b.size() - pos) return false;
    if (n > 0) std::memcpy(v, b.data() + pos, n);
    pos += n;
    return true;
  }
  bool text(std::string& t) {
    uint64_t n = 0;
    if (!take(&n) || n > b.size() - pos) return false;
    t.assign(b.data() + pos, n);
    pos += n;
    return true;
  }
};
}  // namespace

// gmsh 4.8 asserts, crashes or loops for minutes on some malformed files (found by
// fuzz/fuzz_msh.cpp, e.g. a binary MSH 2.2 node block with bad tags): the file is read in a child
// process, so that a crash inside gmsh, or a read that takes longer than 60 s + 20 s per MB,
// becomes an error naming the file.
SurfaceMesh read_msh(const std::string& msh_path, bool verbose) {
  require_readable(msh_path);
  int fds[2];
  if (::pipe(fds) != 0) return read_msh_in_process(msh_path, verbose);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    return read_msh_in_process(msh_path, verbose);
  }
  if (pid == 0) {  // child: read, send, leave without running the parent's exit handlers
    ::close(fds[0]);
    if (!verbose) {  // gmsh's assertion messages: the parent says what happened
      const int null = ::open("/dev/null", O_WRONLY);
      if (null >= 0) ::dup2(null, 2);
    }
    try {
      const SurfaceMesh m = read_msh_in_process(msh_path, verbose);
      const char ok = 0;
      put_all(fds[1], &ok, 1);
      const int64_t nn = m.num_nodes(), ne = m.num_elements();
      put_all(fds[1], &nn, sizeof nn);
      put_all(fds[1], m.x.data(), sizeof(double) * static_cast<std::size_t>(m.x.size()));
      put_all(fds[1], &ne, sizeof ne);
      if (ne > 0) put_all(fds[1], m.elems.data(), sizeof(Tri6) * m.elems.size());
      put_text(fds[1], m.source);
    } catch (const std::exception& e) {
      const char bad = 1;
      put_all(fds[1], &bad, 1);
      put_text(fds[1], e.what());
    }
    ::close(fds[1]);
    _exit(0);
  }
  ::close(fds[1]);
  // some malformed files make gmsh loop for a very long time: a deadline of 60 s + 20 s per MB
  std::error_code ec;
  const double mb = static_cast<double>(std::filesystem::file_size(msh_path, ec)) / 1e6;
  const double limit = 60 + 20 * (ec ? 0 : mb);
  const auto t0 = std::chrono::steady_clock::now();
  Bytes in;
  char buf[1 << 16];
  for (;;) {
    const double left = limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    pollfd pfd{fds[0], POLLIN, 0};
    const int pr = left > 0 ? ::poll(&pfd, 1, static_cast<int>(1000 * left) + 1) : 0;
    if (pr < 0 && errno == EINTR) continue;
    if (pr == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      ::close(fds[0]);
      throw Error(msh_path, 0, "gmsh did not finish reading the file in " + std::to_string(int(limit)) +
                                   " s: it is not a valid mesh file");
    }
    const ssize_t r = ::read(fds[0], buf, sizeof buf);
    if (r == 0) break;
    if (r < 0) {
      if (errno == EINTR) continue;
      break;
    }
    in.b.append(buf, static_cast<std::size_t>(r));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status))
    throw Error(msh_path, 0, "gmsh crashed reading the file (signal " + std::to_string(WTERMSIG(status)) +
                                 "): it is not a valid mesh file");
  char kind = 2;
  in.take(&kind);
  std::string text;
  if (kind == 1 && in.text(text)) throw Error(text);
  SurfaceMesh m;
  int64_t nn = 0, ne = 0;
  bool ok = kind == 0 && in.take(&nn) && nn >= 0 && static_cast<uint64_t>(nn) <= in.b.size() / 24;
  if (ok) {
    m.x.resize(nn, 3);
    ok = in.take(m.x.data(), static_cast<std::size_t>(m.x.size())) && in.take(&ne) && ne >= 0 &&
         static_cast<uint64_t>(ne) <= in.b.size() / sizeof(Tri6);
  }
  if (ok) {
    m.elems.resize(static_cast<std::size_t>(ne));
    ok = in.take(m.elems.data(), m.elems.size()) && in.text(m.source);
  }
  if (!ok) throw Error(msh_path, 0, "reading the mesh failed (the reader process exited with status " +
                                        std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  return m;
}

void write_msh_from_geo(const std::string& geo_path, const std::string& msh_path, const GmshOptions& opt) {
  GmshSession session(opt.verbose);
  generate(geo_path, opt);
  gmsh_call(msh_path, "gmsh could not write", [&] { gmsh::write(msh_path); });
}

std::string standard_geo(Shape shape) {
  const std::string file = shape_name(shape) + ".geo";
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("CAPSFLOW_GEO_DIR")) dirs.emplace_back(env);
#ifdef CAPSFLOW_GEO_SOURCE_DIR
  dirs.emplace_back(CAPSFLOW_GEO_SOURCE_DIR);
#endif
#ifdef CAPSFLOW_GEO_INSTALL_DIR
  dirs.emplace_back(CAPSFLOW_GEO_INSTALL_DIR);
#endif
  for (const auto& d : dirs)
    if (std::ifstream(d + "/" + file)) return d + "/" + file;
  throw Error("cannot find the gmsh script " + file + " (set CAPSFLOW_GEO_DIR)");
}

SurfaceMesh gmsh_shape(Shape shape, double size, double ratio, double theta0, bool verbose) {
  if (!(size > 0)) throw Error("--size: the gmsh element size must be positive, got " + std::to_string(size));
  GmshOptions opt;
  opt.size = size;
  opt.verbose = verbose;
  if (shape == Shape::Spheroid) opt.numbers["ratio"] = ratio, (void)spheroid_radius(ratio);  // validates
  // gmsh's own curved second-order placement on the spline/BSpline surfaces of these two scripts
  // takes seconds (the biconcave disc ~25 s at h = 0.15): take straight mid nodes and put every
  // node on the exact surface instead, which is also more accurate.
  const bool project = shape != Shape::Sphere;
  if (project) opt.numbers["linear"] = 1;
  SurfaceMesh m = mesh_geo(standard_geo(shape), opt);
  if (project) project_to_shape(m, shape, ratio);
  check_mesh(m);  // outward normals (the revolved disc comes out inside out), or a clear error
  if (theta0 != 0.0) rotate_about_y(m, theta0);
  return m;
}

}  // namespace capsflow::meshes
