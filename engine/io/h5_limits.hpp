// How many rows an HDF5 file may make bpm2d allocate (issue #38 item 1: a 2 KB packing
// declaring 2^40 rows aborted on bad_alloc; at 2^27 it filled memory for seconds, deaf
// to SIGTERM). A 1-D dataset's extent is checked before anything is allocated for it:
//   - against the row index range (Index, 32 bits);
//   - against what the file stores: a dataset cannot hold more values than its stored
//     bytes encode through deflate, whose best ratio is 1032:1 (RFC 1951: 258 bytes per
//     2-bit code at most); a fill-valued dataset that stores nothing is an empty claim;
//   - against a memory bound: half of this machine's physical memory.
#pragma once
#include <H5Cpp.h>

#include <cstddef>
#include <string>

namespace bpm::h5 {

// Half of physical memory, in bytes (sysconf); the bound on what one read may claim.
std::size_t read_memory_bound();

// The extent of the 1-D dataset `ds` (named `where` in errors) once it passes the three
// checks above for values of `value_bytes` each; throws bpm::Error otherwise.
std::size_t bounded_rows(const H5::DataSet& ds, const std::string& where, std::size_t value_bytes);

}  // namespace bpm::h5
