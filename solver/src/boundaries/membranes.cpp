#include "membranes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "../measurements/deterministic_sum.hpp"

namespace triax {

namespace {
inline double sign(double x) { return (x > 0) - (x < 0); }

// Face f of the membrane: 0 x_min, 1 x_max, 2 y_min, 3 y_max (the box's
// lateral walls, same order). Its normal axis, the axis along its rows, the
// sign of its inward normal along the normal axis.
constexpr int kFaces = 4;
// The membrane spheres' local damping (at least; the stage's if higher).
// Rubber is viscous: at the loading's 0.08 the soft membrane never came to
// rest on the test specimen (E_kin/E_el 0.2-0.3 after 60 p-wave crossings;
// 0.01 with 0.7).
constexpr double kMembraneDamping = 0.7;
// The rings' spacing spring, in units of the former links' stiffness
// (Ec_membrane r per link): it keeps a ring's links at its mean strain.
constexpr double kSpacingStiffness = 10;
inline int normal_axis(int f) { return f / 2; }
inline int row_axis(int f) { return 1 - f / 2; }
inline double inward(int f) { return f % 2 == 0 ? 1.0 : -1.0; }
}  // namespace

double Membranes::platen_position(int top) const { return box_->wall[top ? 5 : 4].position_m; }
double Membranes::platen_velocity(int top) const { return box_->wall[top ? 5 : 4].velocity_m_s; }
// Where WallBox::advance will put the platen at the end of this step (the
// same expression, so the bits agree).
double Membranes::platen_next_position(int top, double dt) const {
  const Wall& w = box_->wall[top ? 5 : 4];
  return w.position_m + dt * w.velocity_m_s;
}

void Membranes::place(const MembraneSettings& s) {
  if (!box_) throw std::logic_error("Membranes::place without a wall box");
  radius_ = 0.5 * s.sphere_diameter_m;
  mass_ = s.density_kg_m3 * 4.0 / 3.0 * kPi * radius_ * radius_ * radius_;
  contact_modulus_ = s.stiffness_ratio * s.grain_contact_modulus_Pa;
  pressure_ = s.confining_pressure_Pa;
  parts_ = s.pressure_parts;
  link_contacts_ = s.link_contacts;
  latex_modulus_ = s.latex_modulus_Pa;
  latex_thickness_ = s.latex_thickness_m;
  released_energy_ = 0;
  const double z0 = platen_position(0), z1 = platen_position(1);
  const double height = z1 - z0;
  // Rows from a radius above the bottom platen to a radius below the top,
  // at about the triangular grid's row pitch (sqrt(3)/2 spacing).
  const double row_span = height - 2 * radius_;
  rows_ = std::max(2, static_cast<int>(std::lround(row_span / (0.5 * std::sqrt(3.0) * s.spacing_m))) + 1);
  const double pitch = row_span / (rows_ - 1);
  if (parts_ > rows_)
    throw SceneError("membranes.pressure_parts: " + std::to_string(parts_) + " parts for " + std::to_string(rows_) +
                     " rows of membrane spheres (at most one part per row); lower it, or membranes.spacing_ratio");
  position_.clear();
  face_.clear();
  part_.clear();
  row_.clear();
  column_end_.clear();
  link_a_.clear();
  link_b_.clear();
  link_rest_.clear();
  // first/last sphere of each (face, row), for the ring links
  std::vector<std::array<std::int32_t, 2>> row_ends(kFaces * rows_);
  for (int f = 0; f < kFaces; ++f) {
    const int a = normal_axis(f), t = row_axis(f);
    const double plane = box_->wall[f].position_m;
    const double t0 = box_->wall[2 * t].position_m, t1 = box_->wall[2 * t + 1].position_m;
    const int columns = std::max(1, static_cast<int>(std::lround((t1 - t0) / s.spacing_m)));
    const double step = (t1 - t0) / columns;
    for (int j = 0; j < rows_; ++j) {
      const double z = z0 + radius_ + j * pitch;
      const int part = std::min(parts_ - 1, static_cast<int>((z - z0) / height * parts_));
      // Even rows on the columns, odd rows half a step across (the
      // triangular grid), with an end sphere on each corner line.
      std::vector<double> along;
      if (j % 2 == 0) {
        for (int c = 0; c <= columns; ++c) along.push_back(t0 + c * step);
      } else {
        along.push_back(t0);
        for (int c = 0; c < columns; ++c) along.push_back(t0 + (c + 0.5) * step);
        along.push_back(t1);
      }
      const std::int32_t first = static_cast<std::int32_t>(position_.size());
      for (std::size_t c = 0; c < along.size(); ++c) {
        Vec3 x;
        x[a] = plane - inward(f) * radius_;  // inner surface on the wall plane
        x[t] = along[c];
        x[2] = z;
        position_.push_back(x);
        face_.push_back(f);
        part_.push_back(part);
        row_.push_back(j);
        column_end_.push_back(c == 0 ? -1 : (c + 1 == along.size() ? 1 : 0));
      }
      row_ends[f * rows_ + j] = {first, static_cast<std::int32_t>(position_.size()) - 1};
    }
  }
  if (s.links) {
    // Rings only: neighbours along a row (consecutive in storage), then the
    // corners. No links between rows: the membrane carries no axial load.
    const std::size_t n = position_.size();
    auto link = [&](std::size_t i, std::size_t k) {
      link_a_.push_back(static_cast<std::int32_t>(i));
      link_b_.push_back(static_cast<std::int32_t>(k));
      link_rest_.push_back((position_[k] - position_[i]).norm());
    };
    for (std::size_t i = 0; i + 1 < n; ++i)
      if (face_[i + 1] == face_[i] && row_[i + 1] == row_[i]) link(i, i + 1);
    // The rings: each corner joins the row ends of two faces.
    // (x_min, y_min): first, first; (x_min, y_max): last, first;
    // (x_max, y_min): first, last; (x_max, y_max): last, last.
    const int corner[4][4] = {{0, 0, 2, 0}, {0, 1, 3, 0}, {1, 0, 2, 1}, {1, 1, 3, 1}};
    for (int j = 0; j < rows_; ++j)
      for (const auto& c : corner) link(row_ends[c[0] * rows_ + j][c[1]], row_ends[c[2] * rows_ + j][c[3]]);
  }
  velocity_.assign(position_.size(), Vec3::Zero());
  force_.assign(position_.size(), Vec3::Zero());
  height_fraction_.resize(position_.size());
  for (std::size_t i = 0; i < position_.size(); ++i) height_fraction_[i] = (position_[i].z() - z0) / height;
  seating_ = true;
  pressure_fraction_ = 0;
  index_parts();
  // Each ring stands for the membrane's height over the rows; its hoop
  // strain is measured from its placed perimeter until the seating ends.
  ring_band_ = height / rows_;
  index_rings();
  hoop_reference_ = ring_rest_sum_;
  for (int c : part_count_)
    if (c == 0)
      throw SceneError("membranes.pressure_parts: a part has no sphere; lower it, or the membranes' spacing_ratio");
  placed_ = true;
  built_ = false;
}

MembraneState Membranes::state() const {
  MembraneState st;
  st.placed = placed_;
  st.radius_m = radius_;
  st.mass_kg = mass_;
  st.contact_modulus_Pa = contact_modulus_;
  st.confining_pressure_Pa = pressure_;
  st.pressure_parts = parts_;
  st.rows = rows_;
  st.seating = seating_;
  st.pressure_fraction = pressure_fraction_;
  st.contact_depth_m = contact_depth_;
  st.height_fraction = height_fraction_;
  st.position = position_;
  st.velocity = velocity_;
  st.force = force_;
  st.face = face_;
  st.part = part_;
  st.row = row_;
  st.column_end = column_end_;
  st.link_a = link_a_;
  st.link_b = link_b_;
  st.link_rest_m = link_rest_;
  st.latex_modulus_Pa = latex_modulus_;
  st.latex_thickness_m = latex_thickness_;
  st.ring_band_m = ring_band_;
  st.released_energy_J = released_energy_;
  st.hoop_reference_m = hoop_reference_;
  return st;
}

void Membranes::restore(const MembraneState& st) {
  placed_ = st.placed;
  radius_ = st.radius_m;
  mass_ = st.mass_kg;
  contact_modulus_ = st.contact_modulus_Pa;
  pressure_ = st.confining_pressure_Pa;
  parts_ = static_cast<int>(st.pressure_parts);
  rows_ = static_cast<int>(st.rows);
  seating_ = st.seating;
  pressure_fraction_ = st.pressure_fraction;
  contact_depth_ = st.contact_depth_m;
  position_ = st.position;
  velocity_ = st.velocity;
  force_ = st.force;
  face_ = st.face;
  part_ = st.part;
  row_ = st.row;
  column_end_ = st.column_end;
  link_a_ = st.link_a;
  link_b_ = st.link_b;
  link_rest_ = st.link_rest_m;
  height_fraction_ = st.height_fraction;
  if (height_fraction_.size() != position_.size()) {
    // A state without fractions (or a test's edited one): from the heights now.
    const double z0 = platen_position(0), z1 = platen_position(1);
    height_fraction_.resize(position_.size());
    for (std::size_t i = 0; i < position_.size(); ++i) height_fraction_[i] = (position_[i].z() - z0) / (z1 - z0);
  }
  index_parts();
  index_rings();
  latex_modulus_ = st.latex_modulus_Pa;
  latex_thickness_ = st.latex_thickness_m;
  released_energy_ = st.released_energy_J;
  // A state without the hoop law's fields (written before it): the band from
  // the platen gap now, the reference from the placed perimeters.
  ring_band_ = st.ring_band_m > 0 ? st.ring_band_m : (platen_position(1) - platen_position(0)) / rows_;
  hoop_reference_ =
      st.hoop_reference_m.size() == static_cast<std::size_t>(rows_) ? st.hoop_reference_m : ring_rest_sum_;
  grain_.clear();
  sphere_.clear();
  active_.clear();
  load_.clear();
  normal_force_.clear();
  depth_.clear();
  along_.clear();
  sphere_offset_.clear();
  built_ = false;
}

void Membranes::index_parts() {
  part_count_.assign(kFaces * parts_, 0);
  part_spheres_.assign(kFaces * parts_, {});
  for (std::size_t i = 0; i < position_.size(); ++i) {
    ++part_count_[face_[i] * parts_ + part_[i]];
    part_spheres_[face_[i] * parts_ + part_[i]].push_back(static_cast<std::int32_t>(i));
  }
}

void Membranes::index_rings() {
  link_ring_.resize(link_a_.size());
  ring_rest_sum_.assign(rows_, 0.0);
  ring_links_.assign(rows_, 0);
  for (std::size_t l = 0; l < link_a_.size(); ++l) {
    const int j = row_[link_a_[l]];
    link_ring_[l] = j;
    ring_rest_sum_[j] += link_rest_[l];
    ++ring_links_[j];
  }
  // The shear springs between rows (bonded only): each sphere and the spheres
  // of the next row of its face within half a column of it along the row, at
  // placement (even rows: columns + 1 spheres at c / columns of the width;
  // odd rows: columns + 2, the ends and (c - 1/2) / columns between).
  shear_a_.clear();
  shear_b_.clear();
  if (link_a_.empty()) return;
  std::vector<std::array<std::int32_t, 2>> range;  // [begin, end) of each (face, row), in storage order
  for (std::size_t i = 0; i < position_.size(); ++i) {
    if (i == 0 || row_[i] != row_[i - 1] || face_[i] != face_[i - 1])
      range.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(i)});
    range.back()[1] = static_cast<std::int32_t>(i) + 1;
  }
  const auto along = [](int k, int n, bool even) {
    const int columns = even ? n - 1 : n - 2;
    if (even) return static_cast<double>(k) / columns;
    if (k == 0) return 0.0;
    if (k == n - 1) return 1.0;
    return (k - 0.5) / columns;
  };
  for (std::size_t r = 0; r + 1 < range.size(); ++r) {
    const auto [a0, a1] = range[r];
    const auto [b0, b1] = range[r + 1];
    if (face_[a0] != face_[b0]) continue;
    const int na = a1 - a0, nb = b1 - b0;
    const bool even_a = row_[a0] % 2 == 0;
    const int columns = even_a ? na - 1 : nb - 1;
    for (int i = 0; i < na; ++i)
      for (int k = 0; k < nb; ++k)
        if (std::abs(along(i, na, even_a) - along(k, nb, !even_a)) <= 0.5 / columns + 1e-9) {
          shear_a_.push_back(a0 + i);
          shear_b_.push_back(b0 + k);
        }
  }
}

