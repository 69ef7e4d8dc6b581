// libFuzzer target: the state-file reader (read_state_file, with its
// validation) and the restore of what it accepts. The input drives the
// making of a small state file: the sphere, cluster and contact counts, and
// for every dataset whether it keeps its shape, loses or gains rows, has the
// wrong columns, or has one value replaced (by a special value: NaN, inf,
// -1, 1e9, ...). read_state_file must either refuse it with SceneError or
// return a state that TriaxialDriver::restore takes without a memory error
// (restore may still throw SimulationError). Raw HDF5 bytes are not fuzzed:
// the HDF5 library's own parsing is not this project's code.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/core_types.hpp"
#include "io/hdf5_file.hpp"
#include "io/state_file.hpp"
#include "scene/scene.hpp"
#include "triaxial/triaxial_driver.hpp"

using namespace triax;

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint8_t u8() { return i_ < n_ ? d_[i_++] : 0; }
  double special() {
    static const double v[] = {0,    -1,   1, 0.5, 1e9, -1e9, 1e300, std::numeric_limits<double>::quiet_NaN(),
                               1e-3, 2e-3, 3, 5,   6,   7,    2.5,   std::numeric_limits<double>::infinity()};
    return v[u8() % 16];
  }

 private:
  const std::uint8_t* d_;
  std::size_t n_, i_ = 0;
};

// One dataset of `rows` x `cols` (cols 0: 1-D) filled by `value(row, col)`,
// then mangled as the input says.
template <class Value>
void put(Bytes& b, hid_t g, const std::string& name, std::size_t rows, std::size_t cols, bool integer, Value value) {
  const std::uint8_t op = b.u8();
  if (op >= 250) return;  // missing
  if (op >= 235) rows = rows + (op % 3) - 1 < 1000 ? rows + (op % 3) - 1 : 0;
  if (op >= 225 && op < 235) cols = cols == 0 ? 2 : cols + (op % 2 ? 1 : -1);
  std::vector<double> v;
  const std::size_t k = cols == 0 ? 1 : cols;
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < k; ++c) v.push_back(value(r, c));
  if (op >= 200 && op < 225 && !v.empty()) v[b.u8() % v.size()] = b.special();
  if (integer) {
    std::vector<std::int64_t> w;
    for (double x : v) w.push_back(std::isfinite(x) && std::abs(x) < 9e18 ? static_cast<std::int64_t>(x) : -7);
    if (cols == 0)
      h5::write_matrix(g, name, w, 1);
    else
      h5::write_matrix(g, name, w, cols);
  } else if (cols == 0) {
    h5::write_series(g, name, v, "1");
  } else {
    h5::write_matrix(g, name, v, cols, "1");
  }
}

const std::string& scene_text() {
  static const std::string text =
      "seed: 5\nspecimen:\n  side_m: 0.015\n  d_min_m: 0.00125\n  d_max_m: 0.00375\npreparation:\n"
      "  friction_search: false\n";
  return text;
}

