#include "engine/io/run_file.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "engine/error.hpp"
#include "engine/io/frame_geometry.hpp"
#include "engine/io/h5_registry.hpp"
#include "engine/io/output_file.hpp"
#include "kernels/contact_view.hpp"

namespace bpm {

// Frames are written to a scratch file beside the run file and copied into it at
// close(): a run thins its frames as it goes (tools/scene/frame_schedule.hpp), and frames
// unlinked from run.h5 itself would leave their space behind in it (HDF5 does not shrink
// a file), doubling its size.
struct RunFile::Impl {
  H5::H5File file;
  H5::H5File scratch;
  bool scratch_open = false;
};

RunFile::RunFile(const std::string& path, const RunInfo& info)
    : impl_(std::make_unique<Impl>()), path_(path), temp_path_(path + ".tmp") {
  try {
    H5::Exception::dontPrint();
    impl_->file = H5::H5File(temp_path_, H5F_ACC_TRUNC);
    H5::Group root = impl_->file.openGroup("/");
    h5::write_string_attribute(root, "format", "bpm2d-run");
    h5::write_attribute<std::int64_t>(root, "format_version", 3);
    h5::describe(root, "SI", "bpm2d run record: history, frames, bonds and cracks (layout: docs/outputs.md)");
    h5::write_string_attribute(root, "engine_version", info.engine_version);
    h5::write_string_attribute(root, "git_sha", info.git_sha);
    h5::write_attribute<std::uint64_t>(root, "seed", info.seed);
    h5::write_string_attribute(root, "test", info.test);
    H5::Group params = impl_->file.createGroup("/parameters");
    h5::write_string_attribute(params, "scene", info.scene_text);
    h5::describe(params, "", "the scene the run was given, as text (attribute scene)");
    H5::Group history = impl_->file.createGroup("/history");
    h5::describe(history, "", "the test's samples: one extendible series per column, a row per sample");
    H5::Group frames = impl_->file.createGroup("/frames");
    h5::describe(frames, "", "snapshots NNNNNN in order: discs, walls and touching or bonded pairs");
  } catch (const H5::Exception& e) {
    throw WriteFailure(temp_path_, e.getDetailMsg());
  }
}

// A RunFile destroyed without close() (a run ended by an exception) closes its handle
// and leaves the temporary name: a final run.h5 is always a complete one.
RunFile::~RunFile() {
  try {
    if (impl_) {
      impl_->file.close();
      if (impl_->scratch_open) impl_->scratch.close();
    }
  } catch (...) {
  }
  std::remove(scratch_path().c_str());
}

std::string RunFile::scratch_path() const { return temp_path_ + ".frames"; }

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

void RunFile::append_history(const std::vector<SeriesInfo>& series, const std::vector<std::vector<double>>& columns) {
  guarded([&] {
    if (columns.empty()) return;
    H5::Group g = impl_->file.openGroup("/history");
    const std::size_t rows = columns[0].size();
    if (rows <= history_rows_) return;
    for (std::size_t c = 0; c < series.size(); ++c)
      h5::append_series(g, series[c].name, columns[c].data() + history_rows_, rows - history_rows_, series[c].unit,
                        series[c].description, series[c].integer);
    history_rows_ = rows;
  });
}

namespace {

template <class T>
void write_described(H5::Group& g, const std::string& name, const std::vector<T>& v, const char* units,
                     const char* description) {
  h5::write_vector(g, name, v, /*compress=*/true);
  H5::DataSet ds = g.openDataSet(name);
  h5::describe(ds, units, description);
}

template <class T>
void write_rows_described(H5::Group& g, const std::string& name, const std::vector<T>& v, hsize_t cols,
                          const char* units, const char* description) {
  H5::DataSet ds = h5::write_rows(g, name, v, cols);
  h5::describe(ds, units, description);
}

// The walls of a frame: their registry columns (ends, velocity, force) and the 2-node
// segments XDMF draws.
void write_frame_walls(H5::Group& frame, const Simulation& sim) {
  H5::Group g = frame.createGroup("walls");
  h5::describe(g, "", "walls and platens at this frame: ends, velocity and the force of the discs on each");
  for (const ColumnInfo& c : sim.columns(Store::kWalls))
    for (const char* keep : {"name", "x0", "y0", "x1", "y1", "vx", "vy", "force_x", "force_y"})
      if (c.name == keep)
        h5::write_column_data(g, c, sim.column_data(Store::kWalls, c.name), nullptr, c.type != ColumnType::kString);
  const Index w = sim.n_walls();
  std::vector<double> points, force;
  std::vector<std::int64_t> segments;
  for (Index k = 0; k < w; ++k) {
    const WallState s = sim.wall(k);
    points.insert(points.end(), {double(s.init.x0), double(s.init.y0), 0, double(s.init.x1), double(s.init.y1), 0});
    force.insert(force.end(), {double(s.fx), double(s.fy), 0});
    segments.insert(segments.end(), {2 * std::int64_t(k), 2 * std::int64_t(k) + 1});
  }
  write_rows_described(g, "points", points, 3, "m", "wall ends (x, y, 0), two rows per wall: the XDMF geometry");
  write_rows_described(g, "segments", segments, 2, "", "rows of points joined by each wall: the XDMF topology");
  write_rows_described(g, "force", force, 3, "N", "force of the discs on each wall (x, y, 0)");
}

// The pairs that touch or carry a bond (state intact or broken) at this frame, with the
// pair force: what a force-chain or bond-state picture needs.
void write_frame_pairs(H5::Group& frame, const Simulation& sim) {
  H5::Group g = frame.createGroup("contacts");
  h5::describe(g, "", "disc pairs touching or bonded (intact or broken) at this frame, with the force on b");
  const auto ci = sim.column<Index>(Store::kContacts, "i"), cj = sim.column<Index>(Store::kContacts, "j");
  const auto fx = sim.column<Real32>(Store::kContacts, "fx"), fy = sim.column<Real32>(Store::kContacts, "fy");
  const auto state = sim.column<std::int32_t>(Store::kContacts, "bond_state");
  const auto ids = sim.ids();
  std::vector<std::int64_t> a, b;
  std::vector<float> gx, gy;
  std::vector<std::int32_t> st;
  for (std::size_t k = 0; k < ci.size(); ++k) {
    if (state[k] == kBondNone && fx[k] == 0 && fy[k] == 0) continue;
    a.push_back(ids[ci[k]]);
    b.push_back(ids[cj[k]]);
    gx.push_back(fx[k]);
    gy.push_back(fy[k]);
    st.push_back(state[k]);
  }
  write_described(g, "id_a", a, "", "first disc id");
  write_described(g, "id_b", b, "", "second disc id");
  write_described(g, "fx", gx, "N", "force of the pair on disc b, x (contact and bond; on a: the opposite)");
  write_described(g, "fy", gy, "N", "force of the pair on disc b, y");
  write_described(g, "bond_state", st, "", "0 no bond, 1 intact, 2 broken in tension, 3 broken in shear");
}

// The cracks formed up to this frame as 2-node segments (what XDMF draws; the Xdmf3
// readers of ParaView 5.11 read no hyperslab of the final /cracks table, so each frame
// holds its own), only once some formed.
void write_frame_cracks(H5::Group& frame, const Simulation& sim) {
  if (sim.cracks().empty()) return;
  H5::Group g = frame.createGroup("cracks");
  h5::describe(g, "", "the cracks formed up to this frame as line segments (the first n_cracks rows of /cracks)");
  const CrackSegments c = crack_segments(sim.cracks());
  write_rows_described(g, "points", c.points, 3, "m", "crack segment ends (x, y, 0), two rows per crack");
  write_rows_described(g, "segments", c.ends, 2, "", "rows of points joined by each crack: the XDMF topology");
  write_described(g, "type", c.type, "", "0 tensile, 1 shear");
}

}  // namespace

void RunFile::write_frame(const Simulation& sim) {
  guarded([&] {
    char name[32];
    std::snprintf(name, sizeof name, "/frames/%06zu", frames_named_++);
    if (!impl_->scratch_open) {
      impl_->scratch = H5::H5File(scratch_path(), H5F_ACC_TRUNC);
      impl_->scratch.createGroup("/frames");
      impl_->scratch_open = true;
    }
    H5::Group g = impl_->scratch.createGroup(name);
    h5::describe(g, "", "the state at one sample (attributes step, time, n_particles, n_cracks)");
    h5::write_attribute<std::int64_t>(g, "step", sim.step_count());
    h5::write_attribute<double>(g, "time", sim.time());
    h5::write_attribute<std::int64_t>(g, "n_particles", sim.n_particles());
    h5::write_attribute<std::int64_t>(g, "n_cracks", static_cast<std::int64_t>(sim.cracks().size()));
    FrameRecord rec{name, sim.step_count(), sim.time(), sim.n_particles(), {}, sim.n_walls(),
                    static_cast<std::int64_t>(sim.cracks().size())};
    for (const ColumnInfo& c : sim.columns(Store::kParticles)) {
      if (!(c.flags & kColumnFramed)) continue;
      h5::write_column_data(g, c, sim.column_data(Store::kParticles, c.name), nullptr, /*compress=*/true);
      rec.columns.push_back({c.name, c.type});
    }
    auto real = [&](const char* c) { return sim.column<Real>(Store::kParticles, c); };
    auto single = [&](const char* c) { return sim.column<Real32>(Store::kParticles, c); };
    write_rows_described(g, "position", xyz(real("x"), real("y")), 3, "m",
                         "centre (x, y, 0): x and y as a vector, the geometry XDMF readers take");
    write_rows_described(g, "velocity", xyz(real("vx"), real("vy")), 3, "m/s", "velocity (vx, vy, 0) at the last half step");
    write_rows_described(g, "force", xyz(single("fx"), single("fy")), 3, "N", "unbalanced force (fx, fy, 0) of the last step");
    write_described(g, "vertex", iota64(sim.n_particles()), "", "0 .. n-1: one vertex per disc, the polyvertex topology XDMF readers need");
    write_frame_walls(g, sim);
    write_frame_pairs(g, sim);
    write_frame_cracks(g, sim);
    frames_.push_back(std::move(rec));
  });
}

void RunFile::write_bonds_and_cracks(const Simulation& sim) {
  guarded([&] {
    const auto state = sim.column<std::int32_t>(Store::kContacts, "bond_state");
    const auto ci = sim.column<Index>(Store::kContacts, "i"), cj = sim.column<Index>(Store::kContacts, "j");
    const auto ids = sim.ids();
    // Every bonded law's own columns, as the laws declare them (kernels/law_list.hpp).
    ColumnTable<ContactView> bond_columns;
    BondModels::for_each([&](auto model) {
      using States = typename decltype(model)::type::ContactState;
      InheritAll<UniqueTypes<States>>::template declare_all<ContactView>(bond_columns);
    });
    // After an instability the bond forces may be past meaning; the table is written only
    // when every value is finite (the file never holds NaN), else omitted with a note.
    bool finite = true;
    std::vector<Index> bonded;
    for (const ColumnInfo& c : sim.columns(Store::kContacts)) {
      if (!bond_columns.find(c.name) || c.type != column_type_of<Real>()) continue;
      const auto f = sim.column<Real>(Store::kContacts, c.name);
      for (std::size_t k = 0; k < state.size(); ++k)
        if (state[k] != kBondNone) finite = finite && std::isfinite(f[k]);
    }
    for (std::size_t k = 0; k < state.size() && finite; ++k)
      if (state[k] != kBondNone) bonded.push_back(static_cast<Index>(k));
    std::vector<std::int64_t> ida, idb;
    std::set<std::pair<std::int64_t, std::int64_t>> in_store;
    for (Index k : bonded) {
      ida.push_back(ids[ci[k]]);
      idb.push_back(ids[cj[k]]);
      in_store.insert(std::minmax(ids[ci[k]], ids[cj[k]]));
    }
    // A bond broken in tension whose discs then drift apart leaves the contact list at
    // the next neighbour rebuild (issue #38 item 10: such bonds were missing here). Its
    // break is in the crack table, so every bond is listed: those still
    // in the store with their columns, then the separated ones in crack order with the
    // state of their last crack and zeros in the law's columns (a broken bond carries
    // nothing; its strengths are not kept).
    std::vector<std::int32_t> separated_state;
    std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> separated_row;
    if (finite)
      for (const Crack& c : sim.cracks()) {
        const auto key = std::minmax(c.id_a, c.id_b);
        if (in_store.count(key)) continue;
        const std::int32_t st = c.type == 0 ? kBondBrokenTension : kBondBrokenShear;
        if (const auto it = separated_row.find(key); it != separated_row.end()) {
          separated_state[it->second] = st;
          continue;
        }
        separated_row[key] = separated_state.size();
        separated_state.push_back(st);
        ida.push_back(c.id_a);
        idb.push_back(c.id_b);
      }
    const std::size_t n_store = bonded.size(), n_rows = ida.size();
    H5::Group b = impl_->file.createGroup("/bonds");
    h5::describe(b, "", "every bond installed, with its state at the end of the run (1 intact, 2 broken in tension, "
                        "3 in shear); rows with separated = 1 broke and left the contact list, their law columns read 0");
    if (!finite) h5::write_string_attribute(b, "omitted", "bond forces were not finite when the run failed");
    write_described(b, "id_a", ida, "", "first disc id");
    write_described(b, "id_b", idb, "", "second disc id");
    std::vector<std::uint8_t> separated(n_rows, 0);
    std::fill(separated.begin() + static_cast<std::ptrdiff_t>(n_store), separated.end(), 1);
    write_described(b, "separated", separated, "",
                    "1: broke and its discs moved apart, the pair is no longer a contact (law columns 0)");
    for (const ColumnInfo& c : sim.columns(Store::kContacts)) {
      if (!bond_columns.find(c.name)) continue;
      const ColumnData data = sim.column_data(Store::kContacts, c.name);
      const std::size_t size = h5::element_size(c.type);
      std::vector<unsigned char> bytes(n_rows * size, 0);
      for (std::size_t r = 0; r < n_store; ++r)
        std::memcpy(&bytes[r * size], static_cast<const unsigned char*>(data.data) + bonded[r] * size, size);
      if (c.name == "bond_state")
        for (std::size_t r = n_store; r < n_rows; ++r) std::memcpy(&bytes[r * size], &separated_state[r - n_store], size);
      h5::write_column_data(b, c, {c.type, bytes.data(), n_rows});
    }
    bool element_bits = false;
    for (const ColumnInfo& c : sim.columns(Store::kContacts)) element_bits = element_bits || c.name == "fj_element_bits";
    if (element_bits) {  // a flat joint's elements (kernels/flat_joint.hpp)
      const auto bits = sim.column<std::int32_t>(Store::kContacts, "fj_element_bits");
      std::vector<std::int32_t> n(n_rows, 0);
      for (std::size_t r = 0; r < n_store; ++r) n[r] = std::popcount(static_cast<std::uint32_t>(bits[bonded[r]] & 0xff));
      write_described(b, "bonded_elements", n, "", "flat joint: how many of its elements are bonded");
    }
    H5::Group cr = impl_->file.createGroup("/cracks");
    h5::describe(cr, "", "every bond break in order (a crack: the bond's line segment at the break)");
    h5::write_string_attribute(cr, "type_codes", "0 tensile, 1 shear");
    h5::write_struct_table(cr, sim.cracks());
  });
}

void RunFile::drop_frames(const std::vector<std::size_t>& which) {
  guarded([&] {
    std::vector<FrameRecord> rest;
    std::size_t k = 0;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      if (k < which.size() && which[k] == i) {
        // Unlinked from the scratch file, whose size does not matter: it is removed at
        // close(), after the kept frames are copied out.
        impl_->scratch.unlink(frames_[i].group);
        ++k;
      } else {
        rest.push_back(std::move(frames_[i]));
      }
    }
    frames_ = std::move(rest);
  });
}

