#include "xdmf.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "../scene/output_paths.hpp"

namespace triax {

namespace {

// One snapshot as ParaView shows it: a spatial collection of
//   spheres        points with radius, velocity, angular velocity, orientation
//                  (quaternion: orientation_w, orientation_xyz), cluster id (cluster scenes) and the
//                  displacement fluctuation (where recorded);
//   contacts       the contact network, one line between the centres of each
//                  touching pair, with its normal and shear force (cell data);
//   wall_contacts  the sphere-wall contact points with their forces;
//   each boundary's own grids (Boundary::kind: the membranes' triangles);
//   walls          the box the walls enclose, one hexahedron.
// Every array is a dataset of the result file (HyperSlabs pick the pair rows
// and the wall rows of the snapshot's contact datasets, which hold the pairs
// first), except the box's eight corners, written here from box_min/box_max.
class SnapshotWriter {
 public:
  SnapshotWriter(std::ostream& o, const std::string& group) : o_(o), g_(group) {}

  // An HDF dataset of `rows` x `cols` (cols 0: one-dimensional).
  std::string hdf(const std::string& name, std::size_t rows, std::size_t cols, bool integer = false) const {
    std::ostringstream s;
    s << "<DataItem Dimensions=\"" << rows;
    if (cols > 0) s << " " << cols;
    s << "\" NumberType=\"" << (integer ? "Int" : "Float") << "\" Precision=\"8\" Format=\"HDF\">" << g_ << name
      << "</DataItem>";
    return s.str();
  }
  // Rows [first, first + count) and columns [col, col + col_count) of a
  // `rows` x `cols` dataset.
  std::string slab(const std::string& name, std::size_t rows, std::size_t cols, std::size_t first, std::size_t count,
                   std::size_t col, std::size_t col_count, bool integer = false) const {
    std::ostringstream s;
    s << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << count << " " << col_count << "\">"
      << "<DataItem Dimensions=\"3 2\" Format=\"XML\">" << first << " " << col << " 1 1 " << count << " " << col_count
      << "</DataItem>" << hdf(name, rows, cols, integer) << "</DataItem>";
    return s.str();
  }
  std::string rows(const std::string& name, std::size_t rows, std::size_t cols, std::size_t first, std::size_t count,
                   bool integer = false) const {
    return slab(name, rows, cols, first, count, 0, cols, integer);
  }
  void attribute(const std::string& name, const char* type, const char* center, const std::string& item) {
    o_ << "     <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"" << center << "\">"
       << item << "</Attribute>\n";
  }