// ---- geometry ----------------------------------------------------------

std::vector<std::int64_t> Membranes::triangles() const {
  // The spheres of a face are stored row by row, each row in order along it:
  // two consecutive rows are zipped by their fractional position along.
  std::vector<std::int64_t> out;
  std::vector<std::array<std::int32_t, 2>> row_range;  // [begin, end) per (face, row) in storage order
  for (std::size_t i = 0; i < position_.size(); ++i) {
    if (i == 0 || row_[i] != row_[i - 1] || face_[i] != face_[i - 1])
      row_range.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(i)});
    row_range.back()[1] = static_cast<std::int32_t>(i) + 1;
  }
  for (std::size_t r = 0; r + 1 < row_range.size(); ++r) {
    const auto [a0, a1] = row_range[r];
    const auto [b0, b1] = row_range[r + 1];
    if (face_[a0] != face_[b0]) continue;
    const int na = a1 - a0, nb = b1 - b0;
    int i = 0, k = 0;
    while (i < na - 1 || k < nb - 1) {
      const bool step_a = k == nb - 1 || (i < na - 1 && (i + 1) * (nb - 1) <= (k + 1) * (na - 1));
      if (step_a) {
        out.insert(out.end(), {a0 + i, a0 + i + 1, b0 + k});
        ++i;
      } else {
        out.insert(out.end(), {a0 + i, b0 + k + 1, b0 + k});
        ++k;
      }
    }
  }
  return out;
}

