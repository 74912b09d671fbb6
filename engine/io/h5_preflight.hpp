// HDF5 inputs read first in a child process (issue #38). HDF5 1.10 itself has memory-
// safety bugs on damaged files (the fuzz targets found a NULL read in H5Dread and a use
// after free in H5Aopen_by_idx on files of a few kilobytes): no check of bpm2d's can run
// before the library parses the file, so the file is parsed once in a forked child,
// which reads it exactly as the real read will (HDF5 is deterministic); the process reads
// it only after the child succeeded. A child that crashes, hangs (60 s) or throws
// becomes a bpm::Error naming the file, exit 2.
#pragma once
#include <functional>
#include <string>

namespace bpm::h5 {

// Runs read() in a child and returns when it returned; throws bpm::Error with the child's
// own error message, or "FIELD = PATH: the HDF5 library crashed reading it ..." when the
// child was killed. `field` names the input ("packing_file", "checkpoint file").
void preflight(const std::string& field, const std::string& path, const std::function<void()>& read);

}  // namespace bpm::h5