 private:
  std::ostream& o_;
  std::string g_;
};

void write_snapshot_grids(std::ostream& o, const Snapshot& s, const std::string& group) {
  SnapshotWriter w(o, group);
  const std::size_t n = s.position.size();
  const std::size_t contacts = s.contact_bodies.size() / 2;
  std::size_t pairs = 0;  // the pair rows come first; a wall's index is negative
  while (pairs < contacts && s.contact_bodies[2 * pairs + 1] >= 0) ++pairs;
  const std::string geometry = "<Geometry GeometryType=\"XYZ\">" + w.hdf("position", n, 3) + "</Geometry>";

  o << "    <Grid Name=\"spheres\" GridType=\"Uniform\">\n"
    << "     <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n     " << geometry << "\n";
  w.attribute("radius", "Scalar", "Node", w.hdf("radius", n, 0));
  w.attribute("velocity", "Vector", "Node", w.hdf("velocity", n, 3));
  w.attribute("angular_velocity", "Vector", "Node", w.hdf("angular_velocity", n, 3));
  // The quaternion (w, x, y, z) as a scalar and a vector: ParaView reads no
  // four-component point attribute from XDMF.
  w.attribute("orientation_w", "Scalar", "Node", w.slab("orientation", n, 4, 0, n, 0, 1));
  w.attribute("orientation_xyz", "Vector", "Node", w.slab("orientation", n, 4, 0, n, 1, 3));
  if (!s.cluster.empty()) w.attribute("cluster", "Scalar", "Node", w.hdf("cluster", n, 1, true));
  if (!s.displacement_fluctuation.empty())
    w.attribute("displacement_fluctuation", "Vector", "Node", w.hdf("displacement_fluctuation", n, 3));
  o << "    </Grid>\n";

  if (pairs > 0) {
    o << "    <Grid Name=\"contacts\" GridType=\"Uniform\">\n"
      << "     <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << pairs << "\">"
      << w.rows("contact_bodies", contacts, 2, 0, pairs, true) << "</Topology>\n     " << geometry << "\n";
    w.attribute("normal_force", "Vector", "Cell", w.rows("contact_normal_force", contacts, 3, 0, pairs));
    w.attribute("shear_force", "Vector", "Cell", w.rows("contact_shear_force", contacts, 3, 0, pairs));
    o << "    </Grid>\n";
  }
  if (contacts > pairs) {
    const std::size_t walls = contacts - pairs;
    o << "    <Grid Name=\"wall_contacts\" GridType=\"Uniform\">\n"
      << "     <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << walls << "\"/>\n"
      << "     <Geometry GeometryType=\"XYZ\">" << w.rows("contact_point", contacts, 3, pairs, walls)
      << "</Geometry>\n";
    w.attribute("normal_force", "Vector", "Node", w.rows("contact_normal_force", contacts, 3, pairs, walls));
    w.attribute("shear_force", "Vector", "Node", w.rows("contact_shear_force", contacts, 3, pairs, walls));
    o << "    </Grid>\n";
  }

  // Each boundary's own grids, from its snapshot datasets.
  for (const BoundarySnapshot& b : s.boundaries)
    for (const XdmfGrid& x : b.kind->xdmf_grids) {
      const auto rows = [&](const char* name) {
        const auto& d = b.kind->snapshot_datasets;
        for (std::size_t k = 0; k < d.size(); ++k)
          if (std::string(d[k].name) == name) return b.datasets[k].size() / static_cast<std::size_t>(d[k].width);
        throw std::logic_error(std::string("XDMF grid ") + x.name + ": no snapshot dataset " + name);
      };
      const std::size_t nodes = rows(x.nodes), elements = rows(x.elements);
      o << "    <Grid Name=\"" << x.name << "\" GridType=\"Uniform\">\n"
        << "     <Topology TopologyType=\"" << x.topology << "\" NumberOfElements=\"" << elements << "\">"
        << w.hdf(x.elements, elements, x.nodes_per_element, true) << "</Topology>\n"
        << "     <Geometry GeometryType=\"XYZ\">" << w.hdf(x.nodes, nodes, 3) << "</Geometry>\n";
      for (const auto& [label, dataset] : x.node_scalars)
        w.attribute(label, "Scalar", "Node", w.hdf(dataset, rows(dataset), 1, true));
      o << "    </Grid>\n";
    }

  // The box: corners in VTK's hexahedron order (bottom face, then top).
  const Vec3 &lo = s.box_min, &hi = s.box_max;
  o << "    <Grid Name=\"walls\" GridType=\"Uniform\">\n"
    << "     <Topology TopologyType=\"Hexahedron\" NumberOfElements=\"1\">"
    << "<DataItem Dimensions=\"1 8\" NumberType=\"Int\" Format=\"XML\">0 1 2 3 4 5 6 7</DataItem></Topology>\n"
    << "     <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"8 3\" Format=\"XML\">";
  std::ostringstream corners;
  corners.precision(17);                  // the box as the result file holds it
  for (int c : {0, 1, 3, 2, 4, 5, 7, 6})  // bit 0: x, bit 1: y, bit 2: z
    corners << (c & 1 ? hi.x() : lo.x()) << " " << (c & 2 ? hi.y() : lo.y()) << " " << (c & 4 ? hi.z() : lo.z()) << " ";
  o << corners.str() << "</DataItem></Geometry>\n    </Grid>\n";
}

}  // namespace

std::string write_snapshot_xdmf(const std::string& h5_path, const TriaxialDriver& test) {
  namespace fs = std::filesystem;
  const fs::path h5(h5_path);
  const fs::path xdmf = fs::path(h5).replace_extension(".xdmf");
  const std::string file = h5.filename().string();  // relative: the two travel together
  const fs::path tmp = xdmf.string() + ".tmp";
  claim_temporary(tmp.string());
  {
    std::ofstream o(tmp);
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    const auto& snaps = test.snapshots();
    for (std::size_t k = 0; k < snaps.size(); ++k) {
      const Snapshot& s = snaps[k];
      o << "   <Grid Name=\"eps1=" << s.eps1 << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "    <Time Value=\"" << s.eps1 << "\"/>\n";
      write_snapshot_grids(o, s, file + ":/snapshots/" + std::to_string(k) + "/");
      o << "   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
    if (!o) throw std::runtime_error("cannot write " + tmp.string());
  }
  check_replaceable(xdmf.string());
  fs::rename(tmp, xdmf);
  return xdmf.string();
}

}  // namespace triax
