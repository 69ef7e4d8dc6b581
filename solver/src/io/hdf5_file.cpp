#include "hdf5_file.hpp"

#include <stdexcept>

namespace triax::h5 {

namespace {
[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("HDF5: " + what); }
hid_t check(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}
struct Quiet {  // silence the library's own error stack printing
  Quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
} quiet;
}  // namespace

namespace {
// Object headers of the 1.8 format, which move an attribute too large for the
// header (64 KiB) into dense storage (a fractal heap): scene_yaml holds the
// whole scene, up to the 1 MiB a scene file may have. HDF5 1.8 and later
// (h5py) read these files; files written before read as ever.
Handle access_v18(bool in_memory) {
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "file access properties"), H5Pclose);
  check(H5Pset_libver_bounds(fapl.id(), H5F_LIBVER_V18, H5F_LIBVER_V18), "HDF5 1.8 format");
  if (in_memory) check(H5Pset_fapl_core(fapl.id(), 1 << 20, false), "in-memory file");  // never on disk
  return fapl;
}
}  // namespace

Handle create_file(const std::string& path) {
  const Handle fapl = access_v18(false);
  return Handle(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id()), "cannot create " + path),
                H5Fclose);
}

bool string_attribute_round_trips(const std::string& value) {
  const Handle fapl = access_v18(true);
  try {
    Handle f(check(H5Fcreate("triax-attribute-probe", H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id()), "in-memory file"),
             H5Fclose);
    write_attribute(f.id(), "probe", value);
    return read_string_attribute(f.id(), "probe") == value;
  } catch (const std::runtime_error&) {
    return false;
  }
}
Handle open_file(const std::string& path) {
  return Handle(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open " + path), H5Fclose);
}
Handle create_group(hid_t parent, const std::string& name) {
  return Handle(check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group " + name),
                H5Gclose);
}
Handle open_group(hid_t parent, const std::string& name) {
  return Handle(check(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "no group " + name), H5Gclose);
}
bool exists(hid_t parent, const std::string& name) { return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0; }

void write_attribute(hid_t obj, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.id(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.id(), H5T_STR_NULLPAD);
  H5Tset_cset(type.id(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(check(H5Acreate2(obj, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), "attribute " + name),
           H5Aclose);
  const std::string buf = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(a.id(), type.id(), buf.data()), "write attribute " + name);
}
template <class T>
static void write_scalar(hid_t obj, const std::string& name, hid_t type, T v) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(check(H5Acreate2(obj, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT), "attribute " + name),
           H5Aclose);
  check(H5Awrite(a.id(), type, &v), "write attribute " + name);
}
void write_attribute(hid_t obj, const std::string& name, double value) {
  write_scalar(obj, name, H5T_NATIVE_DOUBLE, value);
}
void write_attribute(hid_t obj, const std::string& name, std::int64_t value) {
  write_scalar(obj, name, H5T_NATIVE_INT64, value);
}
void write_attribute(hid_t obj, const std::string& name, const std::vector<double>& value) {
  const hsize_t dims[1] = {value.size()};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Handle a(check(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                 "attribute " + name),
           H5Aclose);
  if (!value.empty()) check(H5Awrite(a.id(), H5T_NATIVE_DOUBLE, value.data()), "write attribute " + name);
}
std::string read_string_attribute(hid_t obj, const std::string& name) {
  Handle a(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "no attribute " + name), H5Aclose);
  Handle type(H5Aget_type(a.id()), H5Tclose);
  std::string s(H5Tget_size(type.id()), '\0');
  check(H5Aread(a.id(), type.id(), s.data()), "read attribute " + name);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}
double read_double_attribute(hid_t obj, const std::string& name) {
  Handle a(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "no attribute " + name), H5Aclose);
  double v = 0;
  check(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v), "read attribute " + name);
  return v;
}
std::int64_t read_int_attribute(hid_t obj, const std::string& name) {
  Handle a(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "no attribute " + name), H5Aclose);
  std::int64_t v = 0;
  check(H5Aread(a.id(), H5T_NATIVE_INT64, &v), "read attribute " + name);
  return v;
}

