#include "setup/assembler.hpp"

#include <cmath>
#include <stdexcept>

namespace crush {

HostMesh assemble(const std::vector<Piece>& pieces) {
  HostMesh out;
  out.num_bodies = 0;
  for (const Piece& p : pieces) {
    const HostMesh& m = p.mesh;
    if (static_cast<int>(m.zone_nodes.size()) != 4 * m.num_zones() || m.y.size() != m.x.size())
      throw std::runtime_error("assembler: piece '" + p.name + "' is not a consistent quad mesh");
    for (size_t i = 0; i < p.at.size(); ++i) {
      const Placement& pl = p.at[i];
      const int node0 = out.num_nodes(), body0 = out.num_bodies;
      // the identity placement copies the coordinates untouched (bit for bit, signed zeros included)
      const bool identity = pl.x == 0.0 && pl.y == 0.0 && pl.angle_deg == 0.0;
      const double th = pl.angle_deg * M_PI / 180.0, c = std::cos(th), s = std::sin(th);
      for (int n = 0; n < m.num_nodes(); ++n) {
        const double x = m.x[n], y = m.y[n];
        out.x.push_back(identity ? x : pl.x + (c * x - s * y));
        out.y.push_back(identity ? y : pl.y + (s * x + c * y));
        out.node_body.push_back(body0 + (m.node_body.empty() ? 0 : m.node_body[n]));
      }
      for (int z = 0; z < m.num_zones(); ++z) {
        for (int k = 0; k < 4; ++k) out.zone_nodes.push_back(node0 + m.zone_nodes[4 * z + k]);
        out.zone_region.push_back(m.zone_region[z]);
        out.zone_body.push_back(body0 + (m.zone_body.empty() ? 0 : m.zone_body[z]));
      }
      out.num_bodies += m.num_bodies;
      const std::string prefix =
          p.keep_names ? "" : (p.at.size() == 1 ? p.name + "." : p.name + "[" + std::to_string(i) + "].");
      for (const auto& [name, nodes] : m.node_sets) {
        std::vector<int>& dst = out.node_sets[prefix + name];
        if (!dst.empty()) throw std::runtime_error("assembler: node set '" + prefix + name + "' named twice");
        for (int n : nodes) dst.push_back(node0 + n);
      }
      if (p.keep_names) {
        for (const auto& [name, bodies] : m.body_names)
          for (int b : bodies) out.body_names[name].push_back(body0 + b);
      } else {
        for (int b = 0; b < m.num_bodies; ++b) {
          out.body_names[p.name].push_back(body0 + b);
          if (p.at.size() > 1) out.body_names[p.name + "[" + std::to_string(i) + "]"].push_back(body0 + b);
        }
      }
      for (const auto& [name, nrm] : m.node_set_normal)
        out.node_set_normal[prefix + name] =
            identity ? nrm : std::make_pair(c * nrm.first - s * nrm.second, s * nrm.first + c * nrm.second);
    }
  }
  return out;
}

}  // namespace crush