void make_file(const std::string& path, Bytes& b) {
  h5::Handle f = h5::create_file(path);
  const std::size_t n_free = b.u8() % 5, n_clusters = b.u8() % 3;
  const std::size_t members = 6;  // C6 is shape index 2 in the library? any index: the file says which
  const int shape = static_cast<int>(b.u8() % 12);
  const std::size_t n = n_free + n_clusters * members;
  h5::write_attribute(f.id(), "kind", std::string(b.u8() % 2 ? "specimen" : "checkpoint"));
  h5::write_attribute(f.id(), "scene_yaml", scene_text());
  h5::write_attribute(f.id(), "specimen_key", std::string("k"));
  h5::write_attribute(f.id(), "wall_time_s", 1.0);
  h5::Handle g = h5::create_group(f.id(), "state");
  auto pos = [&](std::size_t r, std::size_t c) { return 0.002 * static_cast<double>(r + 1) + 0.001 * c; };
  for (const char* v : {"position", "velocity", "angular_velocity", "force", "torque"})
    put(b, g.id(), v, n, 3, false, pos);
  put(b, g.id(), "orientation", n, 4, false, [](std::size_t, std::size_t c) { return c == 0 ? 1.0 : 0.0; });
  put(b, g.id(), "radius", n, 0, false, [](std::size_t, std::size_t) { return 0.001; });
  put(b, g.id(), "owner", n, 1, true,
      [&](std::size_t r, std::size_t) { return r < n_free ? -1.0 : static_cast<double>((r - n_free) / members); });
  put(b, g.id(), "cluster_shape", n_clusters, 1, true, [&](std::size_t, std::size_t) { return shape; });
  put(b, g.id(), "cluster_diameter", n_clusters, 0, false, [](std::size_t, std::size_t) { return 0.003; });
  for (const char* v :
       {"cluster_position", "cluster_velocity", "cluster_angular_momentum", "cluster_force", "cluster_torque"})
    put(b, g.id(), v, n_clusters, 3, false, pos);
  put(b, g.id(), "cluster_orientation", n_clusters, 4, false,
      [](std::size_t, std::size_t c) { return c == 0 ? 1.0 : 0.0; });
  const std::size_t np = b.u8() % 4, nq = b.u8() % 4;
  put(b, g.id(), "pair_bodies", np, 2, true,
      [&](std::size_t r, std::size_t c) { return static_cast<double>(c == 0 ? r : r + 1); });
  for (const char* v : {"pair_shear_force", "pair_moment", "pair_normal"})
    put(b, g.id(), v, np, 3, false, [](std::size_t, std::size_t c) { return c == 2 ? 1.0 : 0.0; });
  put(b, g.id(), "pair_normal_force", np, 0, false, [](std::size_t, std::size_t) { return 0.1; });
  put(b, g.id(), "wall_contact_bodies", nq, 2, true,
      [&](std::size_t r, std::size_t c) { return static_cast<double>(c == 0 ? r : r % 6); });
  for (const char* v : {"wall_contact_shear_force", "wall_contact_normal"})
    put(b, g.id(), v, nq, 3, false, [](std::size_t, std::size_t c) { return c == 0 ? 1.0 : 0.0; });
  put(b, g.id(), "wall_contact_normal_force", nq, 0, false, [](std::size_t, std::size_t) { return 0.1; });
  put(b, g.id(), "walls", 6, 6, false, [](std::size_t r, std::size_t c) {
    return c == 0 ? (r % 2 ? 0.02 : 0.0) : c == 3 ? 2.0 : c == 4 ? 2e5 : 0.0;
  });
  h5::write_attribute(g.id(), "ledger", std::vector<double>(b.u8() % 8 == 0 ? 3 : 4, 0.0));
  h5::write_attribute(g.id(), "time", 0.0);
  h5::write_attribute(g.id(), "time_step", b.u8() % 8 == 0 ? b.special() : 1e-6);
  h5::write_attribute(g.id(), "friction_angle_deg", 0.0);
  h5::write_attribute(g.id(), "energy_supplied_floor", 0.0);
  h5::write_attribute(g.id(), "step", static_cast<std::int64_t>(b.u8() % 8 == 0 ? -5 : 10));
  h5::Handle dg = h5::create_group(f.id(), "driver");
  std::vector<double> reals(20, 0.0);
  reals[9] = -1;
  reals[13] = static_cast<double>(n_free + n_clusters);
  reals[15] = 0.005;
  if (b.u8() % 4 == 0) reals[b.u8() % 20] = b.special();
  if (b.u8() % 8 == 0) reals.resize(b.u8() % 20);
  h5::write_attribute(dg.id(), "reals", reals);
  h5::write_attribute(dg.id(), "search_friction_deg", std::vector<double>{});
  h5::write_attribute(dg.id(), "search_void_ratio", std::vector<double>(b.u8() % 8 == 0 ? 1 : 0, 0.5));
  h5::Handle sg = h5::create_group(f.id(), "series");
  const std::size_t rows = b.u8() % 3;
  put(b, sg.id(), "time", rows, 0, false, [](std::size_t r, std::size_t) { return static_cast<double>(r); });
  put(b, sg.id(), "stage", rows, 0, false, [](std::size_t, std::size_t) { return 0.0; });
  h5::Handle sn = h5::create_group(f.id(), "snapshots");
  if (b.u8() % 2) {
    h5::Handle s = h5::create_group(sn.id(), "0");
    h5::write_attribute(s.id(), "eps1", 0.0);
    h5::write_attribute(s.id(), "time", 0.0);
    h5::write_attribute(s.id(), "step", static_cast<std::int64_t>(0));
    h5::write_attribute(s.id(), "box_min", std::vector<double>(b.u8() % 8 == 0 ? 1 : 3, 0.0));
    h5::write_attribute(s.id(), "box_max", std::vector<double>(3, 0.02));
    put(b, s.id(), "position", n, 3, false, pos);
    put(b, s.id(), "radius", n, 0, false, [](std::size_t, std::size_t) { return 0.001; });
    put(b, s.id(), "velocity", n, 3, false, pos);
    put(b, s.id(), "angular_velocity", n, 3, false, pos);
    put(b, s.id(), "orientation", n, 4, false, pos);
    put(b, s.id(), "contact_bodies", 1, 2, true, [](std::size_t, std::size_t c) { return c; });
    for (const char* v : {"contact_normal_force", "contact_shear_force", "contact_point"})
      put(b, s.id(), v, 1, 3, false, pos);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("triax_fuzz_state_" + std::to_string(::getpid()) + ".h5")).string();
  static const TriaxialScene scene = parse_scene(scene_text(), "fuzz.yaml");
  Bytes b(data, size);
  make_file(path, b);
  LoadedState st;
  try {
    st = read_state_file(path);
  } catch (const SceneError&) {
    return 0;  // refused: fine
  }
  try {
    TriaxialDriver test(scene);
    test.restore(st.simulation, st.driver, st.series, st.snapshots);
    (void)test.simulation().energy_state();
  } catch (const SimulationError&) {
  }
  return 0;
}
