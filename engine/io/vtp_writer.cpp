#include "vtp_writer.hpp"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "engine/io/frame_geometry.hpp"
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

// VTK's name of the values' type, so an array's type attribute cannot disagree with its
// bytes (a float build writes its Real columns as Float32).
template <class T>
constexpr const char* vtk_type() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  else if constexpr (std::is_same_v<T, float>) return "Float32";
  else if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  else {
    static_assert(std::is_same_v<T, std::int32_t>, "a VTK array of doubles, floats, int64 or int32");
    return "Int32";
  }
}

template <class T>
VtkArray make_array(std::string section, std::string name, int components, const std::vector<T>& values) {
  VtkArray a{std::move(section), std::move(name), vtk_type<T>(), components, {}, {}};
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
  std::snprintf(discs, sizeof discs, "discs_%06zu.vtp", named_);
  std::snprintf(cracks, sizeof cracks, "cracks_%06zu.vtp", named_);
  ++named_;
  auto col = [&](const char* name) { return sim.column<Real>(Store::kParticles, name); };
  auto col32 = [&](const char* name) { return sim.column<Real32>(Store::kParticles, name); };
  const std::size_t n = static_cast<std::size_t>(sim.n_particles());
  {
    const auto radius = col("radius");
    const auto id = sim.ids();
    std::vector<std::int64_t> offsets = iota64(n);
    for (std::int64_t& o : offsets) ++o;
    write_piece(folder_ + "/" + discs, format_, n, n, 0,
                {make_array("Points", "position", 3, xyz(col("x"), col("y"))),
                 make_array("PointData", "radius", 1, std::vector<Real>(radius.begin(), radius.end())),
                 make_array("PointData", "velocity", 3, xyz(col("vx"), col("vy"))),
                 make_array("PointData", "force", 3, xyz(col32("fx"), col32("fy"))),
                 make_array("PointData", "id", 1, std::vector<std::int64_t>(id.begin(), id.end())),
                 make_array("Verts", "connectivity", 1, iota64(n)),
                 make_array("Verts", "offsets", 1, offsets)});
  }
  {
    const CrackSegments c = crack_segments(sim.cracks());
    const std::size_t m = c.type.size();
    std::vector<std::int64_t> offsets;
    for (std::size_t k = 0; k < m; ++k) offsets.push_back(std::int64_t(2 * (k + 1)));
    write_piece(folder_ + "/" + cracks, format_, 2 * m, 0, m,
                {make_array("Points", "position", 3, c.points),
                 make_array("CellData", "type", 1, c.type),
                 make_array("Lines", "connectivity", 1, c.ends),
                 make_array("Lines", "offsets", 1, offsets)});
  }
  entries_.push_back({sim.time(), discs, cracks});
}

void VtpSeries::drop(const std::vector<std::size_t>& which) {
  std::vector<Entry> rest;
  std::size_t k = 0;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (k < which.size() && which[k] == i) {
      std::remove((folder_ + "/" + entries_[i].discs).c_str());
      std::remove((folder_ + "/" + entries_[i].cracks).c_str());
      ++k;
    } else {
      rest.push_back(entries_[i]);
    }
  }
  entries_ = std::move(rest);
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