Vec3 Membranes::part_vector_area(int f, int p) const {
  Vec3 first = Vec3::Zero(), last = Vec3::Zero(), bottom = Vec3::Zero(), top = Vec3::Zero();
  int n_first = 0, n_last = 0, n_bottom = 0, n_top = 0, row_lo = rows_, row_hi = -1;
  const std::vector<std::int32_t>& members = part_spheres_[f * parts_ + p];
  for (std::int32_t i : members) {
    row_lo = std::min(row_lo, row_[i]);
    row_hi = std::max(row_hi, row_[i]);
  }
  for (std::int32_t i : members) {
    if (column_end_[i] < 0) first += position_[i], ++n_first;
    if (column_end_[i] > 0) last += position_[i], ++n_last;
    if (row_[i] == row_lo) bottom += position_[i], ++n_bottom;
    if (row_[i] == row_hi) top += position_[i], ++n_top;
  }
  // The width's direction from the part's own end columns, its length the
  // distance between the two neighbouring faces' contact surfaces (their
  // mean inner surfaces, contact_depth_m() further out) in the same band:
  // the section the pressure actually encloses (as the volume measures it). The part's own end spheres lag behind a
  // face that moves in (nothing but tension-only links pulls them along): their distance overstated the width, by 10 %
  // after seating on the test specimen.
  const int t = row_axis(f);
  double inner[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const int g = 2 * t + side;
    for (std::int32_t i : part_spheres_[g * parts_ + p]) inner[side] += position_[i][t] + inward(g) * radius_;
    inner[side] /= part_count_[g * parts_ + p];
  }
  const Vec3 width =
      (last / n_last - first / n_first).normalized() * std::max(0.0, inner[1] - inner[0] + 2 * contact_depth_);
  Vec3 up = row_hi > row_lo ? Vec3(top / n_top - bottom / n_bottom) : Vec3(0, 0, 1);
  up /= up.z();  // unit vertical extent
  const double part_height = (platen_position(1) - platen_position(0)) / parts_;
  // Rows run along +y on the x faces, +x on the y faces: width x up points
  // +x, -y there; the face's inward sign turns it into the specimen.
  const double orient = normal_axis(f) == 0 ? inward(f) : -inward(f);
  return orient * part_height * width.cross(up);
}

