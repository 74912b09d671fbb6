// HDF5 I/O generated from the column registries (engine/column_table.hpp) and the
// field lists (engine/fields.hpp): a column is a 1-D dataset with its unit and
// description as attributes; a struct is a set of attributes; a list of structs is a
// table of columns. Checkpoints and run.h5 are written through these alone.
#pragma once
#include <H5Cpp.h>

#include <span>
#include <string>
#include <vector>

#include "engine/column_table.hpp"
#include "engine/fields.hpp"
#include "engine/io/h5_columns.hpp"

namespace bpm::h5 {

// Bytes of one value of a column type in memory (a std::string's for strings).
std::size_t element_size(ColumnType t);

[[noreturn]] void throw_length_mismatch(const std::string& what, const std::string& column, std::size_t n,
                                        std::size_t rows);

// Writes rows [0, n) of a column, or the listed rows when `rows` is given.
void write_registry_column(H5::Group& g, AnyColumn& c, const std::vector<Index>* rows = nullptr);
// The same for a column read through the facade (Simulation::columns, column_data).
void write_column_data(H5::Group& g, const ColumnInfo& info, const ColumnData& data,
                       const std::vector<Index>* rows = nullptr, bool compress = false);
// Reads a 1-D dataset into the column (converting numeric types), resizing it; returns
// its length. Throws bpm::Error naming the dataset when it is missing or not 1-D.
std::size_t read_registry_column(const H5::Group& g, AnyColumn& c);

// Every column of a table with `flag` (all when flag is 0), optionally only some rows.
template <class View>
void write_table_columns(H5::Group& g, ColumnTable<View>& t, std::uint32_t flag,
                         const std::vector<Index>* rows = nullptr) {
  for (std::size_t k = 0; k < t.column_count(); ++k)
    if (flag == 0 || (t.column(k).flags() & flag)) write_registry_column(g, t.column(k), rows);
}

// The columns a file holds that the table does not declare (a model's or an embedding
// program's own), as the file describes them; the caller declares them.
struct FileColumn {
  std::string name, unit, description;
  std::uint32_t flags;
  ColumnType type;
};
std::vector<FileColumn> file_columns(const H5::Group& g);

// Reads every column with `flag` back; all must be present and of one length. Columns
// in the file that the table lacks are declared first, so they survive a round trip.
template <class View>
void read_table_columns(const H5::Group& g, ColumnTable<View>& t, std::uint32_t flag, const std::string& what) {
  for (const FileColumn& c : file_columns(g))
    if (!t.find(c.name) && (c.flags & flag))
      declare_of_type(t, ColumnSpec{c.name.c_str(), c.unit.c_str(), c.description.c_str(), c.flags}, c.type);
  std::size_t rows = 0;
  bool first = true;
  for (std::size_t k = 0; k < t.column_count(); ++k) {
    if (!(t.column(k).flags() & flag)) continue;
    if ((t.column(k).flags() & kColumnZeroDefault) && !g.nameExists(t.column(k).name())) {
      t.column(k).resize(0);  // zeros once the table takes its row count below
      continue;
    }
    const std::size_t n = read_registry_column(g, t.column(k));
    if (!first && n != rows) throw_length_mismatch(what, t.column(k).name(), n, rows);
    rows = n;
    first = false;
  }
  t.resize(static_cast<Index>(rows));  // the others: zero rows of the same count
}

// A struct's fields as attributes of obj.
template <class S>
void write_fields(H5::H5Object& obj, const S& s) {
  for_each_field(s, [&](const Field<S>& f, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, std::string>) write_string_attribute(obj, f.name, v);
    else if constexpr (std::is_same_v<T, bool>) write_attribute<std::int64_t>(obj, f.name, v);
    else write_attribute<T>(obj, f.name, v);
  });
}

// Reads the fields present as attributes (absent ones keep their value).
template <class S>
void read_fields(const H5::H5Object& obj, S& s) {
  for_each_field(s, [&](const Field<S>& f, auto& v) {
    using T = std::decay_t<decltype(v)>;
    if (!obj.attrExists(f.name)) return;
    if constexpr (std::is_same_v<T, std::string>) v = read_string_attribute(obj, f.name);
    else if constexpr (std::is_same_v<T, bool>) v = read_attribute<std::int64_t>(obj, f.name) != 0;
    else v = read_attribute<T>(obj, f.name);
  });
}

// A list of structs as one column per field.
template <class S>
void write_struct_table(H5::Group& g, const std::vector<S>& rows) {
  if (rows.empty()) {  // the columns exist, empty
    S probe{};
    for_each_field(probe, [&](const Field<S>& f, const auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, std::string>) return;
      else if constexpr (std::is_same_v<T, bool>) write_vector(g, f.name, std::vector<std::uint8_t>{});
      else write_vector(g, f.name, std::vector<T>{});
      H5::DataSet ds = g.openDataSet(f.name);
      describe(ds, f.unit, f.description);
    });
    return;
  }
  for_each_field(rows[0], [&](const Field<S>& f, const auto& first) {
    using T = std::decay_t<decltype(first)>;
    if constexpr (!std::is_same_v<T, std::string> && !std::is_same_v<T, bool>) {
      std::vector<T> col;
      col.reserve(rows.size());
      for (const S& r : rows)
        std::visit([&](auto m) {
          if constexpr (std::is_same_v<std::decay_t<decltype(r.*m)>, T>) col.push_back(r.*m);
        }, f.member);
      write_vector(g, f.name, col);
      H5::DataSet ds = g.openDataSet(f.name);
      describe(ds, f.unit, f.description);
    }
  });
}

template <class S>
std::vector<S> read_struct_table(const H5::Group& g) {
  std::vector<S> rows;
  S probe{};
  bool sized = false;
  for_each_field(probe, [&](const Field<S>& f, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (!std::is_same_v<T, std::string> && !std::is_same_v<T, bool>) {
      const std::vector<T> col = read_vector<T>(g, f.name);
      if (!sized) {
        rows.resize(col.size());
        sized = true;
      }
      if (col.size() != rows.size()) throw_length_mismatch(g.getObjName(), f.name, col.size(), rows.size());
      for (std::size_t k = 0; k < rows.size(); ++k)
        std::visit([&](auto m) {
          if constexpr (std::is_same_v<std::decay_t<decltype(rows[k].*m)>, T>) rows[k].*m = col[k];
        }, f.member);
    }
  });
  return rows;
}

}  // namespace bpm::h5
