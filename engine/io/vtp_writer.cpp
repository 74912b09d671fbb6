#include "vtp_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/error.hpp"
#include "engine/io/output_file.hpp"

namespace bpm {
namespace {

// Each VTP/PVD file goes through AtomicTextFile (engine/io/output_file.hpp).
AtomicTextFile open_tmp(const std::string& path) {
  AtomicTextFile file(path);
  file.stream().precision(10);
  return file;
}

}  // namespace

void VtpSeries::write_frame(const Simulation& sim) {
  char discs[64], cracks[64];
  std::snprintf(discs, sizeof discs, "discs_%06zu.vtp", entries_.size());
  std::snprintf(cracks, sizeof cracks, "cracks_%06zu.vtp", entries_.size());
  auto col = [&](const char* name) { return sim.column<Real>(Store::kParticles, name); };
  struct {
    std::span<const Real> x, y, radius, vx, vy;
    std::span<const std::int64_t> id;
  } p{col("x"), col("y"), col("radius"), col("vx"), col("vy"), sim.ids()};
  const Index n = sim.n_particles();
  {
    const std::string path = folder_ + "/" + discs;
    AtomicTextFile file = open_tmp(path);
    std::ofstream& out = file.stream();
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << " <PolyData>\n  <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << "   <Points>\n    <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (Index k = 0; k < n; ++k) out << p.x[k] << ' ' << p.y[k] << " 0\n";
    out << "    </DataArray>\n   </Points>\n   <PointData Scalars=\"radius\">\n"
        << "    <DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (Index k = 0; k < n; ++k) out << p.radius[k] << '\n';
    out << "    </DataArray>\n    <DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (Index k = 0; k < n; ++k) out << p.vx[k] << ' ' << p.vy[k] << " 0\n";
    out << "    </DataArray>\n    <DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
    for (Index k = 0; k < n; ++k) out << p.id[k] << '\n';
    out << "    </DataArray>\n   </PointData>\n   <Verts>\n"
        << "    <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (Index k = 0; k < n; ++k) out << k << '\n';
    out << "    </DataArray>\n    <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (Index k = 0; k < n; ++k) out << k + 1 << '\n';
    out << "    </DataArray>\n   </Verts>\n  </Piece>\n </PolyData>\n</VTKFile>\n";
    file.commit();
  }
  {
    const auto& cr = sim.cracks();
    const std::size_t m = cr.size();
    const std::string path = folder_ + "/" + cracks;
    AtomicTextFile file = open_tmp(path);
    std::ofstream& out = file.stream();
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << " <PolyData>\n  <Piece NumberOfPoints=\"" << 2 * m << "\" NumberOfVerts=\"0\" NumberOfLines=\""
        << m << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << "   <Points>\n    <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Crack& c : cr) {
      const double hx = 0.5 * c.length * std::cos(c.angle), hy = 0.5 * c.length * std::sin(c.angle);
      out << c.x - hx << ' ' << c.y - hy << " 0\n" << c.x + hx << ' ' << c.y + hy << " 0\n";
    }
    out << "    </DataArray>\n   </Points>\n   <CellData Scalars=\"type\">\n"
        << "    <DataArray type=\"Int32\" Name=\"type\" format=\"ascii\">\n";
    for (const Crack& c : cr) out << c.type << '\n';
    out << "    </DataArray>\n   </CellData>\n   <Lines>\n"
        << "    <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < m; ++k) out << 2 * k << ' ' << 2 * k + 1 << '\n';
    out << "    </DataArray>\n    <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < m; ++k) out << 2 * (k + 1) << '\n';
    out << "    </DataArray>\n   </Lines>\n  </Piece>\n </PolyData>\n</VTKFile>\n";
    file.commit();
  }
  entries_.push_back({sim.time(), discs, cracks});
}

void VtpSeries::finish() const {
  const std::string path = folder_ + "/series.pvd";
  AtomicTextFile file = open_tmp(path);
  std::ofstream& out = file.stream();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n <Collection>\n";
  for (const Entry& e : entries_) {
    out << "  <DataSet timestep=\"" << e.time << "\" part=\"0\" file=\"" << e.discs << "\"/>\n";
    out << "  <DataSet timestep=\"" << e.time << "\" part=\"1\" file=\"" << e.cracks << "\"/>\n";
  }
  out << " </Collection>\n</VTKFile>\n";
  file.commit();
}

}  // namespace bpm
