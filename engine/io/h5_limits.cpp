#include "engine/io/h5_limits.hpp"

#include <unistd.h>

#include <cstdint>
#include <limits>

#include "engine/error.hpp"
#include "kernels/config.hpp"

namespace bpm::h5 {
namespace {

// Deflate's largest expansion on decompression (RFC 1951, a 258-byte match per 2 bits
// at best, ~1032:1); rounded up, so no real gzip-compressed dataset is refused.
constexpr double kMaxDeflateRatio = 1100;

std::string gib(double bytes) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g GiB", bytes / (1024.0 * 1024 * 1024));
  return s;
}

}  // namespace

std::size_t read_memory_bound() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return std::size_t{1} << 32;  // unknown: 4 GiB
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) / 2;
}

std::size_t bounded_rows(const H5::DataSet& ds, const std::string& where, std::size_t value_bytes) {
  const H5::DataSpace space = ds.getSpace();
  if (space.getSimpleExtentNdims() != 1)
    throw Error("dataset " + where + ": is not one-dimensional; give one value per row");
  hsize_t n = 0;
  space.getSimpleExtentDims(&n);
  if (n == 0) return 0;
  if (n > static_cast<hsize_t>(std::numeric_limits<Index>::max()))
    throw Error("dataset " + where + ": declares " + std::to_string(n) + " rows, more than bpm2d's " +
                std::to_string(std::numeric_limits<Index>::max()) + "; give a file written by bpm2d or a smaller one");
  const double bytes = static_cast<double>(n) * static_cast<double>(value_bytes);
  const double file_bytes = static_cast<double>(n) * static_cast<double>(ds.getDataType().getSize());
  const double stored = static_cast<double>(ds.getStorageSize());
  if (file_bytes > stored * kMaxDeflateRatio + 4096)
    throw Error("dataset " + where + ": declares " + std::to_string(n) + " rows (" + gib(file_bytes) +
                ") but the file stores " + std::to_string(static_cast<std::uint64_t>(stored)) +
                " bytes of them; the file is damaged or its rows were never written: give a file written whole");
  if (bytes > static_cast<double>(read_memory_bound()))
    throw Error("dataset " + where + ": declares " + std::to_string(n) + " rows (" + gib(bytes) +
                "), more than half of this machine's memory (" + gib(static_cast<double>(read_memory_bound())) +
                "); split the model or use a machine with more memory");
  return static_cast<std::size_t>(n);
}

}  // namespace bpm::h5
