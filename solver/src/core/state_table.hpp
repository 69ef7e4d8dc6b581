// State-file groups described as tables of fields (name, unit, rows,
// columns, the struct member, the feature whose older files lack it), in the
// spirit of DriverState::fields(): io/state_file walks a table to write, read
// and check a group. Here, below every layer that owns state, so that each
// owner (the simulation, a boundary) describes its own group; no HDF5 here.
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core_types.hpp"

namespace triax {

// What a field's values must be beyond its shape (every real value finite).
enum class Check { none, length, coordinate, quaternion };

// One dataset of a group: `width` values a row (0: one, a 1-D dataset;
// integers are written N x 1), `rows` one of the group's row kinds. Fields of
// one `since` (a feature that files before it lack) are there or absent
// together, the first of them deciding; nullptr: every state file has it.
template <class S>
struct Field {
  const char* name;
  const char* unit;  // "" for integers (no unit attribute)
  int rows;          // index into the group's RowKind table
  int width;
  bool integer;
  Check check;
  const char* since;
  std::function<std::vector<double>(const S&)> get;         // row-major
  std::function<void(S&, const std::vector<double>&)> put;  // row-major, the rows checked
};

// A numeric attribute of a group: `size` values, written as a scalar when 1.
template <class S>
struct Attribute {
  const char* name;
  std::size_t size;
  bool integer;
  double minimum;     // the smallest value allowed (-inf: any)
  bool above;         // true: minimum excluded
  const char* since;  // as Field::since
  std::function<std::vector<double>(const S&)> get;
  std::function<void(S&, const std::vector<double>&)> put;
};

// The kinds of row of a group: what one row is, and its count: fixed, or
// that of the first field of the kind in the table.
struct RowKind {
  const char* one;  // "sphere", for "one per sphere"
  long long fixed;  // < 0: set by the group's first field of this kind
};

// Vec3, Quat, double and integer members as row-major doubles, and back.
template <class S, class T>
Field<S> vectors(const char* name, const char* unit, int rows, std::vector<T> S::*m, Check check = Check::none,
                 const char* since = nullptr) {
  constexpr int width = std::is_same_v<T, Quat> ? 4 : 3;
  return {name,
          unit,
          rows,
          width,
          false,
          check,
          since,
          [m](const S& s) {
            std::vector<double> v;
            v.reserve(width * (s.*m).size());
            for (const T& x : s.*m) {
              if constexpr (std::is_same_v<T, Quat>)
                v.insert(v.end(), {x.w(), x.x(), x.y(), x.z()});
              else
                v.insert(v.end(), {x[0], x[1], x[2]});
            }
            return v;
          },
          [m](S& s, const std::vector<double>& v) {
            (s.*m).resize(v.size() / width);
            for (std::size_t i = 0; i < (s.*m).size(); ++i) {
              if constexpr (std::is_same_v<T, Quat>)
                (s.*m)[i] = Quat(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]);
              else
                (s.*m)[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
            }
          }};
}
template <class S, class T>
Field<S> values(const char* name, const char* unit, int rows, std::vector<T> S::*m, Check check = Check::none,
                const char* since = nullptr) {
  return {name,
          unit,
          rows,
          0,
          std::is_integral_v<T>,
          check,
          since,
          [m](const S& s) { return std::vector<double>((s.*m).begin(), (s.*m).end()); },
          [m](S& s, const std::vector<double>& v) {
            (s.*m).resize(v.size());
            for (std::size_t i = 0; i < v.size(); ++i) (s.*m)[i] = static_cast<T>(v[i]);
          }};
}
template <class S, class T>
Attribute<S> scalar(const char* name, T S::*m, double minimum = -HUGE_VAL, bool above = false,
                    const char* since = nullptr) {
  return {name,
          1,
          std::is_integral_v<T>,
          minimum,
          above,
          since,
          [m](const S& s) { return std::vector<double>{static_cast<double>(s.*m)}; },
          [m](S& s, const std::vector<double>& v) { s.*m = static_cast<T>(v[0]); }};
}

// A group's values with its type erased, one entry per field and attribute
// of its table, in table order; nullopt: absent (an older file), so the
// owner keeps its default.
struct StateRecord {
  std::vector<std::optional<std::vector<double>>> field, attribute;
};

// A group's table over a StateRecord, for owners that io/ does not know by
// type (the boundaries): `check` says what the table cannot (indices between
// fields), "" or what is wrong.
struct StateTable {
  std::vector<RowKind> rows;
  std::vector<Field<StateRecord>> fields;
  std::vector<Attribute<StateRecord>> attributes;
  std::function<std::string(const StateRecord&)> check;
};

// A state as its record and back, by its typed table (names and order its own).
template <class S>
StateRecord record_of(const S& s, const std::vector<Field<S>>& fields, const std::vector<Attribute<S>>& attributes) {
  StateRecord r;
  for (const Field<S>& f : fields) r.field.emplace_back(f.get(s));
  for (const Attribute<S>& a : attributes) r.attribute.emplace_back(a.get(s));
  return r;
}
template <class S>
void put_record(S& s, const StateRecord& r, const std::vector<Field<S>>& fields,
                const std::vector<Attribute<S>>& attributes) {
  for (std::size_t k = 0; k < fields.size() && k < r.field.size(); ++k)
    if (r.field[k]) fields[k].put(s, *r.field[k]);
  for (std::size_t k = 0; k < attributes.size() && k < r.attribute.size(); ++k)
    if (r.attribute[k]) attributes[k].put(s, *r.attribute[k]);
}

// The erased table of a typed one (its check on the state the record holds).
template <class S>
StateTable erased_table(const std::vector<RowKind>& rows, const std::vector<Field<S>>& fields,
                        const std::vector<Attribute<S>>& attributes, std::function<std::string(const S&)> check) {
  StateTable t{rows, {}, {}, {}};
  for (std::size_t k = 0; k < fields.size(); ++k) {
    Field<StateRecord> f{fields[k].name,  fields[k].unit,  fields[k].rows, fields[k].width, fields[k].integer,
                         fields[k].check, fields[k].since, nullptr,        nullptr};
    f.get = [k](const StateRecord& r) { return r.field.at(k).value_or(std::vector<double>{}); };
    f.put = [k, n = fields.size()](StateRecord& r, const std::vector<double>& v) {
      r.field.resize(n);
      r.field[k] = v;
    };
    t.fields.push_back(std::move(f));
  }
  for (std::size_t k = 0; k < attributes.size(); ++k) {
    const Attribute<S>& a = attributes[k];
    Attribute<StateRecord> e{a.name, a.size, a.integer, a.minimum, a.above, a.since, nullptr, nullptr};
    e.get = [k](const StateRecord& r) { return r.attribute.at(k).value_or(std::vector<double>{}); };
    e.put = [k, n = attributes.size()](StateRecord& r, const std::vector<double>& v) {
      r.attribute.resize(n);
      r.attribute[k] = v;
    };
    t.attributes.push_back(std::move(e));
  }
  t.check = [fields, attributes, check](const StateRecord& r) {
    S s{};
    put_record(s, r, fields, attributes);
    return check ? check(s) : std::string();
  };
  return t;
}

}  // namespace triax
