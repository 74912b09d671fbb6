#include "run_file.hpp"

#include <cmath>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../error.hpp"
#include "crack_table.hpp"
#include "h5_columns.hpp"

namespace bpm {

struct RunFile::Impl {
  H5::H5File file;
};

RunFile::RunFile(const std::string& path, const RunInfo& info)
    : impl_(std::make_unique<Impl>()), path_(path), temp_path_(path + ".tmp") {
  try {
    H5::Exception::dontPrint();
    impl_->file = H5::H5File(temp_path_, H5F_ACC_TRUNC);
    H5::Group root = impl_->file.openGroup("/");
    h5::write_string_attribute(root, "format", "bpm2d-run");
    h5::write_attribute<std::int64_t>(root, "format_version", 1);
    h5::write_string_attribute(root, "units", "SI");
    h5::write_string_attribute(root, "engine_version", info.engine_version);
    h5::write_string_attribute(root, "git_sha", info.git_sha);
    h5::write_attribute<std::uint64_t>(root, "seed", info.seed);
    h5::write_string_attribute(root, "test", info.test);
    H5::Group params = impl_->file.createGroup("/parameters");
    h5::write_string_attribute(params, "scene", info.scene_text);
    impl_->file.createGroup("/history");
    impl_->file.createGroup("/frames");
  } catch (const H5::Exception& e) {
    throw Error("output file = " + temp_path_ + ": cannot be created (" + e.getDetailMsg() +
                "); check that the output folder is writable");
  }
}

RunFile::~RunFile() {
  try {
    close();
  } catch (...) {
  }
}

void RunFile::append_history(const std::vector<std::string>& names,
                             const std::vector<std::vector<double>>& columns) {
  if (!impl_ || columns.empty()) return;
  H5::Group g = impl_->file.openGroup("/history");
  const std::size_t rows = columns[0].size();
  if (rows <= history_rows_) return;
  for (std::size_t c = 0; c < names.size(); ++c)
    h5::append_series(g, names[c], columns[c].data() + history_rows_, rows - history_rows_);
  history_rows_ = rows;
}

void RunFile::write_frame(const Simulation& sim) {
  if (!impl_) return;
  char name[32];
  std::snprintf(name, sizeof name, "/frames/%06zu", frames_.size());
  H5::Group g = impl_->file.createGroup(name);
  const ParticleStore& p = sim.world().particles;
  h5::write_attribute<std::int64_t>(g, "step", sim.step_count());
  h5::write_attribute<double>(g, "time", sim.time());
  h5::write_vector(g, "id", p.id_);
  h5::write_vector(g, "x", p.x_);
  h5::write_vector(g, "y", p.y_);
  h5::write_vector(g, "radius", p.radius_);
  h5::write_vector(g, "vx", p.vx_);
  h5::write_vector(g, "vy", p.vy_);
  h5::write_vector(g, "omega", p.omega_);
  h5::write_vector(g, "theta", p.theta_);
  h5::write_vector(g, "fx", p.fx_);
  h5::write_vector(g, "fy", p.fy_);
  frames_.push_back({name, sim.step_count(), sim.time(), p.size()});
}

void RunFile::write_bonds_and_cracks(const Simulation& sim) {
  if (!impl_) return;
  const World& w = sim.world();
  const ContactStore& c = w.contacts;
  std::vector<std::int64_t> ida, idb;
  std::vector<std::uint8_t> state;
  std::vector<double> sc, tc, fn, fs, m;
  // After an instability the bond forces may be past meaning; the table is written only
  // when every value is finite (the file never holds NaN), else omitted with a note.
  bool finite = true;
  for (Index k = 0; k < c.size(); ++k)
    if (c.bond_state_[k] != 0 && !(std::isfinite(c.bfn_[k]) && std::isfinite(c.bfs_[k]) && std::isfinite(c.bm_[k])))
      finite = false;
  for (Index k = 0; k < c.size() && finite; ++k) {
    if (c.bond_state_[k] == 0) continue;
    ida.push_back(w.particles.id(c.i_[k]));
    idb.push_back(w.particles.id(c.j_[k]));
    state.push_back(c.bond_state_[k]);
    sc.push_back(c.sigma_c_[k]);
    tc.push_back(c.tau_c_[k]);
    fn.push_back(c.bfn_[k]);
    fs.push_back(c.bfs_[k]);
    m.push_back(c.bm_[k]);
  }
  H5::Group b = impl_->file.createGroup("/bonds");
  h5::write_string_attribute(b, "state_codes", "1 intact, 2 broken in tension, 3 broken in shear");
  if (!finite) h5::write_string_attribute(b, "omitted", "bond forces were not finite when the run failed");
  h5::write_vector(b, "id_a", ida);
  h5::write_vector(b, "id_b", idb);
  h5::write_vector(b, "state", state);
  h5::write_vector(b, "sigma_c", sc);
  h5::write_vector(b, "tau_c", tc);
  h5::write_vector(b, "force_normal", fn);
  h5::write_vector(b, "force_shear", fs);
  h5::write_vector(b, "moment", m);
  H5::Group cr = impl_->file.createGroup("/cracks");
  h5::write_string_attribute(cr, "type_codes", "0 tensile, 1 shear");
  h5::write_crack_table(cr, sim.cracks());
}

void RunFile::flush() {
  if (impl_) impl_->file.flush(H5F_SCOPE_GLOBAL);
}

void RunFile::close() {
  if (!impl_) return;
  impl_->file.close();
  impl_.reset();
  std::filesystem::rename(temp_path_, path_);
}

void write_xdmf(const std::string& path, const std::string& h5, const std::vector<FrameRecord>& frames) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw Error("output file = " + tmp + ": cannot be created; check the folder");
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
        << "  <Grid Name=\"discs\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    auto item = [&](const FrameRecord& f, const char* name, const char* type) {
      const int precision = std::string(type) == "Int" ? 8 : static_cast<int>(sizeof(Real));
      out << "     <DataItem Dimensions=\"" << f.n << "\" NumberType=\"" << type
          << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << h5 << ":" << f.group << "/" << name
          << "</DataItem>\n";
    };
    for (const FrameRecord& f : frames) {
      out << "   <Grid Name=\"frame\" GridType=\"Uniform\">\n    <Time Value=\"" << f.time << "\"/>\n"
          << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << f.n << "\"/>\n"
          << "    <Geometry GeometryType=\"X_Y\">\n";
      item(f, "x", "Float");
      item(f, "y", "Float");
      out << "    </Geometry>\n";
      for (const char* a : {"radius", "vx", "vy", "omega", "fx", "fy"}) {
        out << "    <Attribute Name=\"" << a << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
        item(f, a, "Float");
        out << "    </Attribute>\n";
      }
      out << "    <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      item(f, "id", "Int");
      out << "    </Attribute>\n   </Grid>\n";
    }
    out << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace bpm
