// The OpenVDB side of the .vdb export (engine/io/vdb_export.hpp), built as the module
// libbpm2d_vdb.so that vdb_export.cpp loads when a run asks for it: a point grid "discs"
// (pscale = radius, v = velocity) and a float grid "crack_density" (cracks per voxel).
// OpenVDB is slow to compile, so it lives in this one translation unit only.
#include <openvdb/openvdb.h>
#include <openvdb/points/PointConversion.h>
#include <openvdb/points/PointCount.h>

#include <cstdio>
#include <exception>
#include <vector>

#include "engine/io/vdb_module_abi.hpp"

namespace {

void say(char* error, std::size_t size, const char* what) {
  if (size > 0) std::snprintf(error, size, "%s", what);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int bpm2d_vdb_write(const Bpm2dVdbPoints* p, const char* path,
                                                                      double voxel_size, char* error,
                                                                      std::size_t error_size) {
  try {
    openvdb::initialize();
    std::vector<openvdb::Vec3R> pos;
    std::vector<float> radius;
    std::vector<openvdb::Vec3f> vel;
    for (std::size_t k = 0; k < p->n; ++k) {
      pos.emplace_back(p->x[k], p->y[k], 0.0);
      radius.push_back(static_cast<float>(p->radius[k]));
      vel.emplace_back(static_cast<float>(p->vx[k]), static_cast<float>(p->vy[k]), 0.0f);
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
    for (std::size_t k = 0; k < p->n_cracks; ++k) {
      const openvdb::Coord ijk = transform->worldToIndexCellCentered(openvdb::Vec3d(p->crack_x[k], p->crack_y[k], 0.0));
      acc.setValue(ijk, acc.getValue(ijk) + 1.0f);
    }
    openvdb::io::File file(path);
    openvdb::GridPtrVec grids{points, density};
    file.write(grids);
    file.close();
    return 0;
  } catch (const std::exception& e) {
    say(error, error_size, e.what());
    return 1;
  }
}

extern "C" __attribute__((visibility("default"))) int bpm2d_vdb_read(const char* path, Bpm2dVdbContents* out,
                                                                     char* error, std::size_t error_size) {
  try {
    openvdb::initialize();
    openvdb::io::File file(path);
    file.open();
    auto points = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(file.readGrid("discs"));
    auto density = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("crack_density"));
    file.close();
    *out = Bpm2dVdbContents{};
    out->points = openvdb::points::pointCount(points->tree());
    if (auto leaf = points->tree().cbeginLeaf()) {
      out->has_radius = leaf->attributeSet().find("pscale") != openvdb::points::AttributeSet::INVALID_POS;
      out->has_velocity = leaf->attributeSet().find("v") != openvdb::points::AttributeSet::INVALID_POS;
    }
    for (auto it = density->cbeginValueOn(); it; ++it) {
      out->crack_total += *it;
      ++out->crack_voxels;
    }
    return 0;
  } catch (const std::exception& e) {
    say(error, error_size, e.what());
    return 1;
  }
}
