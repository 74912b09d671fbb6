// The column registry of a store (architecture.md "engine/"): each store declares
// its columns once (name, type, unit, flags: kernels/column_spec.hpp), and resize,
// the kernels' view, permutation, history carry-over, checkpoints and frames are
// generated from that one list. A model or an embedding program may declare more
// columns later (per-contact history of its own); they travel the same way.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/aligned_vector.hpp"
#include "engine/column_types.hpp"
#include "kernels/column_spec.hpp"
#include "kernels/config.hpp"

namespace bpm {



// One column, its type erased: what every generated operation needs.
class AnyColumn {
 public:
  AnyColumn(const ColumnSpec& spec);
  virtual ~AnyColumn() = default;
  const std::string& name() const { return name_; }
  const std::string& unit() const { return unit_; }
  const std::string& description() const { return description_; }
  std::uint32_t flags() const { return flags_; }
  bool has(ColumnFlag f) const { return (flags_ & f) != 0; }

  virtual ColumnType type() const = 0;
  virtual std::unique_ptr<AnyColumn> clone() const = 0;
  virtual std::size_t size() const = 0;
  virtual std::size_t capacity_bytes() const = 0;
  virtual void resize(std::size_t n) = 0;
  virtual void* data() = 0;
  // Row k takes src's row from[k], or the zero value where from[k] < 0; src may be this
  // column (a permutation) or the same-named column of another store (a carry-over).
  virtual void gather(const AnyColumn& src, std::span<const Index> from) = 0;
  virtual void fill_zero() = 0;
  // Negates the rows where flip[k] is set (numeric columns only).
  virtual void negate_where(std::span<const std::uint8_t> flip) = 0;

 private:
  std::string name_, unit_, description_;
  std::uint32_t flags_;
};

template <class T>
class TypedColumn final : public AnyColumn {
 public:
  using AnyColumn::AnyColumn;
  Column<T> values;

  ColumnType type() const override { return column_type_of<T>(); }
  std::unique_ptr<AnyColumn> clone() const override { return std::make_unique<TypedColumn<T>>(*this); }
  std::size_t size() const override { return values.size(); }
  std::size_t capacity_bytes() const override { return values.capacity() * sizeof(T); }
  // Exact at the first allocation, then growth by 1/32 instead of the vector's doubling:
  // a contact list is rebuilt to about its old length, so doubling would leave up to half
  // of every column unused (bench --memory counts capacities); 1/32 still amortises.
  void resize(std::size_t n) override {
    if (n > values.capacity() && values.capacity() > 0) values.reserve(n + n / 32 + 16);
    values.resize(n);
  }
  void* data() override { return values.data(); }
  void gather(const AnyColumn& src_any, std::span<const Index> from) override {
    const Column<T>& src = static_cast<const TypedColumn<T>&>(src_any).values;
    if (&src == &values) {
      // In place, through a copy, back into the same buffer: borrowed views (numpy arrays,
      // C pointers) stay valid across a reorder. Permutations are rare (reorders).
      Column<T> out(from.size());
      for (std::size_t k = 0; k < from.size(); ++k) out[k] = from[k] >= 0 ? src[from[k]] : T{};
      if (out.size() <= values.capacity()) {
        values.resize(out.size());
        std::copy(out.begin(), out.end(), values.begin());
      } else {
        values.swap(out);
      }
    } else {  // into this store's own buffer: no allocation once it has grown
      values.resize(from.size());
      for (std::size_t k = 0; k < from.size(); ++k) values[k] = from[k] >= 0 ? src[from[k]] : T{};
    }
  }
  void fill_zero() override { std::fill(values.begin(), values.end(), T{}); }
  void negate_where(std::span<const std::uint8_t> flip) override {
    if constexpr (std::is_arithmetic_v<T> && std::is_signed_v<T>) {
      for (std::size_t k = 0; k < flip.size(); ++k)
        if (flip[k]) values[k] = -values[k];
    }
  }
};

// The columns of one store and the kernels' view of them. Every column has the same
// number of rows. The view is rebuilt whenever a column's storage may have moved.
template <class View>
class ColumnTable {
 public:
  ColumnTable() = default;
  ColumnTable(const ColumnTable& o) : view_(o.view_), size_(o.size_) {
    for (const Entry& e : o.entries_) entries_.push_back({e.column->clone(), e.bind});
    rebind();
  }
  ColumnTable& operator=(const ColumnTable& o) {
    if (this != &o) *this = ColumnTable(o);
    return *this;
  }
  ColumnTable(ColumnTable&&) noexcept = default;
  ColumnTable& operator=(ColumnTable&&) noexcept = default;

  // Declares a column; `field` binds it into the view (null: a column kernels do not
  // read). Declaring a name again with the same type is a no-op, so models sharing a
  // history column (the shear force of both contact laws) may each declare it.
  template <class T>
  void declare(const ColumnSpec& spec, T* View::* field = nullptr) {
    if (const AnyColumn* c = find(spec.name)) {
      if (c->type() != column_type_of<T>())
        throw_type_clash(spec.name, c->type(), column_type_of<T>());
      return;
    }
    auto col = std::make_unique<TypedColumn<T>>(spec);
    col->resize(size_);
    std::function<void(View&, void*)> bind;
    if (field) bind = [field](View& v, void* p) { v.*field = static_cast<T*>(p); };
    entries_.push_back({std::move(col), std::move(bind)});
    rebind();
  }