std::vector<Membranes::Slice> Membranes::slices() const {
  // Per row: sums of the inner surface coordinate of each face, and of z.
  std::vector<std::array<double, kFaces>> inner(rows_, {0, 0, 0, 0});
  std::vector<std::array<int, kFaces>> count(rows_, {0, 0, 0, 0});
  std::vector<double> z(rows_, 0.0);
  for (std::size_t i = 0; i < position_.size(); ++i) {
    const int f = face_[i], j = row_[i];
    inner[j][f] += position_[i][normal_axis(f)] + inward(f) * radius_;
    ++count[j][f];
    z[j] += position_[i].z();
  }
  std::vector<Slice> out(rows_);
  for (int j = 0; j < rows_; ++j) {
    double m[kFaces];
    int total = 0;
    for (int f = 0; f < kFaces; ++f) {
      m[f] = inner[j][f] / count[j][f];
      total += count[j][f];
    }
    // The section at the grains' contact surface (contact_depth_m() beyond the tips).
    const double widen = 2 * contact_depth_;
    out[j] = {z[j] / total, std::max(0.0, m[1] - m[0] + widen) * std::max(0.0, m[3] - m[2] + widen)};
  }
  std::sort(out.begin(), out.end(), [](const Slice& a, const Slice& b) { return a.z < b.z; });
  return out;
}

double Membranes::enclosed_volume_m3() const {
  const std::vector<Slice> s = slices();
  const double z0 = platen_position(0), z1 = platen_position(1);
  double v = s.front().area * std::max(0.0, s.front().z - z0) + s.back().area * std::max(0.0, z1 - s.back().z);
  for (std::size_t j = 0; j + 1 < s.size(); ++j) v += 0.5 * (s[j].area + s[j + 1].area) * (s[j + 1].z - s[j].z);
  return v;
}

double Membranes::mid_height_area_m2() const {
  const std::vector<Slice> s = slices();
  const double zm = 0.5 * (platen_position(0) + platen_position(1));
  if (zm <= s.front().z) return s.front().area;
  for (std::size_t j = 0; j + 1 < s.size(); ++j) {
    if (zm <= s[j + 1].z) {
      const double dz = s[j + 1].z - s[j].z;
      const double w = dz > 0 ? (zm - s[j].z) / dz : 0.5;
      return (1 - w) * s[j].area + w * s[j + 1].area;
    }
  }
  return s.back().area;
}

double Membranes::mean_normal_stress_Pa(int axis) const {
  if (axis != 2) return pressure_ + hoop_stress_Pa(axis);
  const double push = box_->normal_push(4) + box_->normal_push(5);
  return 0.5 * push / mid_height_area_m2();
}

std::array<Vec3, 2> Membranes::bounds_m() const {
  // Lateral: each face's mean inner surface; vertical: the platens.
  std::array<double, kFaces> inner{0, 0, 0, 0};
  std::array<int, kFaces> count{0, 0, 0, 0};
  for (std::size_t i = 0; i < position_.size(); ++i) {
    inner[face_[i]] += position_[i][normal_axis(face_[i])] + inward(face_[i]) * radius_;
    ++count[face_[i]];
  }
  std::array<Vec3, 2> b;
  for (int f = 0; f < kFaces; ++f) b[f % 2][normal_axis(f)] = inner[f] / count[f] - inward(f) * contact_depth_;
  b[0].z() = platen_position(0);
  b[1].z() = platen_position(1);
  return b;
}

std::size_t Membranes::escaped_grains(const SphereStore& spheres) const {
  // Beyond the outermost centre of a face (or a platen): no membrane sphere
  // of that face holds it in any more.
  std::array<double, kFaces> outer{1e300, -1e300, 1e300, -1e300};
  for (std::size_t i = 0; i < position_.size(); ++i) {
    const int f = face_[i];
    const double x = position_[i][normal_axis(f)];
    outer[f] = f % 2 == 0 ? std::min(outer[f], x) : std::max(outer[f], x);
  }
  std::size_t n = 0;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Vec3& x = spheres.position[i];
    const bool out = x.x() < outer[0] || x.x() > outer[1] || x.y() < outer[2] || x.y() > outer[3] ||
                     x.z() < platen_position(0) || x.z() > platen_position(1);
    n += out;
  }
  return n;
}

// ---- candidates and contacts ---------------------------------------------

bool Membranes::needs_rebuild(double max_sphere_displacement_m, double skin_m) const {
  if (!built_) return true;
  double moved2 = 0;
  for (std::size_t i = 0; i < position_.size(); ++i)
    moved2 = std::max(moved2, (position_[i] - position_at_build_[i]).squaredNorm());
  return max_sphere_displacement_m + std::sqrt(moved2) > skin_m;
}

