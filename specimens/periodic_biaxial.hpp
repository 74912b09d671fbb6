// The biaxial test in a periodic cell (issue #14 item 2; docs/physics.md "Periodic
// cell", "Biaxial test"): no platens and no side walls, so nothing but the material sets
// the response. The cell's x axis is servo-controlled to the confining stress, its y axis
// shortened at the strain rate two platens at platen_velocity would give the specimen.
#pragma once
#include "biaxial_test.hpp"

namespace bpm {

// 1. Consolidation (confining_stress > 0): both axes servo to the confining stress until
//    both are within servo_tolerance for five samples in a row.
// 2. Loading: d(ln ly)/dt = -2 v / h0 (v the loading control's platen velocity, h0 the
//    cell's height at the start of loading), x held at the confining stress with its
//    largest rate 2 servo_max_speed / w0. sigma_1 = sigma_yy, sigma_3 = sigma_xx (the
//    Love-Weber stress of the cell, compression positive), q = sigma_1 - sigma_3; axial
//    strain (h0 - ly) / h0, lateral (lx - w0) / w0, volumetric lx ly / (w0 h0) - 1. E and
//    nu secant over the stated part of the pre-peak q curve; stops as the UCS does, on q.
// The history and summary are the walled biaxial test's, less the wall forces, with the
// cell's shear stress sigma_xy and the axial strain rate; summary "periodic" = 1.
LabResult run_periodic_biaxial(Simulation& sim, const BiaxialTestSpec& spec, const SampleObserver& observe = {});

}  // namespace bpm
