#include "body_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace triax {

std::vector<std::uint64_t> morton_keys(const std::vector<Vec3>& points, double cell_m) {
  Vec3 lo = Vec3::Constant(1e300);
  for (const Vec3& x : points) lo = lo.cwiseMin(x);
  constexpr std::uint64_t kMaxCell = (1u << 21) - 1;
  std::vector<std::uint64_t> key(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double c = std::floor((points[i][k] - lo[k]) / cell_m);
      const std::uint64_t cell = c > 0 ? std::min<std::uint64_t>(kMaxCell, static_cast<std::uint64_t>(c)) : 0;
      for (int bit = 0; bit < 21; ++bit) key[i] |= ((cell >> bit) & 1u) << (3 * bit + k);
    }
  return key;
}

namespace {
// Ids 0..n-1 sorted by key, ties by id.
std::vector<std::int32_t> sorted_by_key(const std::vector<std::uint64_t>& key) {
  std::vector<std::int32_t> order(key.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::int32_t i, std::int32_t j) { return key[i] != key[j] ? key[i] < key[j] : i < j; });
  return order;
}
}  // namespace

BodyPermutation spatial_order(const SimulationState& st) {
  const std::size_t n = st.radius.size();
  const std::size_t n_free =
      st.owner.empty() ? n : static_cast<std::size_t>(std::count(st.owner.begin(), st.owner.end(), -1));
  BodyPermutation p;
  p.sphere.assign(n, -1);
  // Free spheres.
  std::vector<Vec3> centre(st.position.begin(), st.position.begin() + static_cast<std::ptrdiff_t>(n_free));
  double mean_d = 0;
  for (std::size_t i = 0; i < n_free; ++i) mean_d += 2 * st.radius[i];
  mean_d = n_free > 0 ? mean_d / static_cast<double>(n_free) : 1;
  const std::vector<std::int32_t> free_order = sorted_by_key(morton_keys(centre, mean_d));
  for (std::size_t k = 0; k < n_free; ++k) p.sphere[static_cast<std::size_t>(free_order[k])] = static_cast<BodyId>(k);
  // Clusters, and their members as blocks in the clusters' new order.
  const std::size_t n_clusters = st.cluster_shape.size();
  double mean_grain = 0;
  for (double d : st.cluster_diameter) mean_grain += d;
  mean_grain = n_clusters > 0 ? mean_grain / static_cast<double>(n_clusters) : 1;
  const std::vector<std::int32_t> cluster_order = sorted_by_key(morton_keys(st.cluster_position, mean_grain));
  p.cluster.assign(n_clusters, -1);
  for (std::size_t k = 0; k < n_clusters; ++k)
    p.cluster[static_cast<std::size_t>(cluster_order[k])] = static_cast<std::int32_t>(k);
  std::vector<std::size_t> member_begin(n_clusters + 1, n_free);  // old layout: owners ascending
  for (std::size_t i = n_free; i < n; ++i) member_begin[static_cast<std::size_t>(st.owner[i]) + 1] = i + 1;
  for (std::size_t c = 0; c < n_clusters; ++c) member_begin[c + 1] = std::max(member_begin[c + 1], member_begin[c]);
  BodyId next = static_cast<BodyId>(n_free);
  for (std::int32_t c : cluster_order)
    for (std::size_t i = member_begin[static_cast<std::size_t>(c)]; i < member_begin[static_cast<std::size_t>(c) + 1];
         ++i)
      p.sphere[i] = next++;
  if (static_cast<std::size_t>(next) != n) throw SimulationError("state: cluster members are not contiguous");
  return p;
}

BodyPermutation inverse(const BodyPermutation& p) {
  BodyPermutation q;
  q.sphere.resize(p.sphere.size());
  q.cluster.resize(p.cluster.size());
  for (std::size_t i = 0; i < p.sphere.size(); ++i)
    q.sphere[static_cast<std::size_t>(p.sphere[i])] = static_cast<BodyId>(i);
  for (std::size_t c = 0; c < p.cluster.size(); ++c)
    q.cluster[static_cast<std::size_t>(p.cluster[c])] = static_cast<std::int32_t>(c);
  return q;
}