void Membranes::build_candidates(const SphereStore& spheres, double skin_m) {
  built_ = true;
  position_at_build_ = position_;
  const std::size_t n = spheres.size();
  double r_max = 0;
  for (std::size_t i = 0; i < n; ++i) r_max = std::max(r_max, spheres.radius[i]);
  // The membrane's surface elements: the spheres (unbonded) or the ring
  // links' capsules (bonded), binned by their centre on a cubic cell grid;
  // a grain looks at the 27 cells around its own.
  const bool capsules = this->capsules();
  const std::size_t elements = capsules ? link_a_.size() : position_.size();
  double half_length = 0;  // of the longest link now
  for (std::size_t l = 0; capsules && l < elements; ++l)
    half_length = std::max(half_length, 0.5 * (position_[link_b_[l]] - position_[link_a_[l]]).norm());
  auto centre = [&](std::size_t e) {
    return capsules ? Vec3(0.5 * (position_[link_a_[e]] + position_[link_b_[e]])) : position_[e];
  };
  const double cell = radius_ + r_max + skin_m + half_length;
  auto key = [&](const Vec3& x) {
    const auto c = [&](int k) { return static_cast<std::int64_t>(std::floor(x[k] / cell)) + (1 << 20); };
    return (c(0) << 42) | (c(1) << 21) | c(2);
  };
  std::unordered_map<std::int64_t, std::vector<std::int32_t>> bins;
  for (std::size_t e = 0; e < elements; ++e) bins[key(centre(e))].push_back(static_cast<std::int32_t>(e));
  grain_.clear();
  sphere_.clear();
  sphere_offset_.assign(n + 1, 0);
  std::vector<std::int32_t> near;
  for (std::size_t i = 0; i < n; ++i) {
    near.clear();
    const Vec3& x = spheres.position[i];
    const double reach = spheres.radius[i] + radius_ + skin_m;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = bins.find(key(x + cell * Vec3(dx, dy, dz)));
          if (it == bins.end()) continue;
          for (std::int32_t e : it->second) {
            const Vec3 d = capsules ? closest_on_link(e, x).second - x : Vec3(position_[e] - x);
            if (d.squaredNorm() < reach * reach) near.push_back(e);
          }
        }
    std::sort(near.begin(), near.end());
    for (std::int32_t e : near) {
      grain_.push_back(static_cast<std::int32_t>(i));
      sphere_.push_back(e);
    }
    sphere_offset_[i + 1] = static_cast<std::int32_t>(grain_.size());
  }
  // Frictionless normal contacts keep no history: a fresh list is exact.
  active_.assign(grain_.size(), 0);
  load_.assign(grain_.size(), BoundaryLoad{});
  normal_force_.assign(grain_.size(), 0.0);
  depth_.assign(grain_.size(), 0.0);
  along_.assign(grain_.size(), 0.0);
}