std::vector<double> read_doubles_attribute(hid_t obj, const std::string& name) {
  Handle a(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "no attribute " + name), H5Aclose);
  Handle space(H5Aget_space(a.id()), H5Sclose);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id())));
  if (!v.empty()) check(H5Aread(a.id(), H5T_NATIVE_DOUBLE, v.data()), "read attribute " + name);
  return v;
}

template <class T>
static void write_array(hid_t parent, const std::string& name, hid_t type, const T* data, std::size_t rows,
                        std::size_t cols, const std::string& unit) {
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(cols == 0 ? 1 : 2, dims, nullptr), H5Sclose);
  Handle d(check(H5Dcreate2(parent, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "dataset " + name),
           H5Dclose);
  if (rows > 0) check(H5Dwrite(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
  if (!unit.empty()) write_attribute(d.id(), "unit", unit);
}
void write_series(hid_t parent, const std::string& name, const std::vector<double>& data, const std::string& unit) {
  write_array(parent, name, H5T_NATIVE_DOUBLE, data.data(), data.size(), 0, unit);
}
void write_int_series(hid_t parent, const std::string& name, const std::vector<std::int64_t>& data,
                      const std::string& unit) {
  write_array(parent, name, H5T_NATIVE_INT64, data.data(), data.size(), 0, unit);
}
void describe(hid_t parent, const std::string& name, const std::string& description) {
  Handle d(check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "dataset " + name), H5Dclose);
  write_attribute(d.id(), "description", description);
}
void write_matrix(hid_t parent, const std::string& name, const std::vector<double>& data, std::size_t cols,
                  const std::string& unit) {
  write_array(parent, name, H5T_NATIVE_DOUBLE, data.data(), data.size() / cols, cols, unit);
}
void write_matrix(hid_t parent, const std::string& name, const std::vector<std::int64_t>& data, std::size_t cols) {
  write_array(parent, name, H5T_NATIVE_INT64, data.data(), data.size() / cols, cols, "");
}
void write_vectors(hid_t parent, const std::string& name, const std::vector<Vec3>& data, const std::string& unit) {
  std::vector<double> flat(3 * data.size());
  for (std::size_t i = 0; i < data.size(); ++i)
    for (int k = 0; k < 3; ++k) flat[3 * i + k] = data[i][k];
  write_matrix(parent, name, flat, 3, unit);
}

void write_quaternions(hid_t parent, const std::string& name, const std::vector<Quat>& data) {
  std::vector<double> flat;
  flat.reserve(4 * data.size());
  for (const Quat& q : data) flat.insert(flat.end(), {q.w(), q.x(), q.y(), q.z()});
  write_matrix(parent, name, flat, 4, "1");
}

template <class T>
static std::vector<T> read_array(hid_t parent, const std::string& name, hid_t type) {
  Handle d(check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "no dataset " + name), H5Dclose);
  Handle space(H5Dget_space(d.id()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.id());
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0) check(H5Dread(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + name);
  return out;
}
std::vector<double> read_doubles(hid_t parent, const std::string& name) {
  return read_array<double>(parent, name, H5T_NATIVE_DOUBLE);
}
std::vector<std::int64_t> read_ints(hid_t parent, const std::string& name) {
  return read_array<std::int64_t>(parent, name, H5T_NATIVE_INT64);
}
std::vector<Quat> read_quaternions(hid_t parent, const std::string& name) {
  const auto flat = read_doubles(parent, name);
  std::vector<Quat> out(flat.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = Quat(flat[4 * i], flat[4 * i + 1], flat[4 * i + 2], flat[4 * i + 3]);
  return out;
}

std::vector<Vec3> read_vectors(hid_t parent, const std::string& name) {
  const auto flat = read_doubles(parent, name);
  std::vector<Vec3> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return out;
}

}  // namespace triax::h5