namespace {
template <class T>
void move_to(std::vector<T>& v, const std::vector<std::int32_t>& new_of_old) {
  if (v.size() != new_of_old.size()) return;  // an optional array left empty
  std::vector<T> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[static_cast<std::size_t>(new_of_old[i])] = v[i];
  v = std::move(out);
}
}  // namespace

SimulationState permuted(const SimulationState& st, const BodyPermutation& p) {
  if (p.sphere.size() != st.radius.size() || p.cluster.size() != st.cluster_shape.size())
    throw SimulationError("body order: the permutation does not match the state's bodies");
  SimulationState out = st;
  const auto& s = p.sphere;
  move_to(out.position, s);
  move_to(out.velocity, s);
  move_to(out.angular_velocity, s);
  move_to(out.force, s);
  move_to(out.torque, s);
  move_to(out.orientation, s);
  move_to(out.radius, s);
  move_to(out.owner, s);
  for (std::int32_t& o : out.owner)
    if (o >= 0) o = p.cluster[static_cast<std::size_t>(o)];
  const auto& c = p.cluster;
  move_to(out.cluster_shape, c);
  move_to(out.cluster_diameter, c);
  move_to(out.cluster_position, c);
  move_to(out.cluster_velocity, c);
  move_to(out.cluster_angular_momentum, c);
  move_to(out.cluster_orientation, c);
  move_to(out.cluster_force, c);
  move_to(out.cluster_torque, c);

  // Pairs, renamed (a < b again) and sorted by (a, b).
  const PairContacts& in = st.pairs;
  std::vector<std::size_t> order(in.size());
  std::vector<std::uint64_t> key(in.size());
  for (std::size_t q = 0; q < in.size(); ++q) {
    std::uint32_t a = static_cast<std::uint32_t>(s[static_cast<std::size_t>(in.a[q])]);
    std::uint32_t b = static_cast<std::uint32_t>(s[static_cast<std::size_t>(in.b[q])]);
    if (a > b) std::swap(a, b);
    key[q] = (static_cast<std::uint64_t>(a) << 32) | b;
  }
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return key[i] < key[j]; });
  out.pairs.resize(in.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t q = order[k];
    out.pairs.a[k] = static_cast<BodyId>(key[q] >> 32);
    out.pairs.b[k] = static_cast<BodyId>(key[q] & 0xffffffffu);
    out.pairs.active[k] = in.active[q];
    ContactHistory h = in.history[q];
    if (s[static_cast<std::size_t>(in.a[q])] > s[static_cast<std::size_t>(in.b[q])]) {
      // Now seen from the other body: the normal points the other way, and
      // the shear force and moment on "b" are those on the old a.
      h.normal = -h.normal;
      h.shear_force = -h.shear_force;
      h.moment = -h.moment;
    }
    out.pairs.history[k] = h;
  }

  // Wall contacts, renamed and sorted by (sphere, wall).
  const WallContacts& wc = st.wall_contacts;
  std::vector<std::size_t> worder(wc.size());
  std::iota(worder.begin(), worder.end(), 0);
  const auto new_sphere = [&](std::size_t q) { return s[static_cast<std::size_t>(wc.sphere[q])]; };
  std::sort(worder.begin(), worder.end(), [&](std::size_t i, std::size_t j) {
    return new_sphere(i) != new_sphere(j) ? new_sphere(i) < new_sphere(j) : wc.wall[i] < wc.wall[j];
  });
  WallContacts w = wc;
  for (std::size_t k = 0; k < worder.size(); ++k) {
    const std::size_t q = worder[k];
    w.sphere[k] = new_sphere(q);
    w.wall[k] = wc.wall[q];
    w.history[k] = wc.history[q];
    w.active[k] = wc.active[q];
    if (k < w.load.size() && q < wc.load.size()) w.load[k] = wc.load[q];
  }
  out.wall_contacts = std::move(w);
  return out;
}

IdGap mean_id_gap(const PairContacts& pairs) {
  IdGap g;
  std::size_t touching = 0;
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const double gap = static_cast<double>(pairs.b[q] - pairs.a[q]);
    g.candidates += gap;
    if (pairs.active[q]) {
      g.contacts += gap;
      ++touching;
    }
  }
  if (pairs.size() > 0) g.candidates /= static_cast<double>(pairs.size());
  if (touching > 0) g.contacts /= static_cast<double>(touching);
  return g;
}

}  // namespace triax