// The point of link l's segment nearest to x, and its parameter t along it
// (0 at link_a, 1 at link_b).
std::pair<double, Vec3> Membranes::closest_on_link(std::size_t l, const Vec3& x) const {
  const Vec3& a = position_[link_a_[l]];
  const Vec3 e = position_[link_b_[l]] - a;
  const double t = std::clamp((x - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return {t, a + t * e};
}

// Contact stiffness of a grain of radius rg on one membrane element, a
// sphere or a ring link's capsule: the linear law's normal part, Kn =
// Ec_membrane 2 Ra Rb / (Ra + Rb). On the capsules a grain between two
// spheres meets one element at Kn (the sphere grid gave it two oblique
// sphere contacts, about 1.5 Kn at the paper's spacing) and one at a sphere
// the two capsules that end there (2 Kn; the grid about Kn).
double Membranes::contact_stiffness(double rg) const { return contact_modulus_ * 2 * rg * radius_ / (rg + radius_); }

void Membranes::evaluate_contacts(const BoundaryStepInputs& in) {
  const SphereStore& spheres = in.spheres;
  const std::size_t nc = grain_.size();
  const double r = radius_;
  const bool capsules = this->capsules();
#pragma omp parallel for schedule(static) if (nc >= in.parallel_minimum)
  for (std::size_t q = 0; q < nc; ++q) {
    const std::int32_t g = grain_[q];
    // Unbonded: the membrane sphere. Bonded: the ring link's capsule (its
    // segment swept by the spheres' radius), so a ring stretched beyond the
    // spheres' overlap opens no gap a grain can pass through; the force on
    // the capsule is shared by its two spheres by the contact's place along
    // it (the gradient of the contact's energy).
    double t = 0;
    Vec3 centre = position_[sphere_[q]];
    if (capsules) std::tie(t, centre) = closest_on_link(sphere_[q], spheres.position[g]);
    const Vec3 d = centre - spheres.position[g];
    const double rg = spheres.radius[g];
    const double dist = d.norm();
    const double overlap = rg + r - dist;
    if (overlap <= 0) {
      active_[q] = 0;
      normal_force_[q] = 0;
      depth_[q] = 0;
      continue;
    }
    const double fn = contact_stiffness(rg) * overlap;
    active_[q] = 1;
    normal_force_[q] = fn;
    along_[q] = t;
    // The contact point (mid-overlap, R - U/2 from the membrane centre
    // toward the grain) beyond the sphere's inner tip, along the outward
    // normal (a corner link's: of the face of its nearer end).
    const int f = face_[capsules ? (t < 0.5 ? link_a_[sphere_[q]] : link_b_[sphere_[q]]) : sphere_[q]];
    depth_[q] = r - (r - 0.5 * overlap) * (-inward(f) * d[normal_axis(f)] / dist);
    BoundaryLoad& out = load_[q];
    out.force_on_sphere = -fn / dist * d;  // pushes the grain away from the membrane
    out.torque_on_sphere.setZero();
    out.dissipation_slide = 0;
  }
}

std::vector<Membranes::GrainContact> Membranes::grain_contacts(const SphereStore& spheres) const {
  std::vector<GrainContact> out;
  for (std::size_t q = 0; q < grain_.size(); ++q) {
    if (!active_[q]) continue;
    const double rg = spheres.radius[grain_[q]];
    const Vec3 f = load_[q].force_on_sphere;
    const double overlap = normal_force_[q] / contact_stiffness(rg);
    out.push_back({grain_[q], f, Vec3(-(rg - 0.5 * overlap) / f.norm() * f)});
  }
  return out;
}

// ---- pressure, links, motion --------------------------------------------

void Membranes::pressure_forces(std::vector<Vec3>& out) const {
  const std::size_t n = position_.size();
  part_force_.resize(kFaces * parts_);
  for (int f = 0; f < kFaces; ++f)
    for (int p = 0; p < parts_; ++p)
      part_force_[f * parts_ + p] =
          pressure_fraction_ * pressure_ * part_vector_area(f, p) / part_count_[f * parts_ + p];
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = part_force_[face_[i] * parts_ + part_[i]];
  // The part areas do not close exactly (their edges are estimates): take
  // the mean horizontal force per sphere off every sphere, so the pressure
  // cannot push the specimen sideways (the platens are frictionless).
  for (int k = 0; k < 2; ++k) {
    const double mean = deterministic_sum(n, [&](std::size_t i) { return out[i][k]; }) / static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) out[i][k] -= mean;
  }
}

void Membranes::control(const BoundaryStepInputs& in, EnergyLedger& ledger) {
  const std::size_t n = position_.size();
  const double dt = in.dt, alpha = std::max(in.damping, kMembraneDamping);
  contact_force_.assign(n, Vec3::Zero());
  // Grains on membrane spheres, in candidate order (fixed: by grain, then sphere).
  if (!capsules()) {
    for (std::size_t q = 0; q < grain_.size(); ++q)
      if (active_[q]) contact_force_[sphere_[q]] -= load_[q].force_on_sphere;
  } else {
    for (std::size_t q = 0; q < grain_.size(); ++q) {
      if (!active_[q]) continue;
      const std::int32_t l = sphere_[q];
      contact_force_[link_a_[l]] -= (1 - along_[q]) * load_[q].force_on_sphere;
      contact_force_[link_b_[l]] -= along_[q] * load_[q].force_on_sphere;
    }
  }
  // Links: the ring law (ring_tensions: latex hoop tension plus the
  // spacing spring), along each link.
  const double k_link = contact_modulus_ * radius_;
  ring_tensions(tension_);
  for (std::size_t l = 0; l < link_a_.size(); ++l) {
    const Vec3 d = position_[link_b_[l]] - position_[link_a_[l]];
    const Vec3 f = tension_[l] / d.norm() * d;  // on a, toward b when in tension
    contact_force_[link_a_[l]] += f;
    contact_force_[link_b_[l]] -= f;
  }
  // Within a face the ring links also resist a kink: a linear spring on the
  // two spheres' offset along the face normal (zero as placed), same
  // stiffness. Without it one sphere could be pushed into the specimen
  // alone, held back only to third order by the tension-only links.
  for (std::size_t l = 0; l < link_a_.size(); ++l) {
    const int a = link_a_[l], b = link_b_[l];
    if (face_[a] != face_[b]) continue;
    const int ax = normal_axis(face_[a]);
    const double f = k_link * (position_[b][ax] - position_[a][ax]);
    contact_force_[a][ax] += f;
    contact_force_[b][ax] -= f;
  }
  // Between rows the same spring on the offset along the face normal of
  // neighbours in adjacent rows (the grid's slanted edges): a continuous
  // membrane does not open a slit between two rings; along the face normal
  // only, so it carries no hoop or axial load. (Without it, with the soft
  // latex rings, a ring was pushed out alone and a grain left between rows.)
  for (std::size_t q = 0; q < shear_a_.size(); ++q) {
    const int a = shear_a_[q], b = shear_b_[q];
    const int ax = normal_axis(face_[a]);
    const double f = k_link * (position_[b][ax] - position_[a][ax]);
    contact_force_[a][ax] += f;
    contact_force_[b][ax] -= f;
  }
  {
    double weighted = 0, total = 0;  // in candidate order: the same bits for any thread count
    for (std::size_t q = 0; q < grain_.size(); ++q) {
      weighted += normal_force_[q] * depth_[q];
      total += normal_force_[q];
    }
    contact_depth_ = total > 0 ? weighted / total : 0.0;
  }
  pressure_forces(pressure_force_);
  {
    // The force balance along each face's normal (unbalanced_force_ratio),
    // in sphere order.
    double net[kFaces] = {0, 0, 0, 0}, applied[kFaces] = {0, 0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) {
      const int f = face_[i], ax = normal_axis(f);
      net[f] += contact_force_[i][ax] + pressure_force_[i][ax];
      applied[f] += pressure_force_[i][ax];
    }
    unbalanced_ratio_ = 0;
    for (int f = 0; f < kFaces; ++f)
      unbalanced_ratio_ = std::max(unbalanced_ratio_, applied[f] != 0 ? std::abs(net[f] / applied[f]) : 0.0);
  }
  // Horizontal: local damping as the grains', kick and drift. Vertical: the
  // affine rule, z_i = z_bottom + s_i (z_top - z_bottom) at the end of the
  // step (the platens' positions there, as WallBox::advance computes them),
  // v_z from the platens' velocities; the constraint's force is what gives
  // that motion less everything else on the sphere. Work of the pressure
  // and of the constraint (force at t, mean of the half-step velocities, as
  // the walls'), and the damping's, per sphere, summed in a fixed order.
  work_.resize(n);
  damping_work_.assign(n, 0.0);
  const double zb = platen_next_position(0, dt), zt = platen_next_position(1, dt);
  const double vb = platen_velocity(0), vt = platen_velocity(1);
  const double im = 1.0 / mass_;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& fp = pressure_force_[i];
    const Vec3 f = contact_force_[i] + fp;
    const double s = height_fraction_[i];
    Vec3 fd, v_new;
    for (int k = 0; k < 2; ++k) {
      fd[k] = f[k] - alpha * sign(velocity_[i][k] + 0.5 * dt * im * f[k]) * std::abs(f[k]);
      v_new[k] = velocity_[i][k] + dt * im * fd[k];
    }
    v_new.z() = vb + s * (vt - vb);
    fd.z() = mass_ * (v_new.z() - velocity_[i].z()) / dt;  // the sphere's total vertical force
    const double constraint = fd.z() - f.z();
    const Vec3 v_mean = 0.5 * (velocity_[i] + v_new);
    work_[i] = (fp.dot(v_mean) + constraint * v_mean.z()) * dt;
    damping_work_[i] = -(fd[0] - f[0]) * v_mean[0] * dt - (fd[1] - f[1]) * v_mean[1] * dt;
    velocity_[i] = v_new;
    position_[i].x() += dt * v_new.x();
    position_[i].y() += dt * v_new.y();
    position_[i].z() = zb + s * (zt - zb);
    force_[i] = fd;
  }
  ledger.boundary_work += deterministic_sum(n, [&](std::size_t i) { return work_[i]; });
  // The hoop energy the end of the seating released (end_seating), counted
  // in own_elastic_energy() until now: taken out as the boundary's work.
  ledger.boundary_work -= released_energy_;
  released_energy_ = 0;
  if (in.track_energy) ledger.damping += deterministic_sum(n, [&](std::size_t i) { return damping_work_[i]; });
}

