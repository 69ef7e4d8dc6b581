// A thin RAII layer over the HDF5 C library: just what the result and state
// files need (groups, attributes, 1-D and N x k datasets).
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "../core/core_types.hpp"

namespace triax::h5 {

class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  ~Handle() {
    if (id_ >= 0 && close_) close_(id_);
  }
  hid_t id() const { return id_; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

Handle create_file(const std::string& path);  // truncates; the 1.8 format (attributes over 64 KiB)
// Whether a string attribute of this value can be written to a root group as
// create_file makes it and read back equal (tried in memory).
bool string_attribute_round_trips(const std::string& value);
Handle open_file(const std::string& path);  // read-only
Handle create_group(hid_t parent, const std::string& name);
Handle open_group(hid_t parent, const std::string& name);
bool exists(hid_t parent, const std::string& name);

void write_attribute(hid_t obj, const std::string& name, const std::string& value);
void write_attribute(hid_t obj, const std::string& name, double value);
void write_attribute(hid_t obj, const std::string& name, std::int64_t value);
void write_attribute(hid_t obj, const std::string& name, const std::vector<double>& value);
std::string read_string_attribute(hid_t obj, const std::string& name);
double read_double_attribute(hid_t obj, const std::string& name);
std::int64_t read_int_attribute(hid_t obj, const std::string& name);
std::vector<double> read_doubles_attribute(hid_t obj, const std::string& name);

// 1-D double dataset with a `unit` attribute (empty unit: none written).
void write_series(hid_t parent, const std::string& name, const std::vector<double>& data, const std::string& unit);
// A 1-D int64 dataset (counts, indexes) with its unit.
void write_int_series(hid_t parent, const std::string& name, const std::vector<std::int64_t>& data,
                      const std::string& unit);
// The `description` attribute of an existing dataset of parent.
void describe(hid_t parent, const std::string& name, const std::string& description);
// rows x cols dataset from a row-major buffer.
void write_matrix(hid_t parent, const std::string& name, const std::vector<double>& data, std::size_t cols,
                  const std::string& unit);
void write_matrix(hid_t parent, const std::string& name, const std::vector<std::int64_t>& data, std::size_t cols);
void write_vectors(hid_t parent, const std::string& name, const std::vector<Vec3>& data, const std::string& unit);
// Quaternions as N x 4 rows (w, x, y, z).
void write_quaternions(hid_t parent, const std::string& name, const std::vector<Quat>& data);
std::vector<Quat> read_quaternions(hid_t parent, const std::string& name);
std::vector<double> read_doubles(hid_t parent, const std::string& name);
std::vector<std::int64_t> read_ints(hid_t parent, const std::string& name);
std::vector<Vec3> read_vectors(hid_t parent, const std::string& name);

}  // namespace triax::h5
