// Run time against error (issue: accuracy and stability, part 2): one specimen, UCS (or
// Brazilian, or direct shear) tests with the time-step factor, loading velocity, skin,
// density scaling and loading control varied one at a time, each timed and written as a
// JSON line for bench/accuracy_report.py and bench/loading_report.py.
#pragma once
#include <string>

namespace bpm::bench {

struct AccuracyOptions {
  double width = 0.025, height = 0.05;  // m (UCS; the shear box is the study's 75 x 100 mm)
  std::string test = "ucs";             // "ucs", "brazilian" (a disc of diameter `width`) or "shear" (8 MPa)
  double rmin = 0.27e-3;                // m, the specimen's smallest radius (particle size)
  std::string only;                     // comma-separated case names; empty: all
  std::string specimen;                 // checkpoint of the built specimen (made when missing)
  std::string results = "bench/results";
  int threads = 1;
  int seed = 1;  // of the specimen's genesis
  // Long cases (the 54x108 reference: over an hour) save their state here every
  // `save_every_s` seconds of wall time and resume from it when run again, so they can
  // be run over several sittings; the row's wall_s sums the sittings.
  std::string state_dir;
  double save_every_s = 300;
};

int run_accuracy(const AccuracyOptions& opt);

}  // namespace bpm::bench