  // Declares a column bound into the view by bind(view, data): a member no pointer to
  // member can name (one of a fixed-size block, kernels/state_columns.hpp).
  template <class T, class Bind>
  void declare_bound(const ColumnSpec& spec, Bind bind) {
    if (const AnyColumn* c = find(spec.name)) {
      if (c->type() != column_type_of<T>()) throw_type_clash(spec.name, c->type(), column_type_of<T>());
      return;
    }
    auto col = std::make_unique<TypedColumn<T>>(spec);
    col->resize(size_);
    entries_.push_back({std::move(col), [bind](View& v, void* p) { bind(v, static_cast<T*>(p)); }});
    rebind();
  }

  Index size() const { return size_; }
  const View& view() const { return view_; }
  // Sets the view's periodic box (a view member that is no column; ParticleView only).
  template <class Box>
  void set_box(const Box& b) { view_.box = b; }
  std::size_t column_count() const { return entries_.size(); }
  AnyColumn& column(std::size_t k) { return *entries_[k].column; }
  const AnyColumn& column(std::size_t k) const { return *entries_[k].column; }
  const AnyColumn* find(std::string_view name) const {
    for (const Entry& e : entries_)
      if (e.column->name() == name) return e.column.get();
    return nullptr;
  }
  AnyColumn* find(std::string_view name) {
    return const_cast<AnyColumn*>(static_cast<const ColumnTable&>(*this).find(name));
  }
  // A column's values by name; throws bpm::Error naming it when absent or of another type.
  template <class T>
  Column<T>& values(std::string_view name) {
    AnyColumn* c = find(name);
    if (!c || c->type() != column_type_of<T>()) throw_missing(name, column_type_of<T>());
    return static_cast<TypedColumn<T>*>(c)->values;
  }

  void resize(Index n) {
    for (Entry& e : entries_) e.column->resize(static_cast<std::size_t>(n));
    size_ = n;
    rebind();
  }
  // Reorders (or drops) rows: new row k is old row from[k].
  void gather(std::span<const Index> from) {
    for (Entry& e : entries_) e.column->gather(*e.column, from);
    size_ = static_cast<Index>(from.size());
    rebind();
  }
  // Rows of a new list from an old one with the same columns: the columns with `flag`
  // take the old row from[k] (zero where from[k] < 0); the others are zeroed, except
  // those in `keep` (already written by the caller).
  void gather_from(const ColumnTable& src, std::span<const Index> from, ColumnFlag flag,
                   std::uint32_t keep = 0) {
    resize(static_cast<Index>(from.size()));
    for (std::size_t k = 0; k < entries_.size(); ++k) {
      AnyColumn& c = *entries_[k].column;
      if (c.has(flag)) c.gather(*src.entries_[k].column, from);
      else if (!(c.flags() & keep)) c.fill_zero();
    }
    rebind();
  }
  // Negates the kColumnOddUnderSwap columns where flip[k] (a pair's ends swapped).
  void negate_odd(std::span<const std::uint8_t> flip) {
    for (Entry& e : entries_)
      if (e.column->has(kColumnOddUnderSwap)) e.column->negate_where(flip);
  }
  // The same columns in the same order (so rows can be carried between the two).
  bool same_schema(const ColumnTable& o) const {
    if (o.entries_.size() != entries_.size()) return false;
    for (std::size_t k = 0; k < entries_.size(); ++k)
      if (o.entries_[k].column->name() != entries_[k].column->name()) return false;
    return true;
  }
  // An empty table with this one's columns.
  ColumnTable empty_like() const {
    ColumnTable t(*this);
    t.resize(0);
    return t;
  }
  std::size_t capacity_bytes() const {
    std::size_t b = 0;
    for (const Entry& e : entries_) b += e.column->capacity_bytes();
    return b;
  }

 private:
  struct Entry {
    std::unique_ptr<AnyColumn> column;
    std::function<void(View&, void*)> bind;
  };
  void rebind() {
    View fresh{};
    // A view's member that is no column (the particles' periodic box) survives.
    if constexpr (requires { fresh.box; }) fresh.box = view_.box;
    view_ = fresh;
    view_.n = size_;
    for (Entry& e : entries_)
      if (e.bind) e.bind(view_, e.column->data());
  }
  [[noreturn]] static void throw_type_clash(std::string_view name, ColumnType had, ColumnType wanted);
  [[noreturn]] static void throw_missing(std::string_view name, ColumnType wanted);

  std::vector<Entry> entries_;
  View view_{};
  Index size_ = 0;
};

// Declares a column whose type is known at run time only (read back from a file).
template <class View>
void declare_of_type(ColumnTable<View>& t, const ColumnSpec& spec, ColumnType type) {
  switch (type) {
    case ColumnType::kFloat32: t.template declare<float>(spec); break;
    case ColumnType::kFloat64: t.template declare<double>(spec); break;
    case ColumnType::kInt32: t.template declare<std::int32_t>(spec); break;
    case ColumnType::kInt64: t.template declare<std::int64_t>(spec); break;
    case ColumnType::kUInt8: t.template declare<std::uint8_t>(spec); break;
    case ColumnType::kString: t.template declare<std::string>(spec); break;
  }
}

[[noreturn]] void column_type_clash(std::string_view name, ColumnType had, ColumnType wanted);
[[noreturn]] void column_missing(std::string_view name, ColumnType wanted);

template <class View>
void ColumnTable<View>::throw_type_clash(std::string_view name, ColumnType had, ColumnType wanted) {
  column_type_clash(name, had, wanted);
}
template <class View>
void ColumnTable<View>::throw_missing(std::string_view name, ColumnType wanted) {
  column_missing(name, wanted);
}

}  // namespace bpm
