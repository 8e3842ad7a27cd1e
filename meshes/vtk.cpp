#include "meshes/vtk.hpp"

#include <cstdint>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <type_traits>

#include "common/atomic_write.hpp"
#include "common/error.hpp"

namespace capsflow::meshes {
namespace {

constexpr std::uint8_t kVtkQuadraticTriangle = 22;

template <class T>
const char* vtk_type();
template <>
const char* vtk_type<double>() {
  return "Float64";
}
template <>
const char* vtk_type<std::int64_t>() {
  return "Int64";
}
template <>
const char* vtk_type<std::uint8_t>() {
  return "UInt8";
}

// One <DataArray> of n tuples of `comps` components.
template <class T>
void data_array(std::ostream& os, const std::string& name, int comps, const std::vector<T>& v,
                VtkEncoding enc) {
  os << "        <DataArray type=\"" << vtk_type<T>() << "\" Name=\"" << name << "\"";
  if (comps > 1) os << " NumberOfComponents=\"" << comps << "\"";
  os << " format=\"" << (enc == VtkEncoding::Ascii ? "ascii" : "binary") << "\">\n";
  if (enc == VtkEncoding::Ascii) {
    os << "         ";
    if constexpr (std::is_floating_point_v<T>) os << std::setprecision(std::numeric_limits<T>::max_digits10);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if constexpr (sizeof(T) == 1)
        os << ' ' << static_cast<int>(v[i]);
      else
        os << ' ' << v[i];
      if (i % 12 == 11 && i + 1 < v.size()) os << "\n         ";
    }
    os << "\n";
  } else {  // header (byte count, UInt64) and data in one base64 stream
    const std::uint64_t nbytes = v.size() * sizeof(T);
    const auto* h = reinterpret_cast<const unsigned char*>(&nbytes);
    const auto* d = reinterpret_cast<const unsigned char*>(v.data());
    std::vector<unsigned char> buf(h, h + sizeof nbytes);
    buf.insert(buf.end(), d, d + nbytes);
    os << "         " << base64_encode(buf.data(), buf.size()) << "\n";
  }
  os << "        </DataArray>\n";
}

void fields(std::ostream& os, const char* tag, const std::vector<VtkField>& fs, VtkEncoding enc) {
  os << "      <" << tag << ">\n";
  for (const auto& f : fs) {
    std::vector<double> v(static_cast<std::size_t>(f.values.size()));
    for (Eigen::Index i = 0, k = 0; i < f.values.rows(); ++i)
      for (Eigen::Index c = 0; c < f.values.cols(); ++c) v[k++] = f.values(i, c);
    data_array(os, f.name, static_cast<int>(f.values.cols()), v, enc);
  }
  os << "      </" << tag << ">\n";
}

void check_fields(const std::string& path, const std::vector<VtkField>& fs, Eigen::Index rows,
                  const char* what) {
  for (const auto& f : fs) {
    if (f.name.empty() || f.name.find_first_of("\"<>&") != std::string::npos)
      throw Error(path, 0, std::string(what) + " field name '" + f.name + "' is empty or has XML characters");
    if (f.values.rows() != rows || (f.values.cols() != 1 && f.values.cols() != 3))
      throw Error(path, 0,
                  std::string(what) + " field '" + f.name + "' is " + std::to_string(f.values.rows()) + "x" +
                      std::to_string(f.values.cols()) + ", expected " + std::to_string(rows) + "x1 or x3");
  }
}

std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      default:
        r += c;
    }
  }
  return r;
}

}  // namespace

std::string base64_encode(const unsigned char* d, std::size_t n) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve(4 * ((n + 2) / 3));
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t b = (std::uint32_t(d[i]) << 16) | (i + 1 < n ? std::uint32_t(d[i + 1]) << 8 : 0u) |
                            (i + 2 < n ? std::uint32_t(d[i + 2]) : 0u);
    out += tbl[(b >> 18) & 63];
    out += tbl[(b >> 12) & 63];
    out += i + 1 < n ? tbl[(b >> 6) & 63] : '=';
    out += i + 2 < n ? tbl[b & 63] : '=';
  }
  return out;
}

void write_vtu(const std::string& path, const SurfaceMesh& m, const VtkData& data, VtkEncoding enc) {
  check_fields(path, data.point_data, m.num_nodes(), "point");
  check_fields(path, data.cell_data, m.num_elements(), "cell");
  std::vector<double> pts(m.x.data(), m.x.data() + m.x.size());  // row-major N x 3
  std::vector<std::int64_t> conn, offsets;
  conn.reserve(6 * m.elems.size());
  for (const auto& el : m.elems) {
    conn.insert(conn.end(), el.begin(), el.end());
    offsets.push_back(static_cast<std::int64_t>(conn.size()));
  }
  const std::vector<std::uint8_t> types(m.elems.size(), kVtkQuadraticTriangle);
  write_atomic(path, [&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n"
       << "<!-- " << xml_escape(m.source) << " -->\n"
       << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt64\">\n"
       << "  <UnstructuredGrid>\n"
       << "    <Piece NumberOfPoints=\"" << m.num_nodes() << "\" NumberOfCells=\"" << m.num_elements()
       << "\">\n";
    fields(os, "PointData", data.point_data, enc);
    fields(os, "CellData", data.cell_data, enc);
    os << "      <Points>\n";
    data_array(os, "Points", 3, pts, enc);
    os << "      </Points>\n      <Cells>\n";
    data_array(os, "connectivity", 1, conn, enc);
    data_array(os, "offsets", 1, offsets, enc);
    data_array(os, "types", 1, types, enc);
    os << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  });
}

PvdCollection::PvdCollection(std::string path, bool keep_existing) : path_(std::move(path)) {
  if (!keep_existing) return;
  std::ifstream in(path_);
  if (!in) return;
  // Our own format: one <DataSet timestep="t" ... file="f"/> per line.
  auto attr = [](const std::string& line, const std::string& key, std::string& val) {
    const auto p = line.find(key + "=\"");
    if (p == std::string::npos) return false;
    const auto b = p + key.size() + 2, e = line.find('"', b);
    if (e == std::string::npos) return false;
    val = line.substr(b, e - b);
    return true;
  };
  std::string line, t, f;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find("<DataSet") == std::string::npos) continue;
    if (!attr(line, "timestep", t) || !attr(line, "file", f))
      throw Error(path_, lineno, "unreadable DataSet entry");
    try {
      entries_.push_back({std::stod(t), f});
    } catch (const std::exception&) {
      throw Error(path_, lineno, "bad timestep '" + t + "'");
    }
  }
}

void PvdCollection::add(double time, const std::string& file) {
  while (!entries_.empty() && entries_.back().time >= time) entries_.pop_back();
  entries_.push_back({time, file});
  write();
}

void PvdCollection::write() const {
  write_atomic(path_, [&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    os << std::setprecision(17);
    for (const auto& e : entries_)
      os << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << xml_escape(e.file)
         << "\"/>\n";
    os << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace capsflow::meshes
