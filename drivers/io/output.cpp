#include "io/output.hpp"
#include "io/zone_columns.hpp"

#include "io/h5io.hpp"
#include "io/io_error.hpp"

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace crush {

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    errno = 0;
    std::ofstream o(tmp, std::ios::binary);
    if (!o) throw output_error("cannot create", tmp, errno);
    o << text;
    o.flush();
    if (!o) {
      const int err = errno;
      o.close();
      std::remove(tmp.c_str());
      throw output_error("cannot write", tmp, err);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw output_error("cannot rename to " + path + ":", tmp, err);
  }
}

ZoneFields gather_zone_fields(const Problem& P) {
  const Mesh& m = P.mesh;
  const ZoneState& zs = P.zs;
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_x);
  auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_y);
  auto hu = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_u);
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_v);
  auto zn = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_nodes);
  auto reg = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_region);
  auto rho = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_rho);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_p);
  auto e = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_e);
  auto cs = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_cs);
  auto q = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_q);
  auto chi = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_chi);
  auto it = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_iters);
  ZoneFields f;
  const int nz = m.num_zones;
  f.cx.resize(nz), f.cy.resize(nz), f.u.resize(nz), f.v.resize(nz);
  f.rho.resize(nz), f.p.resize(nz), f.e.resize(nz), f.cs.resize(nz), f.q.resize(nz), f.region.resize(nz);
  f.chi.resize(nz), f.iters.resize(nz), f.cs_eq.resize(nz);
  auto mat = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_mat);
  auto hsxx = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_sxx);
  auto hsyy = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_syy);
  auto hsxy = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_sxy);
  auto heps = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_eps_p);
  auto hwp = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_wp);
  auto hlag = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_chi_lag);
  f.wp.resize(nz), f.chi_lag.resize(nz);
  f.sxx.resize(nz), f.syy.resize(nz), f.sxy.resize(nz), f.eps_p.resize(nz), f.sigma_xx.resize(nz);
  for (int z = 0; z < nz; ++z) {
    double cx = 0, cy = 0, u = 0, v = 0;
    for (int k = 0; k < 4; ++k) {
      const int n = zn(z, k);
      cx += 0.25 * hx(n), cy += 0.25 * hy(n), u += 0.25 * hu(n), v += 0.25 * hv(n);
    }
    f.cx[z] = cx, f.cy[z] = cy, f.u[z] = u, f.v[z] = v;
    f.rho[z] = rho(z), f.p[z] = p(z), f.e[z] = e(z), f.cs[z] = cs(z), f.q[z] = q(z), f.region[z] = reg(z);
    f.chi[z] = chi(z), f.iters[z] = it(z);
    // equilibrium sound speed (differs from cs, the frozen one used for dt, in porous zones)
    const MaterialResult mr = material_update(P.materials[mat(z)], rho(z), e(z), chi(z));
    f.cs_eq[z] = std::sqrt(mr.cs2_eq);
    f.sxx[z] = hsxx(z), f.syy[z] = hsyy(z), f.sxy[z] = hsxy(z), f.eps_p[z] = heps(z), f.wp[z] = hwp(z);
    f.chi_lag[z] = hlag(z);
    f.sigma_xx[z] = -(p(z) + q(z)) + hsxx(z);  // longitudinal stress, tension positive
  }
  return f;
}

void write_final_zones_csv(const std::string& path, const Problem& P) {
  const ZoneFields f = gather_zone_fields(P);
  const std::vector<ZoneColumn>& cols = zone_columns();
  std::string s;
  for (size_t c = 0; c < cols.size(); ++c) s += (c ? "," : "") + std::string(cols[c].name);
  s += "\n";
  char b[64];
  for (size_t z = 0; z < f.rho.size(); ++z) {
    for (size_t c = 0; c < cols.size(); ++c) {
      if (c) s += ',';
      const ZoneColumn& k = cols[c];
      switch (k.kind) {
        case ZoneColumn::kIndex: std::snprintf(b, sizeof b, "%zu", z); s += b; break;
        case ZoneColumn::kRegionName: s += P.region_names[f.region[z]]; break;
        case ZoneColumn::kReal: std::snprintf(b, sizeof b, "%.17g", (f.*k.real)[z]); s += b; break;
        case ZoneColumn::kInt: std::snprintf(b, sizeof b, "%d", (f.*k.integer)[z]); s += b; break;
      }
    }
    s += '\n';
  }
  write_file_atomic(path, s);
}

