#include "engine/io/h5_registry.hpp"

#include <cstring>
#include <fstream>

#include "engine/error.hpp"

namespace bpm::h5 {
namespace {

H5::DataType file_type(ColumnType t) {
  switch (t) {
    case ColumnType::kFloat32: return H5::PredType::NATIVE_FLOAT;
    case ColumnType::kFloat64: return H5::PredType::NATIVE_DOUBLE;
    case ColumnType::kInt32: return H5::PredType::NATIVE_INT32;
    case ColumnType::kInt64: return H5::PredType::NATIVE_INT64;
    case ColumnType::kUInt8: return H5::PredType::NATIVE_UINT8;
    case ColumnType::kString: return utf8_string();
  }
  return H5::PredType::NATIVE_DOUBLE;
}


// The strings of a column live in the file's global heap, uncompressed, so together they
// cannot be longer than the file; a damaged heap reference claimed gigabytes, which HDF5
// allocated and cleared before failing (found by the checkpoint fuzzer). HDF5 has no call
// that sums the lengths without reading the strings, so they are read from the dataset's
// raw references: bpm2d writes string columns contiguous, each element a 4-byte length
// and a heap ID (engine/io/h5_columns.hpp write_column).
void check_string_lengths(const H5::DataSet& ds, const std::string& where, hsize_t n) {
  const haddr_t offset = H5Dget_offset(ds.getId());
  const hsize_t stored = ds.getStorageSize();
  if (offset == HADDR_UNDEF || stored != n * 16)
    throw Error("dataset " + where + ": is not a contiguous column of string references as bpm2d writes them; the "
                "file is damaged, give one written whole by bpm2d");
  std::ifstream in(ds.getFileName(), std::ios::binary);
  std::vector<unsigned char> raw(stored);
  in.seekg(static_cast<std::streamoff>(offset));
  if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(stored)))
    throw Error("dataset " + where + ": its data lies past the end of the file; the file is damaged");
  in.seekg(0, std::ios::end);
  const auto file_bytes = static_cast<std::uint64_t>(in.tellg());
  std::uint64_t claimed = 0;
  for (hsize_t k = 0; k < n; ++k) {
    const unsigned char* e = &raw[k * 16];  // little-endian length first
    claimed += std::uint64_t(e[0]) | std::uint64_t(e[1]) << 8 | std::uint64_t(e[2]) << 16 | std::uint64_t(e[3]) << 24;
  }
  if (claimed > file_bytes)
    throw Error("dataset " + where + ": its strings claim " + std::to_string(claimed) + " bytes in a file of " +
                std::to_string(file_bytes) + "; the file is damaged, give one written whole by bpm2d");
}

}  // namespace

std::size_t element_size(ColumnType t) {
  switch (t) {
    case ColumnType::kFloat32: case ColumnType::kInt32: return 4;
    case ColumnType::kFloat64: case ColumnType::kInt64: return 8;
    case ColumnType::kUInt8: return 1;
    case ColumnType::kString: return sizeof(std::string);
  }
  return 8;
}

void throw_length_mismatch(const std::string& what, const std::string& column, std::size_t n, std::size_t rows) {
  throw Error(what + ": column " + column + " has " + std::to_string(n) + " rows where the others have " +
              std::to_string(rows) + "; the file is damaged, give one written whole by bpm2d");
}

void write_column_data(H5::Group& g, const ColumnInfo& info, const ColumnData& data,
                       const std::vector<Index>* rows, bool compress) {
  const std::size_t n = rows ? rows->size() : data.size;
  const hsize_t dims[1] = {n};
  H5::DataSet ds = g.createDataSet(info.name, file_type(info.type), H5::DataSpace(1, dims),
                                   compress ? compressed(1, dims) : H5::DSetCreatPropList());
  describe(ds, info.unit, info.description);
  write_attribute<std::int64_t>(ds, "column_flags", info.flags);
  if (n == 0) return;
  if (info.type == ColumnType::kString) {
    const auto* s = static_cast<const std::string*>(data.data);
    std::vector<const char*> ptrs(n);
    for (std::size_t k = 0; k < n; ++k) ptrs[k] = s[rows ? (*rows)[k] : k].c_str();
    ds.write(ptrs.data(), file_type(info.type));
    return;
  }
  const std::size_t size = element_size(info.type);
  const auto* base = static_cast<const unsigned char*>(data.data);
  if (!rows) {
    ds.write(base, file_type(info.type));
    return;
  }
  std::vector<unsigned char> picked(n * size);
  for (std::size_t k = 0; k < n; ++k) std::memcpy(&picked[k * size], base + (*rows)[k] * size, size);
  ds.write(picked.data(), file_type(info.type));
}

void write_registry_column(H5::Group& g, AnyColumn& c, const std::vector<Index>* rows) {
  write_column_data(g, {c.name(), c.unit(), c.description(), c.type(), c.flags()}, {c.type(), c.data(), c.size()},
                    rows);
}

std::vector<FileColumn> file_columns(const H5::Group& g) {
  std::vector<FileColumn> out;
  for (hsize_t k = 0; k < g.getNumObjs(); ++k) {
    const std::string name = g.getObjnameByIdx(k);
    if (g.childObjType(name) != H5O_TYPE_DATASET) continue;
    H5::DataSet ds = g.openDataSet(name);
    if (!ds.attrExists("column_flags")) continue;  // not a registry column
    FileColumn c{name, read_string_attribute(ds, "units"), read_string_attribute(ds, "description"),
                 static_cast<std::uint32_t>(read_attribute<std::int64_t>(ds, "column_flags")), ColumnType::kFloat64};
    const H5T_class_t cls = ds.getTypeClass();
    const std::size_t size = ds.getDataType().getSize();
    if (cls == H5T_FLOAT) c.type = size == 4 ? ColumnType::kFloat32 : ColumnType::kFloat64;
    else if (cls == H5T_STRING) c.type = ColumnType::kString;
    else if (cls == H5T_INTEGER) c.type = size == 1 ? ColumnType::kUInt8 : size == 4 ? ColumnType::kInt32 : ColumnType::kInt64;
    else continue;
    out.push_back(std::move(c));
  }
  return out;
}

std::size_t read_registry_column(const H5::Group& g, AnyColumn& c) {
  const std::string where = g.getObjName() + "/" + c.name();
  if (!g.nameExists(c.name()))
    throw Error("checkpoint dataset " + where + ": is missing; give a checkpoint written whole by this bpm2d");
  H5::DataSet ds = g.openDataSet(c.name());
  const H5::DataSpace space = ds.getSpace();
  const hsize_t n = bounded_rows(ds, where, element_size(c.type()));
  c.resize(n);
  if (n == 0) return 0;
  if (c.type() == ColumnType::kString) {
    const H5::DataType t = file_type(c.type());
    // The strings live in the file's global heap, uncompressed: together they cannot be
    // longer than the file. A damaged heap entry claimed gigabytes, which HDF5 allocated
    // and cleared before failing (found by the checkpoint fuzzer).
    check_string_lengths(ds, where, n);
    std::vector<char*> ptrs(n, nullptr);
    ds.read(ptrs.data(), t);
    auto* s = static_cast<std::string*>(c.data());
    for (hsize_t k = 0; k < n; ++k) s[k] = ptrs[k] ? ptrs[k] : "";
    H5::DataSet::vlenReclaim(ptrs.data(), t, space);
    return n;
  }
  ds.read(c.data(), file_type(c.type()));
  return n;
}

}  // namespace bpm::h5
