// Small helpers over the HDF5 C++ API: whole columns as 1-D datasets, extendible
// series, and UTF-8 string attributes. The rest of bpm2d never includes H5Cpp.h.
#pragma once
#include <H5Cpp.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/io/h5_limits.hpp"

namespace bpm::h5 {

template <class T>
H5::PredType type_of();
template <> inline H5::PredType type_of<double>() { return H5::PredType::NATIVE_DOUBLE; }
template <> inline H5::PredType type_of<float>() { return H5::PredType::NATIVE_FLOAT; }
template <> inline H5::PredType type_of<std::int64_t>() { return H5::PredType::NATIVE_INT64; }
template <> inline H5::PredType type_of<std::int32_t>() { return H5::PredType::NATIVE_INT32; }
template <> inline H5::PredType type_of<std::uint8_t>() { return H5::PredType::NATIVE_UINT8; }
template <> inline H5::PredType type_of<std::uint64_t>() { return H5::PredType::NATIVE_UINT64; }

// Chunked, shuffled and gzip-compressed layout for a dataset of `rank` dimensions
// (frames of run.h5: issue #17); an empty dataset stays contiguous (HDF5 needs a
// chunk no larger than a fixed extent).
inline H5::DSetCreatPropList compressed(int rank, const hsize_t* dims) {
  H5::DSetCreatPropList prop;
  for (int d = 0; d < rank; ++d)
    if (dims[d] == 0) return prop;
  hsize_t chunk[2] = {dims[0], rank > 1 ? dims[1] : 1};
  const hsize_t row = rank > 1 ? dims[1] : 1;
  chunk[0] = std::min<hsize_t>(dims[0], std::max<hsize_t>(1, 65536 / row));
  prop.setChunk(rank, chunk);
  prop.setShuffle();
  prop.setDeflate(1);
  return prop;
}

template <class T>
void write_column(H5::Group& g, const std::string& name, const T* data, std::size_t n, bool compress = false) {
  const hsize_t dims[1] = {n};
  H5::DataSpace space(1, dims);
  H5::DataSet ds = g.createDataSet(name, type_of<T>(), space, compress ? compressed(1, dims) : H5::DSetCreatPropList());
  if (n > 0) ds.write(data, type_of<T>());
}

// A rows x cols dataset from row-major data (the n x 3 vectors and n x 2 segments XDMF
// readers take), compressed.
template <class T>
H5::DataSet write_rows(H5::Group& g, const std::string& name, const std::vector<T>& data, hsize_t cols) {
  const hsize_t dims[2] = {data.size() / cols, cols};
  H5::DataSet ds = g.createDataSet(name, type_of<T>(), H5::DataSpace(2, dims), compressed(2, dims));
  if (!data.empty()) ds.write(data.data(), type_of<T>());
  return ds;
}

template <class Vec>
void write_vector(H5::Group& g, const std::string& name, const Vec& v, bool compress = false) {
  write_column(g, name, v.data(), v.size(), compress);
}

template <class T>
std::vector<T> read_vector(const H5::Group& g, const std::string& name) {
  H5::DataSet ds = g.openDataSet(name);
  // One dimension and a believable extent, checked before the allocation (h5_limits.hpp).
  const std::string group = g.getObjName();
  const std::size_t n = bounded_rows(ds, (group == "/" ? "" : group) + "/" + name, sizeof(T));
  std::vector<T> out(n);
  if (n > 0) ds.read(out.data(), type_of<T>());
  return out;
}

inline H5::StrType utf8_string() {
  H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  t.setCset(H5T_CSET_UTF8);
  return t;
}

inline void write_string_attribute(H5::H5Object& obj, const std::string& name, const std::string& value) {
  const H5::StrType t = utf8_string();
  H5::Attribute a = obj.createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
  a.write(t, value);
}

template <class T>
void write_attribute(H5::H5Object& obj, const std::string& name, T value) {
  H5::Attribute a = obj.createAttribute(name, type_of<T>(), H5::DataSpace(H5S_SCALAR));
  a.write(type_of<T>(), &value);
}

template <class T>
T read_attribute(const H5::H5Object& obj, const std::string& name) {
  T v{};
  obj.openAttribute(name).read(type_of<T>(), &v);
  return v;
}

inline std::string read_string_attribute(const H5::H5Object& obj, const std::string& name) {
  std::string v;
  H5::Attribute a = obj.openAttribute(name);
  a.read(a.getStrType(), v);
  return v;
}

// The `units` and `description` attributes every object of run.h5 carries.
inline void describe(H5::H5Object& obj, const std::string& units, const std::string& description) {
  write_string_attribute(obj, "units", units);
  write_string_attribute(obj, "description", description);
}

// Appends values to an extendible 1-D dataset, creating it on first use (chunked and
// compressed) with its units and description; `integer` stores the values as int64
// (counts and steps: exact in the doubles they are sampled as).
inline void append_series(H5::Group& g, const std::string& name, const double* data, std::size_t n,
                          const std::string& units, const std::string& description, bool integer) {
  if (n == 0) return;
  H5::DataSet ds;
  hsize_t old = 0;
  const H5::PredType type = integer ? H5::PredType::NATIVE_INT64 : H5::PredType::NATIVE_DOUBLE;
  if (!g.nameExists(name)) {
    const hsize_t dims[1] = {0}, maxdims[1] = {H5S_UNLIMITED}, chunk[1] = {1024};
    H5::DSetCreatPropList prop;
    prop.setChunk(1, chunk);
    prop.setShuffle();
    prop.setDeflate(1);
    ds = g.createDataSet(name, type, H5::DataSpace(1, dims, maxdims), prop);
    describe(ds, units, description);
  } else {
    ds = g.openDataSet(name);
    ds.getSpace().getSimpleExtentDims(&old);
  }
  const hsize_t size[1] = {old + n};
  ds.extend(size);
  H5::DataSpace file = ds.getSpace();
  const hsize_t start[1] = {old}, count[1] = {n};
  file.selectHyperslab(H5S_SELECT_SET, count, start);
  H5::DataSpace mem(1, count);
  if (!integer) {
    ds.write(data, type, mem, file);
    return;
  }
  std::vector<std::int64_t> whole(data, data + n);
  ds.write(whole.data(), type, mem, file);
}

}  // namespace bpm::h5
