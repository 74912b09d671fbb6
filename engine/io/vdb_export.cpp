#include "vdb_export.hpp"

#include <openvdb/openvdb.h>
#include <openvdb/points/PointConversion.h>
#include <openvdb/points/PointCount.h>

#include <filesystem>
#include <vector>

#include "engine/error.hpp"
#include "engine/io/output_file.hpp"

namespace bpm {

bool vdb_available() { return true; }

void write_vdb(const Simulation& sim, const std::string& path, double voxel_size) {
  if (!(voxel_size > 0)) fail_value("vdb voxel_size", voxel_size, "must be positive", "give metres");
  openvdb::initialize();
  auto col = [&](const char* name) { return sim.column<Real>(Store::kParticles, name); };
  const auto x = col("x"), y = col("y"), r = col("radius"), vx = col("vx"), vy = col("vy");
  std::vector<openvdb::Vec3R> pos;
  std::vector<float> radius;
  std::vector<openvdb::Vec3f> vel;
  for (std::size_t k = 0; k < x.size(); ++k) {
    pos.emplace_back(x[k], y[k], 0.0);
    radius.push_back(static_cast<float>(r[k]));
    vel.emplace_back(static_cast<float>(vx[k]), static_cast<float>(vy[k]), 0.0f);
  }
  using namespace openvdb::points;
  const PointAttributeVector<openvdb::Vec3R> pos_wrap(pos);
  auto transform = openvdb::math::Transform::createLinearTransform(voxel_size);
  auto index = openvdb::tools::createPointIndexGrid<openvdb::tools::PointIndexGrid>(pos_wrap, *transform);
  auto points = createPointDataGrid<NullCodec, PointDataGrid>(*index, pos_wrap, *transform);
  appendAttribute<float>(points->tree(), "pscale");
  populateAttribute<PointDataTree, openvdb::tools::PointIndexTree, PointAttributeVector<float>>(
      points->tree(), index->tree(), "pscale", PointAttributeVector<float>(radius));
  appendAttribute<openvdb::Vec3f>(points->tree(), "v");
  populateAttribute<PointDataTree, openvdb::tools::PointIndexTree, PointAttributeVector<openvdb::Vec3f>>(
      points->tree(), index->tree(), "v", PointAttributeVector<openvdb::Vec3f>(vel));
  points->setName("discs");
  auto density = openvdb::FloatGrid::create(0.0f);
  density->setTransform(transform->copy());
  density->setName("crack_density");
  auto acc = density->getAccessor();
  for (const Crack& c : sim.cracks()) {
    const openvdb::Coord ijk = transform->worldToIndexCellCentered(openvdb::Vec3d(c.x, c.y, 0.0));
    acc.setValue(ijk, acc.getValue(ijk) + 1.0f);
  }
  const std::string tmp = path + ".tmp";
  try {
    openvdb::io::File file(tmp);
    openvdb::GridPtrVec grids{points, density};
    file.write(grids);
    file.close();
  } catch (const openvdb::Exception& e) {
    throw WriteFailure(tmp, e.what());
  }
  commit_temporary(path);
}

VdbContents read_vdb(const std::string& path) {
  openvdb::initialize();
  VdbContents out;
  openvdb::io::File file(path);
  file.open();
  auto points = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(file.readGrid("discs"));
  auto density = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("crack_density"));
  file.close();
  out.points = openvdb::points::pointCount(points->tree());
  if (auto leaf = points->tree().cbeginLeaf()) {
    out.has_radius = leaf->attributeSet().find("pscale") != openvdb::points::AttributeSet::INVALID_POS;
    out.has_velocity = leaf->attributeSet().find("v") != openvdb::points::AttributeSet::INVALID_POS;
  }
  for (auto it = density->cbeginValueOn(); it; ++it) {
    out.crack_total += *it;
    ++out.crack_voxels;
  }
  return out;
}

}  // namespace bpm
