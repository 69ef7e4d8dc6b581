// The membranes in the files: their state group /state/membranes (one table
// of fields, as io/state_file walks it), their snapshot datasets and XDMF
// grid. The physics is in membranes.cpp.
#include <cmath>

#include "membranes.hpp"

namespace triax {

namespace {

enum MembraneRows { kMembraneSphere, kLink, kRing };
const std::vector<RowKind> kMembraneRows = {{"membrane sphere", -1}, {"link", -1}, {"ring", -1}};

const std::vector<Field<MembraneState>>& membrane_fields() {
  using M = MembraneState;
  static const std::vector<Field<M>> table = {
      vectors("position", "m", kMembraneSphere, &M::position, Check::coordinate),
      vectors("velocity", "m/s", kMembraneSphere, &M::velocity),
      vectors("force", "N", kMembraneSphere, &M::force),
      values("face", "", kMembraneSphere, &M::face),
      values("part", "", kMembraneSphere, &M::part),
      values("row", "", kMembraneSphere, &M::row),
      values("column_end", "", kMembraneSphere, &M::column_end),
      values("link_a", "", kLink, &M::link_a),
      values("link_b", "", kLink, &M::link_b),
      values("link_rest", "m", kLink, &M::link_rest_m),
      // older files (clamped membranes) have none: from the heights (Membranes::restore)
      values("height_fraction", "1", kMembraneSphere, &M::height_fraction, Check::none, "the membranes' seating"),
      // written before the latex hoop law: its defaults (Membranes::restore)
      values("hoop_reference", "m", kRing, &M::hoop_reference_m, Check::none, "the latex hoop law"),
  };
  return table;
}

const std::vector<Attribute<MembraneState>>& membrane_attributes() {
  using M = MembraneState;
  static const std::vector<Attribute<M>> table = {
      scalar("radius_m", &M::radius_m, 0, true),
      scalar("mass_kg", &M::mass_kg, 0, true),
      scalar("contact_modulus_Pa", &M::contact_modulus_Pa),
      scalar("confining_pressure_Pa", &M::confining_pressure_Pa),
      scalar("pressure_parts", &M::pressure_parts, 1),
      scalar("rows", &M::rows, 2),
      // older files (clamped membranes) have neither: seated, full pressure
      scalar("seating", &M::seating, 0, false, "the membranes' seating"),
      scalar("pressure_fraction", &M::pressure_fraction, -HUGE_VAL, false, "the membranes' seating"),
      scalar("contact_depth_m", &M::contact_depth_m, -HUGE_VAL, false, "the membranes' seating"),
      scalar("latex_modulus_Pa", &M::latex_modulus_Pa, 0, true, "the latex hoop law"),
      scalar("latex_thickness_m", &M::latex_thickness_m, 0, true, "the latex hoop law"),
      scalar("ring_band_m", &M::ring_band_m, 0, false, "the latex hoop law"),
      scalar("released_energy_J", &M::released_energy_J, -HUGE_VAL, false, "the latex hoop law"),
  };
  return table;
}

// What the tables cannot say: indices between fields ("" or what is wrong).
std::string check_membranes(const MembraneState& m) {
  for (std::size_t i = 0; i < m.position.size(); ++i)
    if (m.face[i] < 0 || m.face[i] > 3 || m.part[i] < 0 || m.part[i] >= m.pressure_parts || m.row[i] < 0 ||
        m.row[i] >= m.rows)
      return "sphere " + std::to_string(i) + " has a face, part or row out of range";
  for (std::size_t l = 0; l < m.link_a.size(); ++l)
    if (m.link_a[l] < 0 || m.link_b[l] < 0 || static_cast<std::size_t>(m.link_a[l]) >= m.position.size() ||
        static_cast<std::size_t>(m.link_b[l]) >= m.position.size())
      return "link " + std::to_string(l) + " names a sphere out of range";
  if (!m.hoop_reference_m.empty() && m.hoop_reference_m.size() != static_cast<std::size_t>(m.rows))
    return "hoop_reference has " + std::to_string(m.hoop_reference_m.size()) + " rings, not the " +
           std::to_string(m.rows) + " rows";
  return "";
}

}  // namespace

const BoundaryKind& membranes_kind() {
  static const BoundaryKind kind = {
      "membranes",
      erased_table<MembraneState>(kMembraneRows, membrane_fields(), membrane_attributes(), check_membranes),
      [] { return std::unique_ptr<Boundary>(new Membranes()); },
      // figure 28 draws them (figures/sm_panels.py)
      {{"membrane_nodes", "m", 3, false}, {"membrane_side", "", 1, true}, {"membrane_faces", "", 3, true}},
      {"membrane_radius"},
      // their spheres' centres as the nodes of the grid's triangles, with the
      // face each belongs to
      {{"membranes", "Triangle", "membrane_faces", 3, "membrane_nodes", {{{"side", "membrane_side"}}}}},
  };
  return kind;
}

StateRecord Membranes::save_state() const { return record_of(state(), membrane_fields(), membrane_attributes()); }

void Membranes::restore_state(const StateRecord& record) {
  MembraneState st;
  put_record(st, record, membrane_fields(), membrane_attributes());
  st.placed = true;
  restore(st);
}

BoundarySnapshot Membranes::snapshot() const {
  BoundarySnapshot s{&membranes_kind(), {}, {radius_m()}};
  std::vector<double> nodes;
  for (const Vec3& x : positions()) nodes.insert(nodes.end(), {x[0], x[1], x[2]});
  const std::vector<std::int64_t> triangle = triangles();
  s.datasets = {nodes, std::vector<double>(faces().begin(), faces().end()),
                std::vector<double>(triangle.begin(), triangle.end())};
  return s;
}

}  // namespace triax
