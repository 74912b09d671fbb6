#include "engine/io/run_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/error.hpp"
#include "engine/io/h5_registry.hpp"
#include "engine/io/output_file.hpp"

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
    h5::write_attribute<std::int64_t>(root, "format_version", 2);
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
    throw WriteFailure(temp_path_, e.getDetailMsg());
  }
}

// A RunFile destroyed without close() (a run ended by an exception) closes its handle
// and leaves the temporary name: a final run.h5 is always a complete one.
RunFile::~RunFile() {
  try {
    if (impl_) impl_->file.close();
  } catch (...) {
  }
}

// HDF5 reports a full disk or an I/O error as an exception of its own: every write
// turns it into WriteFailure naming the temporary file.
template <class Body>
void RunFile::guarded(Body&& body) {
  if (!impl_) return;
  try {
    body();
  } catch (const H5::Exception& e) {
    impl_.reset();
    throw WriteFailure(temp_path_, e.getDetailMsg());
  }
}

void RunFile::append_history(const std::vector<std::string>& names,
                             const std::vector<std::vector<double>>& columns) {
  guarded([&] {
    if (columns.empty()) return;
    H5::Group g = impl_->file.openGroup("/history");
    const std::size_t rows = columns[0].size();
    if (rows <= history_rows_) return;
    for (std::size_t c = 0; c < names.size(); ++c)
      h5::append_series(g, names[c], columns[c].data() + history_rows_, rows - history_rows_);
    history_rows_ = rows;
  });
}

void RunFile::write_frame(const Simulation& sim) {
  guarded([&] {
    char name[32];
    std::snprintf(name, sizeof name, "/frames/%06zu", frames_.size());
    H5::Group g = impl_->file.createGroup(name);
    h5::write_attribute<std::int64_t>(g, "step", sim.step_count());
    h5::write_attribute<double>(g, "time", sim.time());
    FrameRecord rec{name, sim.step_count(), sim.time(), sim.n_particles(), {}};
    for (const ColumnInfo& c : sim.columns(Store::kParticles)) {
      if (!(c.flags & kColumnFramed)) continue;
      h5::write_column_data(g, c, sim.column_data(Store::kParticles, c.name));
      rec.columns.push_back({c.name, c.type});
    }
    frames_.push_back(std::move(rec));
  });
}

void RunFile::write_bonds_and_cracks(const Simulation& sim) {
  guarded([&] {
    const auto state = sim.column<std::int32_t>(Store::kContacts, "bond_state");
    const auto ci = sim.column<Index>(Store::kContacts, "i"), cj = sim.column<Index>(Store::kContacts, "j");
    const auto ids = sim.ids();
    // After an instability the bond forces may be past meaning; the table is written only
    // when every value is finite (the file never holds NaN), else omitted with a note.
    bool finite = true;
    std::vector<Index> bonded;
    for (const char* force : {"bfn", "bfs", "bm"}) {
      const auto f = sim.column<Real>(Store::kContacts, force);
      for (std::size_t k = 0; k < state.size(); ++k)
        if (state[k] != kBondNone) finite = finite && std::isfinite(f[k]);
    }
    for (std::size_t k = 0; k < state.size() && finite; ++k)
      if (state[k] != kBondNone) bonded.push_back(static_cast<Index>(k));
    std::vector<std::int64_t> ida, idb;
    for (Index k : bonded) {
      ida.push_back(ids[ci[k]]);
      idb.push_back(ids[cj[k]]);
    }
    H5::Group b = impl_->file.createGroup("/bonds");
    if (!finite) h5::write_string_attribute(b, "omitted", "bond forces were not finite when the run failed");
    h5::write_vector(b, "id_a", ida);
    h5::write_vector(b, "id_b", idb);
    // The parallel bond's own columns, as its model declares them.
    ColumnTable<ContactView> bond_columns;
    ParallelBond::declare_history(bond_columns);
    for (const ColumnInfo& c : sim.columns(Store::kContacts))
      if (bond_columns.find(c.name)) h5::write_column_data(b, c, sim.column_data(Store::kContacts, c.name), &bonded);
    H5::Group cr = impl_->file.createGroup("/cracks");
    h5::write_string_attribute(cr, "type_codes", "0 tensile, 1 shear");
    h5::write_struct_table(cr, sim.cracks());
  });
}

void RunFile::flush() {
  guarded([&] { impl_->file.flush(H5F_SCOPE_GLOBAL); });
}

void RunFile::close() {
  if (!impl_) return;
  guarded([&] { impl_->file.close(); });
  impl_.reset();
  commit_temporary(path_);
}

void write_xdmf(const std::string& path, const std::string& h5, const std::vector<FrameRecord>& frames) {
  AtomicTextFile file(path);
  {
    std::ofstream& out = file.stream();
    out.precision(17);  // times as run.h5 holds them
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
        << "  <Grid Name=\"discs\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    auto item = [&](const FrameRecord& f, const FrameColumn& c) {
      const char* type = c.type == ColumnType::kFloat32 || c.type == ColumnType::kFloat64 ? "Float"
                         : c.type == ColumnType::kUInt8                                    ? "UChar"
                                                                                           : "Int";
      const int precision = c.type == ColumnType::kFloat64 || c.type == ColumnType::kInt64 ? 8
                            : c.type == ColumnType::kUInt8                                ? 1
                                                                                          : 4;
      out << "     <DataItem Dimensions=\"" << f.n << "\" NumberType=\"" << type << "\" Precision=\"" << precision
          << "\" Format=\"HDF\">" << h5 << ":" << f.group << "/" << c.name << "</DataItem>\n";
    };
    for (const FrameRecord& f : frames) {
      out << "   <Grid Name=\"frame\" GridType=\"Uniform\">\n    <Time Value=\"" << f.time << "\"/>\n"
          << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << f.n << "\"/>\n"
          << "    <Geometry GeometryType=\"X_Y\">\n";
      for (const char* axis : {"x", "y"})
        for (const FrameColumn& c : f.columns)
          if (c.name == axis) item(f, c);
      out << "    </Geometry>\n";
      for (const FrameColumn& c : f.columns) {
        if (c.name == "x" || c.name == "y" || c.type == ColumnType::kString) continue;
        out << "    <Attribute Name=\"" << c.name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
        item(f, c);
        out << "    </Attribute>\n";
      }
      out << "   </Grid>\n";
    }
    out << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  file.commit();
}

}  // namespace bpm
