#include "xdmf.hpp"

#include <filesystem>
#include <fstream>

namespace triax {

std::string write_snapshot_xdmf(const std::string& h5_path, const TriaxialDriver& test) {
  namespace fs = std::filesystem;
  const fs::path h5(h5_path);
  const fs::path xdmf = fs::path(h5).replace_extension(".xdmf");
  const std::string file = h5.filename().string();  // relative: the two travel together
  const fs::path tmp = xdmf.string() + ".tmp";
  {
    std::ofstream o(tmp);
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    const auto& snaps = test.snapshots();
    for (std::size_t k = 0; k < snaps.size(); ++k) {
      const Snapshot& s = snaps[k];
      const std::size_t n = s.position.size();
      const std::string g = file + ":/snapshots/" + std::to_string(k) + "/";
      auto item = [&](const std::string& name, int components) {
        o << "     <DataItem Dimensions=\"" << n << (components > 1 ? " " + std::to_string(components) : "")
          << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << g << name << "</DataItem>\n";
      };
      o << "   <Grid Name=\"eps1=" << s.eps1 << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << s.eps1 << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">\n";
      item("position", 3);
      o << "    </Geometry>\n    <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      item("radius", 1);
      o << "    </Attribute>\n    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
      item("velocity", 3);
      o << "    </Attribute>\n";
      if (!s.displacement_fluctuation.empty()) {
        o << "    <Attribute Name=\"displacement_fluctuation\" AttributeType=\"Vector\" Center=\"Node\">\n";
        item("displacement_fluctuation", 3);
        o << "    </Attribute>\n";
      }
      o << "   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
    if (!o) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, xdmf);
  return xdmf.string();
}

}  // namespace triax