void RunFile::flush() {
  guarded([&] {
    impl_->file.flush(H5F_SCOPE_GLOBAL);
    if (impl_->scratch_open) impl_->scratch.flush(H5F_SCOPE_GLOBAL);
  });
}

void RunFile::close() {
  if (!impl_) return;
  // The frames kept, copied from the scratch file and numbered 000000 .. n-1 in order,
  // whatever was dropped between them (H5Ocopy copies the compressed chunks as they are).
  guarded([&] {
    // HDF5 1.10's H5Ocopy crashes (SIGSEGV in H5FL_blk_free) when an allocation fails
    // inside it, as under a tight `ulimit -v`: headroom for it is reserved first, so that
    // case is a failed write instead (issue #38 item 4).
    constexpr std::size_t kCopyHeadroom = std::size_t{64} << 20;
    if (void* probe = std::malloc(kCopyHeadroom)) std::free(probe);
    else throw H5::FileIException("RunFile::close", "too little memory left to copy the frames (64 MB)");
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "/frames/%06zu", i);
      if (H5Ocopy(impl_->scratch.getId(), frames_[i].group.c_str(), impl_->file.getId(), name, H5P_DEFAULT,
                  H5P_DEFAULT) < 0)
        throw H5::FileIException("RunFile::close", "copying frame " + frames_[i].group + " failed");
      frames_[i].group = name;
    }
    if (impl_->scratch_open) {
      impl_->scratch.close();
      impl_->scratch_open = false;
    }
  });
  std::remove(scratch_path().c_str());
  guarded([&] { impl_->file.close(); });
  impl_.reset();
  commit_temporary(path_);
}