void write_gauges_csv(const std::string& path, const Problem& P, const GaugeHistory& g) {
  std::string s = "time";
  for (const auto& G : P.gauges) s += "," + G.name + "_u," + G.name + "_v";
  s += "\n";
  char b[64];
  for (size_t i = 0; i < g.t.size(); ++i) {
    std::snprintf(b, sizeof b, "%.17g", g.t[i]);
    s += b;
    for (size_t k = 0; k < P.gauges.size(); ++k) {
      std::snprintf(b, sizeof b, ",%.17g,%.17g", g.u[k][i], g.v[k][i]);
      s += b;
    }
    s += "\n";
  }
  write_file_atomic(path, s);
}

namespace {
// What a snapshot holds besides coordinates and connectivity: the registry fields with a snapshot
// name (fields.hpp) whose model the problem has (chi without a porous material, the stresses
// without strength are not written), the velocity as one vector, the region, material and body
// ids as integers, and sigma_xx. The XDMF index lists the same, with their units.
struct SnapField {
  std::string name;
  Entity entity;
  std::string units;
  enum Kind { kScalar, kInt, kVector } kind = kScalar;
};

std::vector<SnapField> snapshot_fields(const Problem& P) {
  bool porous = false, relaxing = false, strength = false;
  for (const Material& m : P.materials) {
    porous |= m.porous.type != kPorousNone;
    relaxing |= m.porous.type != kPorousNone && m.porous.tau > 0.0;
    strength |= m.strength.type != kYieldNone;
  }
  std::vector<SnapField> v;
  v.push_back({"velocity", Entity::Node, "cm/us", SnapField::kVector});
  for (const FieldInfo& fi : field_table()) {
    const std::string n = fi.snap;
    if (n.empty() || n == "node_u" || n == "node_v") continue;  // the velocity is the vector above
    if (n == "chi" && !porous) continue;
    if (n == "chi_lag" && !relaxing) continue;
    if ((n == "s_xx" || n == "s_yy" || n == "s_xy" || n == "s_zz" || n == "eps_p") && !strength) continue;
    v.push_back({n, fi.entity, fi.units, SnapField::kScalar});
  }
  for (const char* d : {"region", "material", "body"}) v.push_back({d, Entity::Zone, "", SnapField::kInt});
  v.push_back({"sigma_xx", Entity::Zone, "Mbar", SnapField::kScalar});
  return v;
}

// "0 flyer; 1 face; ..." (the names of the ids a snapshot's region or material field holds)
std::string id_names(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? "; " : "") + std::to_string(i) + " " + names[i];
  return s;
}

std::string xml_escape(const std::string& in) {
  std::string o;
  for (const char c : in) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

template <class V>
std::vector<double> host_doubles(const V& view) {
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), view);
  return std::vector<double>(h.data(), h.data() + h.extent(0));
}
}  // namespace

void SnapshotWriter::write(const Problem& Pc, double t, int cycle) {
  Problem& P = const_cast<Problem&>(Pc);  // the field visitors take non-const views; nothing is modified
  if (!snaps_.empty() && snaps_.back().t == t) return;  // this state is written (the final one at a snapshot time)
  char name[64];
  std::snprintf(name, sizeof name, "snap_%05d.h5", count());
  const std::string path = dir_ + "/" + name;
  const Mesh& m = P.mesh;
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_x);
  auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_y);
  auto hu = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_u);
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_v);
  auto zn = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_nodes);
  const int nn = m.num_nodes, nz = m.num_zones;
  std::vector<double> xy(2 * static_cast<size_t>(nn)), vel(3 * static_cast<size_t>(nn));
  for (int n = 0; n < nn; ++n) xy[2 * n] = hx(n), xy[2 * n + 1] = hy(n), vel[3 * n] = hu(n), vel[3 * n + 1] = hv(n), vel[3 * n + 2] = 0.0;
  std::vector<int> conn(4 * static_cast<size_t>(nz));
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) conn[4 * z + k] = zn(z, k);

  const std::vector<SnapField> fields = snapshot_fields(P);
  std::set<std::string> wanted;
  std::string units = "coordinates cm\n";
  for (const SnapField& f : fields) wanted.insert(f.name), units += f.name + " " + (f.units.empty() ? "-" : f.units) + "\n";
  H5Out h(path);
  h.reals("coordinates", xy.data(), nn, 2);
  h.ints("connectivity", conn.data(), nz, 4);
  h.reals("velocity", vel.data(), nn, 3);
  auto put = [&](const FieldInfo& fi, const auto& v) {
    if (fi.snap[0] != '\0' && wanted.count(fi.snap)) h.reals(fi.snap, host_doubles(v));
  };
  for_each_field(static_cast<NodeState&>(P.mesh), put);
  for_each_field(static_cast<CornerState&>(P.mesh), put);
  for_each_field(P.zs, put);
  const ZoneFields f = gather_zone_fields(P);  // the derived fields
  h.ints("region", f.region);
  {
    auto zm = Kokkos::create_mirror_view_and_copy(HostSpace(), P.zs.zone_mat);
    h.ints("material", std::vector<int>(zm.data(), zm.data() + nz));
    auto zb = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_body);
    h.ints("body", std::vector<int>(zb.data(), zb.data() + nz));  // each grain its own id (ParaView: colour by body)
  }
  h.reals("sigma_xx", f.sigma_xx);
  h.text("region_names", id_names(P.region_names));
  h.text("material_names", id_names(P.material_names));
  h.text("units", units);
  h.real("time", t);
  const int cc = cycle;
  h.ints("cycle", &cc, 1);
  h.commit();
  snaps_.push_back({t, name, nn, nz});
  append_xdmf(P);
}