// ---- bookkeeping ---------------------------------------------------------

std::size_t Membranes::contact_count() const {
  std::size_t c = 0;
  for (auto a : active_) c += a;
  return c;
}

void Membranes::contact_elastic_energies(const SphereStore& spheres, const AnyContactLaw&,
                                         std::vector<ContactElasticEnergy>& out) const {
  out.assign(grain_.size(), ContactElasticEnergy{0, 0, 0, 0});
  for (std::size_t q = 0; q < grain_.size(); ++q) {
    if (!active_[q]) continue;
    out[q].normal = 0.5 * normal_force_[q] * normal_force_[q] / contact_stiffness(spheres.radius[grain_[q]]);
  }
}

// The ring law. Per ring j with placed link lengths a_l (sum A_j), lengths
// l_l now (sum L_j): the latex hoop part, tension only,
//   T_hoop = E_m t_m b max(0, L_j / P_j - 1),  energy 1/2 E_m t_m b P_j max(0, L_j / P_j - 1)^2,
// P_j the hoop reference perimeter; the spacing part, linear both ways,
//   T_l = k_s (eps_l - mean_j), eps_l = l_l / a_l - 1, mean_j = L_j / A_j - 1,
//   energy 1/2 k_s sum_l a_l (eps_l - mean_j)^2,
// k_s = Ec_membrane r x the ring's mean placed link length (the stiffness of
// the former tension-only links). sum_l a_l (eps_l - mean_j) = 0: the spacing
// part adds nothing to the ring's length-weighted tension, and both parts
// are functions of the positions now, so a load cycle returns the forces it
// started from (no ratchet).
void Membranes::ring_tensions(std::vector<double>& out) const {
  const std::size_t nl = link_a_.size();
  out.resize(nl);
  ring_length_.assign(rows_, 0.0);
  for (std::size_t l = 0; l < nl; ++l) {
    out[l] = (position_[link_b_[l]] - position_[link_a_[l]]).norm();
    ring_length_[link_ring_[l]] += out[l];
  }
  const double k_link = contact_modulus_ * radius_, hoop = latex_hoop_stiffness_N();
  for (std::size_t l = 0; l < nl; ++l) {
    const int j = link_ring_[l];
    const double k_s = kSpacingStiffness * k_link * ring_rest_sum_[j] / ring_links_[j];
    const double mean = ring_length_[j] / ring_rest_sum_[j] - 1;
    out[l] = hoop * std::max(0.0, ring_length_[j] / hoop_reference_[j] - 1) + k_s * (out[l] / link_rest_[l] - 1 - mean);
  }
}

// The latex hoop energy of ring j at its length of the last ring_tensions().
double Membranes::ring_hoop_energy_J(int j) const {
  const double strain = std::max(0.0, ring_length_[j] / hoop_reference_[j] - 1);
  return 0.5 * latex_hoop_stiffness_N() * hoop_reference_[j] * strain * strain;
}