namespace {

const char* xdmf_number_type(ColumnType t) {
  if (t == ColumnType::kFloat32 || t == ColumnType::kFloat64) return "Float";
  return t == ColumnType::kUInt8 ? "UChar" : "Int";
}

int xdmf_precision(ColumnType t) {
  if (t == ColumnType::kFloat64 || t == ColumnType::kInt64) return 8;
  return t == ColumnType::kUInt8 ? 1 : 4;
}

// Writes the XDMF text; one DataItem per HDF5 dataset (dims "n" or "n 3").
class XdmfText {
 public:
  XdmfText(std::ostream& out, std::string h5) : out_(out), h5_(std::move(h5)) {}
  void item(const std::string& dims, const char* type, int precision, const std::string& dataset,
            const char* indent = "       ") {
    out_ << indent << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\""
         << precision << "\" Format=\"HDF\">" << h5_ << ":" << dataset << "</DataItem>\n";
  }
  std::ostream& out() { return out_; }

 private:
  std::ostream& out_;
  std::string h5_;
};

void xdmf_discs(XdmfText& x, const FrameRecord& f) {
  std::ostream& out = x.out();
  const std::string n = std::to_string(f.n), n3 = n + " 3";
  out << "    <Grid Name=\"discs\" GridType=\"Uniform\">\n     <Time Value=\"" << f.time << "\"/>\n"
      << "     <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << f.n << "\" NodesPerElement=\"1\">\n";
  x.item(n, "Int", 8, f.group + "/vertex");
  out << "     </Topology>\n     <Geometry GeometryType=\"XYZ\">\n";
  x.item(n3, "Float", 8, f.group + "/position");
  out << "     </Geometry>\n";
  for (const char* v : {"velocity", "force"}) {
    out << "     <Attribute Name=\"" << v << "\" AttributeType=\"Vector\" Center=\"Node\">\n";
    x.item(n3, "Float", std::string(v) == "force" ? 4 : 8, f.group + "/" + v);
    out << "     </Attribute>\n";
  }
  for (const FrameColumn& c : f.columns) {
    // x, y, vx, vy, fx, fy are in the vectors above.
    if (c.type == ColumnType::kString) continue;
    if (c.name == "x" || c.name == "y" || c.name == "vx" || c.name == "vy" || c.name == "fx" || c.name == "fy")
      continue;
    out << "     <Attribute Name=\"" << c.name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    x.item(n, xdmf_number_type(c.type), xdmf_precision(c.type), f.group + "/" + c.name);
    out << "     </Attribute>\n";
  }
  out << "    </Grid>\n";
}

// Two-node polylines from a group's points and segments: the walls of a frame (with
// their force) or the cracks formed up to it (with their type).
void xdmf_segments(XdmfText& x, const FrameRecord& f, const char* name, std::int64_t count, const std::string& group,
                   const char* attribute, bool vector) {
  std::ostream& out = x.out();
  const std::string rows = std::to_string(count);
  out << "    <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n     <Time Value=\"" << f.time << "\"/>\n"
      << "     <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << count << "\" NodesPerElement=\"2\">\n";
  x.item(rows + " 2", "Int", 8, group + "/segments");
  out << "     </Topology>\n     <Geometry GeometryType=\"XYZ\">\n";
  x.item(std::to_string(2 * count) + " 3", "Float", 8, group + "/points");
  out << "     </Geometry>\n     <Attribute Name=\"" << attribute << "\" AttributeType=\"" << (vector ? "Vector" : "Scalar")
      << "\" Center=\"Cell\">\n";
  if (vector) x.item(rows + " 3", "Float", 8, group + "/" + attribute);
  else x.item(rows, "Int", 4, group + "/" + attribute);
  out << "     </Attribute>\n    </Grid>\n";
}

}  // namespace

