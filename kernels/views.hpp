// Every view a kernel reads: the bodies' (particle_views.hpp) and the contacts', whose
// history the registered laws declare (contact_view.hpp). No kernel includes a pass to
// get a view.
#pragma once
#include "contact_view.hpp"
#include "particle_views.hpp"
