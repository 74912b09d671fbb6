// Measurements on an assembly that builders and lab tests share.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "engine/simulation.hpp"

namespace bpm {

// Touching contacts (or intact bonds) per disc index, walls included.
std::vector<int> contacts_per_disc(const Simulation& sim);
// Intact bonds per disc index.
std::vector<int> intact_bonds_per_disc(const Simulation& sim);

// Average stress tensor of the assembly over `area`:
// sigma_ij = (1/(A t)) sum_c f_i l_j over disc-disc contacts (l: branch vector A->B),
// compression positive.
Eigen::Matrix2d average_stress(const Simulation& sim, double area);

// Stress in a measurement circle (centre cx, cy, radius r): the same sum over the
// disc-disc contacts whose contact point lies inside, over the circle's area;
// compression positive. An estimate of the local continuum stress.
Eigen::Matrix2d circle_stress(const Simulation& sim, double cx, double cy, double r);

// Extent of the discs (centre +- radius).
struct Extent {
  double xmin, xmax, ymin, ymax;
};

// Stress in a rectangle: the same sum over the disc-disc contacts whose contact point
// lies inside, over its area; compression positive. A strain gauge's own stress, read
// where its strain is read (specimens/strain_gauge.hpp).
Eigen::Matrix2d rectangle_stress(const Simulation& sim, const Extent& box);
Extent disc_extent(const Simulation& sim);

// Solid area fraction: sum pi r^2 / area.
double solid_fraction(const Simulation& sim, double area);

}  // namespace bpm