const char* xdmf_block_name(XdmfBlocks b) {
  switch (b) {
    case XdmfBlocks::kDiscs: return "discs";
    case XdmfBlocks::kWalls: return "walls";
    case XdmfBlocks::kCracks: return "cracks";
    case XdmfBlocks::kAll: break;
  }
  return "run";
}

bool xdmf_block_present(const RunFile& file, XdmfBlocks b) {
  for (const FrameRecord& f : file.frames()) {
    if (b == XdmfBlocks::kAll || b == XdmfBlocks::kDiscs) return true;
    if (b == XdmfBlocks::kWalls && f.walls > 0) return true;
    if (b == XdmfBlocks::kCracks && f.cracks > 0) return true;
  }
  return false;
}

void write_xdmf(const std::string& path, const std::string& h5, const RunFile& file, XdmfBlocks blocks) {
  AtomicTextFile text(path);
  {
    std::ostream& out = text.stream();
    out.precision(17);  // times as run.h5 holds them
    XdmfText x(out, h5);
    const bool all = blocks == XdmfBlocks::kAll;
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
        << "  <Grid Name=\"" << xdmf_block_name(blocks) << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const FrameRecord& f : file.frames()) {
      if (all)
        out << "   <Grid Name=\"frame\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
            << "    <Time Value=\"" << f.time << "\"/>\n";
      if (all || blocks == XdmfBlocks::kDiscs) xdmf_discs(x, f);
      if ((all || blocks == XdmfBlocks::kWalls) && f.walls > 0)
        xdmf_segments(x, f, "walls", f.walls, f.group + "/walls", "force", true);
      if ((all || blocks == XdmfBlocks::kCracks) && f.cracks > 0)
        xdmf_segments(x, f, "cracks", f.cracks, f.group + "/cracks", "type", false);
      if (all) out << "   </Grid>\n";
    }
    out << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  text.commit();
}

}  // namespace bpm