namespace {
const char* const kXdmfHead =
    "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    "  <Grid Name=\"crush\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
const char* const kXdmfTail = "  </Grid>\n </Domain>\n</Xdmf>\n";

std::string xdmf_entry(const SnapshotWriter::Snap& s, const std::vector<SnapField>& fields, const Problem& P) {
  std::ostringstream o;
  o.precision(17);
  o << "   <Grid Name=\"mesh\" GridType=\"Uniform\">\n"
    << "    <Time Value=\"" << s.t << "\"/>\n"
    << "    <Information Name=\"units\" Value=\"cm, g, us; pressure and stress Mbar, velocity cm/us, specific energy "
       "Mbar cm^3/g\"/>\n"
    << "    <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << s.nz << "\">\n"
    << "     <DataItem Dimensions=\"" << s.nz << " 4\" NumberType=\"Int\" Format=\"HDF\">" << s.file
    << ":/connectivity</DataItem>\n    </Topology>\n"
    << "    <Geometry GeometryType=\"XY\">\n"
    << "     <DataItem Dimensions=\"" << s.nn << " 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
    << s.file << ":/coordinates</DataItem>\n    </Geometry>\n";
  for (const SnapField& a : fields) {
    const bool node = a.entity == Entity::Node;
    const bool vec = a.kind == SnapField::kVector, integer = a.kind == SnapField::kInt;
    o << "    <Attribute Name=\"" << a.name << "\" AttributeType=\"" << (vec ? "Vector" : "Scalar") << "\" Center=\""
      << (node ? "Node" : "Cell") << "\">\n";
    if (!a.units.empty()) o << "     <Information Name=\"units\" Value=\"" << a.units << "\"/>\n";
    if (a.name == "region") o << "     <Information Name=\"names\" Value=\"" << xml_escape(id_names(P.region_names)) << "\"/>\n";
    if (a.name == "material")
      o << "     <Information Name=\"names\" Value=\"" << xml_escape(id_names(P.material_names)) << "\"/>\n";
    o << "     <DataItem Dimensions=\"" << (node ? s.nn : s.nz) << (vec ? " 3" : "") << "\" NumberType=\""
      << (integer ? "Int" : "Float") << "\" Precision=\"" << (integer ? 4 : 8) << "\" Format=\"HDF\">" << s.file << ":/"
      << a.name << "</DataItem>\n    </Attribute>\n";
  }
  o << "   </Grid>\n";
  return o.str();
}
}  // namespace

// The whole index, written atomically (the first snapshot, and after a restart).
void SnapshotWriter::write_xdmf(const Problem& P) const {
  const std::vector<SnapField> fields = snapshot_fields(P);
  std::string o = kXdmfHead;
  for (const auto& s : snaps_) o += xdmf_entry(s, fields, P);
  o += kXdmfTail;
  write_file_atomic(dir_ + "/fields.xdmf", o);
}

// One more snapshot: its entry is written over the closing tags, which follow it again, so the
// index is not rewritten whole at every snapshot (O(N^2) bytes over a run). Anything unexpected
// at the end of the file (edited, cut short): the whole index is written instead.
void SnapshotWriter::append_xdmf(const Problem& P) const {
  const std::string path = dir_ + "/fields.xdmf";
  const std::string tail = kXdmfTail;
  if (snaps_.size() > 1) {
    if (FILE* f = std::fopen(path.c_str(), "r+b")) {
      std::string end(tail.size(), '\0');
      const bool ok = std::fseek(f, -static_cast<long>(tail.size()), SEEK_END) == 0 &&
                      std::fread(&end[0], 1, end.size(), f) == end.size() && end == tail &&
                      std::fseek(f, -static_cast<long>(tail.size()), SEEK_END) == 0;
      if (ok) {
        const std::string add = xdmf_entry(snaps_.back(), snapshot_fields(P), P) + tail;
        const bool wrote = std::fwrite(add.data(), 1, add.size(), f) == add.size() && std::fflush(f) == 0;
        std::fclose(f);
        if (wrote) return;
      } else {
        std::fclose(f);
      }
    }
  }
  write_xdmf(P);
}

}  // namespace crush
