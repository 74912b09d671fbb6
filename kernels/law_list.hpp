// Every law bpm2d has, in one place (docs/physics.md "Contact models", "Parallel bond",
// "Flat joint").
// These two lists drive the material's parameters and scene keys, the stores' history
// columns (kernels/contact_view.hpp), the step loop's instantiations, the C API's and
// the CLI's name lists, the scene-format table of keys (bpm2d info --keys), calibration's
// parameter roles, the CUDA compile check and the table-driven test over every law.
// A new law is its header in kernels/ and an entry here.
//
// BPM_EXTRA_LAWS (a header path, set by a build of the tests only) appends test-only
// laws: that header defines BPM_EXTRA_CONTACT_MODELS and BPM_EXTRA_BOND_MODELS, each
// empty or a comma-led list (", TestContact").
#pragma once
#include "flat_joint.hpp"
#include "hertz_contact.hpp"
#include "linear_contact.hpp"
#include "model_list.hpp"
#include "no_contact.hpp"
#include "parallel_bond.hpp"

#ifdef BPM_EXTRA_LAWS
#include BPM_EXTRA_LAWS
#endif
#ifndef BPM_EXTRA_CONTACT_MODELS
#define BPM_EXTRA_CONTACT_MODELS
#endif
#ifndef BPM_EXTRA_BOND_MODELS
#define BPM_EXTRA_BOND_MODELS
#endif

namespace bpm {

// The contact laws a material may choose (contact_model = "...").
using ContactModels = ModelList<LinearContact, HertzContact, NoContact BPM_EXTRA_CONTACT_MODELS>;
// The bonded laws a material may choose (bond_model = "..."); genesis installs it.
using BondModels = ModelList<ParallelBond, FlatJoint BPM_EXTRA_BOND_MODELS>;

}  // namespace bpm
