#include "vtp_writer.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/io/output_file.hpp"

namespace bpm {
namespace {

static_assert(std::endian::native == std::endian::little, "the appended VTP block is written little-endian");

// One DataArray: its XML attributes and its values, kept as bytes for the binary form
// and printed for the ASCII one.
struct VtkArray {
  std::string section;  // "Points", "PointData", "CellData", "Verts", "Lines"
  std::string name, type;
  int components = 1;
  std::vector<unsigned char> bytes;
  std::string ascii;
};

template <class T>
VtkArray make_array(std::string section, std::string name, const char* type, int components,
                    const std::vector<T>& values) {
  VtkArray a{std::move(section), std::move(name), type, components, {}, {}};
  a.bytes.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
  std::ostringstream os;
  os.precision(std::is_same_v<T, float> ? 9 : 17);
  for (std::size_t k = 0; k < values.size(); ++k) os << values[k] << ((k + 1) % components ? ' ' : '\n');
  a.ascii = os.str();
  return a;
}

// A PolyData piece: points, vertices or lines, and its arrays, written whole.
void write_piece(const std::string& path, VtpFormat format, std::int64_t points, std::int64_t verts,
                 std::int64_t lines, const std::vector<VtkArray>& arrays) {
  AtomicTextFile file(path);
  std::ofstream& out = file.stream();
  const bool binary = format == VtpFormat::kBinary;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\""
      << (binary ? " header_type=\"UInt64\"" : "") << ">\n <PolyData>\n  <Piece NumberOfPoints=\"" << points
      << "\" NumberOfVerts=\"" << verts << "\" NumberOfLines=\"" << lines
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  std::uint64_t offset = 0;
  for (const char* section : {"Points", "PointData", "CellData", "Verts", "Lines"}) {
    bool open = false;
    for (const VtkArray& a : arrays) {
      if (a.section != section) continue;
      if (!open) out << "   <" << section << ">\n";
      open = true;
      out << "    <DataArray type=\"" << a.type << "\" Name=\"" << a.name << "\" NumberOfComponents=\""
          << a.components << "\" format=\"" << (binary ? "appended" : "ascii") << "\"";
      if (binary) {
        out << " offset=\"" << offset << "\"/>\n";
        offset += sizeof(std::uint64_t) + a.bytes.size();
      } else {
        out << ">\n" << a.ascii << "    </DataArray>\n";
      }
    }
    if (open) out << "   </" << section << ">\n";
  }
  out << "  </Piece>\n </PolyData>\n";
  if (binary) {
    out << " <AppendedData encoding=\"raw\">\n  _";
    for (const VtkArray& a : arrays) {
      const std::uint64_t n = a.bytes.size();
      out.write(reinterpret_cast<const char*>(&n), sizeof n);
      out.write(reinterpret_cast<const char*>(a.bytes.data()), static_cast<std::streamsize>(n));
    }
    out << "\n </AppendedData>\n";
  }
  out << "</VTKFile>\n";
  file.commit();
}

}  // namespace

void VtpSeries::write_frame(const Simulation& sim) {
  char discs[64], cracks[64];
  std::snprintf(discs, sizeof discs, "discs_%06zu.vtp", entries_.size());
  std::snprintf(cracks, sizeof cracks, "cracks_%06zu.vtp", entries_.size());
  auto col = [&](const char* name) { return sim.column<Real>(Store::kParticles, name); };
  auto col32 = [&](const char* name) { return sim.column<Real32>(Store::kParticles, name); };
  const auto x = col("x"), y = col("y"), radius = col("radius"), vx = col("vx"), vy = col("vy");
  const auto fx = col32("fx"), fy = col32("fy");
  const auto id = sim.ids();
  const std::size_t n = static_cast<std::size_t>(sim.n_particles());
  {
    std::vector<double> p(3 * n), v(3 * n), r(n);
    std::vector<float> f(3 * n);
    std::vector<std::int64_t> ids(id.begin(), id.end()), conn(n), offsets(n);
    for (std::size_t k = 0; k < n; ++k) {
      p[3 * k] = x[k], p[3 * k + 1] = y[k], p[3 * k + 2] = 0;
      v[3 * k] = vx[k], v[3 * k + 1] = vy[k], v[3 * k + 2] = 0;
      f[3 * k] = fx[k], f[3 * k + 1] = fy[k], f[3 * k + 2] = 0;
      r[k] = radius[k];
      conn[k] = static_cast<std::int64_t>(k);
      offsets[k] = static_cast<std::int64_t>(k + 1);
    }
    write_piece(folder_ + "/" + discs, format_, n, n, 0,
                {make_array("Points", "position", "Float64", 3, p), make_array("PointData", "radius", "Float64", 1, r),
                 make_array("PointData", "velocity", "Float64", 3, v), make_array("PointData", "force", "Float32", 3, f),
                 make_array("PointData", "id", "Int64", 1, ids), make_array("Verts", "connectivity", "Int64", 1, conn),
                 make_array("Verts", "offsets", "Int64", 1, offsets)});
  }
  {
    const auto& cr = sim.cracks();
    const std::size_t m = cr.size();
    std::vector<double> p;
    std::vector<std::int32_t> type;
    std::vector<std::int64_t> conn, offsets;
    for (std::size_t k = 0; k < m; ++k) {
      const Crack& c = cr[k];
      const double hx = 0.5 * c.length * std::cos(c.angle), hy = 0.5 * c.length * std::sin(c.angle);
      p.insert(p.end(), {c.x - hx, c.y - hy, 0, c.x + hx, c.y + hy, 0});
      type.push_back(c.type);
      conn.insert(conn.end(), {std::int64_t(2 * k), std::int64_t(2 * k + 1)});
      offsets.push_back(std::int64_t(2 * (k + 1)));
    }
    write_piece(folder_ + "/" + cracks, format_, 2 * m, 0, m,
                {make_array("Points", "position", "Float64", 3, p), make_array("CellData", "type", "Int32", 1, type),
                 make_array("Lines", "connectivity", "Int64", 1, conn),
                 make_array("Lines", "offsets", "Int64", 1, offsets)});
  }
  entries_.push_back({sim.time(), discs, cracks});
}

void VtpSeries::finish() const {
  AtomicTextFile file(folder_ + "/series.pvd");
  std::ofstream& out = file.stream();
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n <Collection>\n";
  for (const Entry& e : entries_) {
    out << "  <DataSet timestep=\"" << e.time << "\" part=\"0\" file=\"" << e.discs << "\"/>\n";
    out << "  <DataSet timestep=\"" << e.time << "\" part=\"1\" file=\"" << e.cracks << "\"/>\n";
  }
  out << " </Collection>\n</VTKFile>\n";
  file.commit();
}

}  // namespace bpm
