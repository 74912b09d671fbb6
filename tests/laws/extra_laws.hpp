// The test-only laws' list entries (kernels/law_list.hpp BPM_EXTRA_LAWS): what a new law
// adds to the lists, for the build of tests/laws/ only.
#pragma once
#include "tests/laws/element_bond.hpp"
#include "tests/laws/stiffening_contact.hpp"

#define BPM_EXTRA_CONTACT_MODELS , StiffeningContact
#define BPM_EXTRA_BOND_MODELS , ElementBond
