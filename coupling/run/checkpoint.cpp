#include "coupling/run/checkpoint.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "coupling/binary_io.hpp"

namespace capsflow::coupling {

namespace {

const char kMagic[9] = "CAPSCKP5";  // 5: sections with checksums, one per body

uint64_t fnv1a(const char* p, std::size_t n, uint64_t h = 1469598103934665603ull) {
  for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ull;
  return h;
}

struct Section {
  std::string name, bytes;
};

// The sections but "time" (written from c.time, not copied: it is the bulk of the file).
std::vector<Section> sections_of(const Checkpoint& c) {
  std::vector<Section> s;
  ByteWriter run, rows;
  run(c.scene_text)(c.fingerprint)(c.t)(c.wall)(c.next_output)(c.next_vtk)(static_cast<uint64_t>(c.bodies.size()));
  rows(c.rows);
  s.push_back({"run", run.bytes()});
  s.push_back({"timeseries", rows.bytes()});
  for (std::size_t k = 0; k < c.bodies.size(); ++k) {
    ByteWriter b;
    b(c.bodies[k].state)(c.bodies[k].checks);
    s.push_back({"body." + std::to_string(k), b.bytes()});
  }
  return s;
}

// The sections of a checkpoint file, each checked against its checksum, and the file against its own.
std::vector<Section> read_sections(const std::string& bytes, const std::string& name, bool verify) {
  if (bytes.size() < 16 + sizeof(uint64_t)) throw Error(name, 0, "truncated checkpoint (" + std::to_string(bytes.size()) + " bytes)");
  const std::size_t body = bytes.size() - sizeof(uint64_t);
  uint64_t total = 0;
  std::memcpy(&total, bytes.data() + body, sizeof total);
  if (verify && fnv1a(bytes.data(), body) != total)
    throw Error(name, 0, "damaged checkpoint: its checksum does not match its contents (changed or truncated since it was "
                         "written); it cannot be resumed");
  const std::string content = bytes.substr(8, body - 8);
  ByteReader r(content, name);
  uint64_t n = 0;
  r(n);
  if (n > content.size()) throw Error(name, 0, "damaged checkpoint (section count)");
  std::vector<Section> s(n);
  for (Section& x : s) {
    uint64_t h = 0;
    r(x.name)(x.bytes)(h);
    if (verify && fnv1a(x.bytes.data(), x.bytes.size(), fnv1a(x.name.data(), x.name.size())) != h)
      throw Error(name, 0, "damaged checkpoint: section '" + x.name + "' does not match its checksum");
  }
  r.expect_end();
  return s;
}

const std::string& section(const std::vector<Section>& s, const std::string& want, const std::string& name) {
  for (const Section& x : s)
    if (x.name == want) return x.bytes;
  throw Error(name, 0, "damaged checkpoint: no section '" + want + "'");
}

}  // namespace

uint64_t run_fingerprint(const Scene& scene, const std::vector<const meshes::SurfaceMesh*>& references) {
  const std::string text = physics_text(scene);
  uint64_t h = fnv1a(text.data(), text.size());
  for (const meshes::SurfaceMesh* m : references) {
    h = fnv1a(reinterpret_cast<const char*>(m->x.data()), sizeof(double) * static_cast<std::size_t>(m->x.size()), h);
    for (const auto& e : m->elems) h = fnv1a(reinterpret_cast<const char*>(e.data()), sizeof e, h);
  }
  return h;
}

namespace {
// Writes bytes and carries the file's checksum along (the file is streamed, not assembled).
struct HashingWriter {
  std::ostream& o;
  uint64_t h = fnv1a(kMagic, 8);
  void put(const char* p, std::size_t n) {
    o.write(p, static_cast<std::streamsize>(n));
    h = fnv1a(p, n, h);
  }
  void put(uint64_t v) { put(reinterpret_cast<const char*>(&v), sizeof v); }
  void put(const std::string& x) {
    put(static_cast<uint64_t>(x.size()));
    put(x.data(), x.size());
  }
};
}  // namespace

// The same bytes as ByteWriter would give for (count, then name, bytes, checksum per section), with
// the file's checksum last; the large section (the time stepping's state) is not copied.
void write_checkpoint(const std::string& path, const Checkpoint& c) {
  std::vector<Section> s = sections_of(c);
  s.insert(s.begin() + 2, Section{"time", {}});  // (run, timeseries, time, body.k)
  write_atomic(path, [&](std::ostream& o) {
    o.write(kMagic, 8);
    HashingWriter w{o};
    w.put(static_cast<uint64_t>(s.size()));
    for (const Section& x : s) {
      const std::string& bytes = x.name == "time" ? c.time : x.bytes;
      w.put(x.name);
      w.put(bytes);
      w.put(fnv1a(bytes.data(), bytes.size(), fnv1a(x.name.data(), x.name.size())));
    }
    const uint64_t total = w.h;
    o.write(reinterpret_cast<const char*>(&total), sizeof total);
  });
}

Checkpoint read_checkpoint_bytes(const std::string& bytes, const std::string& name, bool verify) {
  if (bytes.size() < 8 || bytes.compare(0, 7, kMagic, 7) != 0) throw Error(name, 0, "not a capsflow checkpoint");
  if (bytes[7] != kMagic[7])
    throw Error(name, 0, std::string("checkpoint format ") + bytes[7] + " was written by an older capsflow (this one reads format " +
                             kMagic[7] + "): it cannot be resumed; start the run again");
  const std::vector<Section> s = read_sections(bytes, name, verify);
  Checkpoint c;
  uint64_t nbodies = 0;
  ByteReader run(section(s, "run", name), name);
  run(c.scene_text)(c.fingerprint)(c.t)(c.wall)(c.next_output)(c.next_vtk)(nbodies);
  run.expect_end();
  if (c.next_output < 0 || c.next_vtk < 0 || !std::isfinite(c.t) || nbodies > s.size())
    throw Error(name, 0, "corrupt checkpoint (run counters)");
  ByteReader rows(section(s, "timeseries", name), name);
  rows(c.rows);
  rows.expect_end();
  c.time = section(s, "time", name);
  for (uint64_t k = 0; k < nbodies; ++k) {
    ByteReader b(section(s, "body." + std::to_string(k), name), name);
    c.bodies.emplace_back();
    b(c.bodies.back().state)(c.bodies.back().checks);
    b.expect_end();
  }
  return c;
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream i(path, std::ios::binary);
  if (!i) throw Error(path, 0, "cannot open checkpoint (nothing to resume)");
  std::ostringstream ss;
  ss << i.rdbuf();
  if (i.bad()) throw Error(path, 0, "cannot read checkpoint");
  return read_checkpoint_bytes(ss.str(), path);
}

}  // namespace capsflow::coupling