void Membranes::end_seating() {
  seating_ = false;
  if (link_a_.empty()) return;
  std::vector<double> t;
  ring_tensions(t);  // fills ring_length_
  for (int j = 0; j < rows_; ++j) {
    released_energy_ += ring_hoop_energy_J(j);
    hoop_reference_[j] = ring_length_[j];
  }
}

double Membranes::hoop_stress_Pa(int axis) const {
  if (link_a_.empty()) return 0;
  std::vector<double> t;
  ring_tensions(t);
  const double k_link = contact_modulus_ * radius_;
  double sum = 0;  // Love's sum: (force on a) * branch along axis, in link order
  for (std::size_t l = 0; l < link_a_.size(); ++l) {
    const int a = link_a_[l], b = link_b_[l];
    const Vec3 d = position_[b] - position_[a];
    sum += t[l] * d[axis] * d[axis] / d.norm();
    if (face_[a] == face_[b] && normal_axis(face_[a]) == axis) sum += k_link * d[axis] * d[axis];  // the kink spring
  }
  for (std::size_t q = 0; q < shear_a_.size(); ++q) {  // the shear springs between rows
    const int a = shear_a_[q], b = shear_b_[q];
    if (normal_axis(face_[a]) != axis) continue;
    const double d = position_[b][axis] - position_[a][axis];
    sum += k_link * d * d;
  }
  // Love's sum is the ring's virial: for a ring at rest it is the net
  // outward force on each of the two faces across `axis` times the distance
  // of their sphere centres. Over that distance and the faces' area (volume
  // over the enclosed width) it is the confinement the links add at the
  // grains' contact surface: 2T/(b L), not the Love average over V, which is
  // (1 + about 2r/L) higher (the ring lies outside the surface it confines).
  double centre[2] = {0, 0};
  int count[2] = {0, 0};
  for (std::size_t i = 0; i < position_.size(); ++i)
    if (normal_axis(face_[i]) == axis) centre[face_[i] % 2] += position_[i][axis], ++count[face_[i] % 2];
  const double lever = centre[1] / count[1] - centre[0] / count[0];
  const auto b = bounds_m();
  return sum / lever * (b[1][axis] - b[0][axis]) / enclosed_volume_m3();
}

double Membranes::own_elastic_energy() const {
  const double k = contact_modulus_ * radius_;
  double e = released_energy_;
  if (!link_a_.empty()) {
    std::vector<double> t;
    ring_tensions(t);  // fills ring_length_
    for (int j = 0; j < rows_; ++j) e += ring_hoop_energy_J(j);
  }
  for (std::size_t l = 0; l < link_a_.size(); ++l) {
    const int j = link_ring_[l];
    const double k_s = kSpacingStiffness * k * ring_rest_sum_[j] / ring_links_[j];
    const double dev = (position_[link_b_[l]] - position_[link_a_[l]]).norm() / link_rest_[l] - 1 -
                       (ring_length_[j] / ring_rest_sum_[j] - 1);
    e += 0.5 * k_s * link_rest_[l] * dev * dev;
    const int a = link_a_[l], b = link_b_[l];
    if (face_[a] == face_[b]) {  // the kink spring
      const double offset = position_[b][normal_axis(face_[a])] - position_[a][normal_axis(face_[a])];
      e += 0.5 * k * offset * offset;
    }
  }
  for (std::size_t q = 0; q < shear_a_.size(); ++q) {  // the shear springs between rows
    const int ax = normal_axis(face_[shear_a_[q]]);
    const double offset = position_[shear_b_[q]][ax] - position_[shear_a_[q]][ax];
    e += 0.5 * k * offset * offset;
  }
  return e;
}

double Membranes::own_kinetic_energy(double dt) const {
  // 1/2 m v(t - dt/2) . v(t + dt/2), as the grains' (Simulation::kinetic_energy_of).
  double e = 0;
  for (std::size_t i = 0; i < velocity_.size(); ++i) {
    const Vec3 before = velocity_[i] - dt / mass_ * force_[i];
    e += 0.5 * mass_ * velocity_[i].dot(before);
  }
  return e;
}

std::string Membranes::overlap_violation(const SphereStore& spheres, const AnyContactLaw&,
                                         double max_overlap_fraction) const {
  for (std::size_t q = 0; q < grain_.size(); ++q) {
    if (!active_[q]) continue;
    const double k = contact_stiffness(spheres.radius[grain_[q]]);
    // Of the membrane sphere's radius, twice the grains' fraction: at 0.01 of
    // their stiffness one membrane sphere's share of sigma_c alone overlaps a
    // smallest grain by half to two thirds of the grain's radius (the paper's
    // SM grains: 0.84 mm of 1.25 mm), more where two spheres press one grain.
    if (normal_force_[q] / k <= 2 * max_overlap_fraction * radius_) continue;
    const std::int32_t e = sphere_[q];
    return "body " + std::to_string(grain_[q]) + " penetrates " +
           (!capsules()
                ? "membrane sphere " + std::to_string(e)
                : "the membrane between spheres " + std::to_string(link_a_[e]) + " and " + std::to_string(link_b_[e])) +
           " beyond the overlap limit";
  }
  return "";
}

}  // namespace triax
