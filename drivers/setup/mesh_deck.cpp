#include "setup/mesh_deck.hpp"

#include <unistd.h>

#include <fstream>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "setup/assembler.hpp"
#include "setup/mesh_gen.hpp"
#include "setup/packing.hpp"

namespace crush {

namespace {

// Memory a mesh of `zones` zones will take, refused before anything is allocated when it exceeds
// what the machine has available (MemAvailable) or the cap CRUSH_MAX_MEMORY_GB: a typo in nx must
// not take the machine. ~700 B a zone: the state fields (fields.hpp: 25 zone, 12 corner and ~12
// node doubles a zone), the mesh, the host copy the setup builds and the snapshot buffers.
constexpr double kBytesPerZone = 700.0;
double available_bytes() {
  double avail = 0.0;
  std::ifstream mi("/proc/meminfo");
  std::string key;
  double kb = 0.0;
  std::string unit;
  while (mi >> key >> kb >> unit)
    if (key == "MemAvailable:") avail = kb * 1024.0;
  if (const char* cap = std::getenv("CRUSH_MAX_MEMORY_GB")) {
    const double c = std::atof(cap) * 1073741824.0;
    if (c > 0.0 && (avail <= 0.0 || c < avail)) avail = c;
  }
  return avail;
}
void mesh_budget(const DeckNode& at, const std::string& key, double zones) {
  const double need = zones * kBytesPerZone, avail = available_bytes();
  if (avail > 0.0 && need > avail) {
    char b[256];
    std::snprintf(b, sizeof b, "%.3g zones need ~%.3g GB (~%.0f B a zone), more than the %.3g GB available%s",
                  zones, need / 1073741824.0, kBytesPerZone, avail / 1073741824.0,
                  std::getenv("CRUSH_MAX_MEMORY_GB") ? " (CRUSH_MAX_MEMORY_GB)" : " on this machine");
    at.fail(key, b);
  }
}

std::string list_names(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

int region_index(const Problem& P, const DeckNode& n, const std::string& key) {
  const std::string reg = n.str(key);
  const int ri = static_cast<int>(std::find(P.region_names.begin(), P.region_names.end(), reg) - P.region_names.begin());
  if (ri == static_cast<int>(P.region_names.size())) n.fail(key, "unknown region '" + reg + "' (regions: " + list_names(P.region_names) + ")");
  return ri;
}

std::string deck_relative(const std::string& path, const std::string& deck_file) {
  const std::filesystem::path dp(deck_file);
  if (std::filesystem::path(path).is_relative() && dp.has_parent_path() && std::filesystem::exists(dp))
    return (dp.parent_path() / path).string();
  return path;
}

namespace {

// A placements file: one copy per line, "x, y[, angle]" (cm, cm, degrees); '#' starts a comment and
// a first line that is not numeric is a header. Relative paths are relative to the deck's folder.
// A data file a deck names: a regular file of at most 64 MB (not /dev/zero, a FIFO or a 50 GB
// file without newlines), else the key's error.
void check_data_file(const DeckNode& piece, const std::string& key, const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) return;  // the reader's "cannot open" names it
  if (!std::filesystem::is_regular_file(st)) piece.fail(key, "'" + path + "' is not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > (64ull << 20))
    piece.fail(key, "'" + path + "' is " + std::to_string(size >> 20) + " MB: a data file is at most 64 MB");
}

std::vector<Placement> read_placements_file(const DeckNode& piece, const std::string& deck_file) {
  const std::string path = deck_relative(piece.str("placements_file"), deck_file);
  check_data_file(piece, "placements_file", path);
  std::ifstream in(path);
  if (!in) piece.fail("placements_file", "cannot open '" + path + "'");
  std::vector<Placement> v;
  int line_no = 0;
  bool first_content = true;  // the first line with content may be a header
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    std::istringstream ls(line);
    std::vector<double> vals;
    std::string tok;
    bool bad = false;
    while (ls >> tok) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(x)) bad = true;
      vals.push_back(x);
    }
    if (vals.empty()) continue;
    const bool header_allowed = first_content;
    first_content = false;
    if (bad && header_allowed) continue;  // a header line
    if (bad || vals.size() < 2 || vals.size() > 3)
      throw DeckError(path + ":" + std::to_string(line_no) + ": placement must be 'x, y' or 'x, y, angle' (numbers), "
                      "named by " + piece.where("placements_file"));
    v.push_back({vals[0], vals[1], vals.size() == 3 ? vals[2] : 0.0});
  }
  if (v.empty()) piece.fail("placements_file", "'" + path + "' holds no placements");
  return v;
}

// A `crush pack` packing.csv: id,x,y,angle,side[,coordination] (cm, radians) -> placements (degrees)
// and the grains' side (one for all: the file must agree with itself).
std::string tok_of(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::vector<Placement> read_packing_file(const DeckNode& piece, const std::string& key, std::string path,
                                         const std::string& deck_file, double& side) {
  path = deck_relative(path, deck_file);
  check_data_file(piece, key, path);
  std::ifstream in(path);
  if (!in) piece.fail(key, "cannot open '" + path + "' (make it with `crush pack SPEC --out DIR`)");
  std::vector<Placement> v;
  std::string line;
  int line_no = 0;
  side = 0.0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    // the header crush pack writes; a file without it starts with its first grain (that grain was
    // dropped when line 1 was skipped unconditionally)
    if (line_no == 1 && line.rfind("id,", 0) == 0) continue;
    std::stringstream ls(line);
    std::vector<double> f;
    for (std::string tok; std::getline(ls, tok, ',');) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || !std::isfinite(x))
        throw DeckError(path + ":" + std::to_string(line_no) + ": not a packing.csv row (id,x,y,angle,side), named by " +
                        piece.where(key));
      f.push_back(x);
    }
    if (f.size() < 5)
      throw DeckError(path + ":" + std::to_string(line_no) + ": not a packing.csv row (id,x,y,angle,side), named by " +
                      piece.where(key));
    if (!(f[4] > 0.0))
      throw DeckError(path + ":" + std::to_string(line_no) + ": a grain's side must be positive (got " + tok_of(f[4]) +
                      "), named by " + piece.where(key));
    if (side > 0.0 && std::fabs(f[4] - side) > 1e-12 * side)
      throw DeckError(path + ":" + std::to_string(line_no) + ": grains of different sides in one packing");
    side = f[4];
    v.push_back({f[1], f[2], f[3] * 180.0 / M_PI});
  }
  if (v.empty()) piece.fail(key, "'" + path + "' holds no grains");
  return v;
}

// A packing made at setup once, then reused from <deck folder>/.crush_cache/packing_<hash>/ (the
// hash of every spec value and the engine). Returns the packing.csv path. Only ever creates that
// folder; nothing of the user's is touched. A spec that cannot be packed fails `node`'s `key`.
std::string cached_packing(const PackSpec& spec, const DeckNode& node, const std::string& key,
                           const std::string& what, const std::string& deck_file) {
  const std::filesystem::path dp(deck_file);
  const std::filesystem::path base = dp.has_parent_path() && std::filesystem::exists(dp) ? dp.parent_path() : ".";
  char b[512];
  std::snprintf(b, sizeof b, "%.17g %.17g %.17g %d %.17g %.17g %.17g %.17g %.17g %u %d crush-pack-2", spec.length,
                spec.width, spec.grain, spec.area_equivalent ? 1 : 0, spec.porosity, spec.friction, spec.restitution,
                spec.press, spec.contact_gap, spec.seed, spec.max_steps);
  unsigned long long h = 1469598103934665603ull;
  for (const char* c = b; *c; ++c) h = (h ^ static_cast<unsigned char>(*c)) * 1099511628211ull;
  char hex[24];
  std::snprintf(hex, sizeof hex, "%016llx", h);
  namespace fs = std::filesystem;
  const std::string pre = key == "packing" ? std::string() : what + ": ";  // an inline packing: fail() names it
  // The cache: <deck folder>/.crush_cache, or where that folder is not writable
  // $XDG_CACHE_HOME/crush (~/.cache/crush). Nothing in it is followed through a symlink, and an
  // entry is used only when packing.csv matches the checksum crush wrote beside it; anything else
  // is packed again (the entry is crush's own: it replaces it).
  auto fnv_of_file = [](const fs::path& f, std::string& out) {
    std::ifstream in(f, std::ios::binary);
    if (!in) return false;
    unsigned long long x = 1469598103934665603ull;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
      for (std::streamsize i = 0; i < in.gcount(); ++i) x = (x ^ static_cast<unsigned char>(buf[i])) * 1099511628211ull;
      if (!in) break;
    }
    char hx[24];
    std::snprintf(hx, sizeof hx, "%016llx", x);
    out = hx;
    return true;
  };
  auto no_link = [&](const fs::path& p) {
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(p, ec)))
      node.fail(key, pre + p.string() + " is a symbolic link: crush does not follow links in its packing cache "
                                                "(remove it; crush makes the folder itself)");
  };
  fs::path root = base / ".crush_cache";
  {
    std::error_code ec;
    no_link(root);
    fs::create_directories(root, ec);
    if (ec || access(root.c_str(), W_OK) != 0) {  // a read-only deck folder: the user's own cache
      const char* xdg = std::getenv("XDG_CACHE_HOME");
      const char* home = std::getenv("HOME");
      const fs::path alt = xdg && *xdg ? fs::path(xdg) / "crush" : fs::path(home && *home ? home : "/tmp") / ".cache" / "crush";
      no_link(alt);
      fs::create_directories(alt, ec);
      if (ec)
        node.fail(key, pre + "no folder to cache the packing in: " + root.string() + " and " + alt.string() +
                           " cannot be made (" + ec.message() + ")");
      root = alt;
    }
  }
  const fs::path dir = root / (std::string("packing_") + hex);
  const std::string csv = (dir / "packing.csv").string();
  no_link(dir);
  if (fs::exists(dir / "packing.csv")) {
    no_link(dir / "packing.csv");
    std::string want, got;
    std::ifstream sf(dir / "packing.csv.fnv1a");
    if (sf >> want && fnv_of_file(dir / "packing.csv", got) && got == want) return csv;
    std::fprintf(stderr, "[crush] the cached packing in %s does not match its checksum (edited or cut short): "
                         "packing it again\n", dir.string().c_str());
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::fprintf(stderr, "[crush] packing %s (cached in %s)\n", what.c_str(), dir.string().c_str());
  PackResult r;
  try {
    r = pack_grains(spec);
  } catch (const std::invalid_argument& e) {
    node.fail(key, pre + e.what());
  }
  std::fprintf(stderr, "[crush] packed %zu grains, 2D porosity %.4f (target %.4f), %.1f s\n", r.grains.size(),
               r.porosity, r.target, r.wall_seconds);
  // staged under a name of this process's own, so two runs packing at once never write into one folder
  const fs::path tmp = dir.string() + ".partial." + std::to_string(getpid());
  no_link(tmp);
  {
    std::error_code ec;
    fs::remove_all(tmp, ec);  // this pid's staging folder from an earlier crash
  }
  fs::create_directories(tmp);
  write_packing(r, spec, tmp.string());
  {
    std::string sum;
    if (fnv_of_file(tmp / "packing.csv", sum)) {
      std::ofstream o(tmp / "packing.csv.fnv1a");
      o << sum << "\n";
    }
  }
  std::error_code ec;
  fs::rename(tmp, dir, ec);  // another process may have made it meanwhile: then keep theirs
  if (ec) fs::remove_all(tmp);
  return csv;
}

std::string cached_packing_of_spec_file(const DeckNode& piece, const std::string& deck_file) {
  const std::string spec_path = deck_relative(piece.str("packing_spec"), deck_file);
  PackSpec spec;
  try {
    spec = read_pack_spec(spec_path);
  } catch (const DeckError& e) {
    piece.fail("packing_spec", e.what());
  }
  return cached_packing(spec, piece, "packing_spec", spec_path, deck_file);
}

// An inline packing spec (mesh.layers.stack[].packing): the keys of a `crush pack` spec file but the
// width, which is the layers' width.
PackSpec inline_pack_spec(const DeckNode& k, double width) {
  PackSpec s;
  s.length = k.real("length");
  s.width = width;
  s.grain = k.real("grain");
  s.area_equivalent = k.pick<bool>("equivalent", {{"area", true}, {"side", false}});
  if (k.has("porosity") && k.has("porosity_3d")) k.fail("porosity_3d", "give porosity (2D) or porosity_3d, not both");
  s.porosity = k.real("porosity");
  if (k.has("porosity_3d")) {
    const auto r3 = k.reals("range_3d"), r2 = k.reals("range_2d");
    if (r3.size() != 2 || !(r3[0] < r3[1])) k.fail("range_3d", "must be [min, max], min < max");
    if (r2.size() != 2 || !(r2[0] < r2[1])) k.fail("range_2d", "must be [min, max], min < max");
    s.porosity = porosity_2d_from_3d(k.real("porosity_3d"), r3[0], r3[1], r2[0], r2[1]);
    if (!(s.porosity > 0 && s.porosity < 1)) k.fail("porosity_3d", "maps to a 2D porosity outside (0, 1)");
  }
  s.friction = k.real("friction");
  s.restitution = k.real("restitution");
  s.press = k.real("press");
  s.contact_gap = k.real("contact_gap");
  s.seed = static_cast<unsigned>(k.integer("seed"));
  s.max_steps = k.integer("max_steps");
  return s;
}

// A rectangle piece of nx x ny zones centred on its origin (its node sets xmin xmax ymin ymax).
HostMesh rectangle(int region, double L, double H, int nx, int ny) {
  BlockSpec bs;
  bs.name = "block", bs.region = region, bs.length = L, bs.nx = nx, bs.body = 0;
  HostMesh m = generate_blocks({bs}, H, ny, -0.5 * L, -0.5 * H, 0.0);
  for (const char* drop : {"block.xmin", "block.xmax"}) m.node_sets.erase(drop), m.node_set_normal.erase(drop);
  m.body_names.clear();
  return m;
}

// mesh.assembly: pieces (a shape, a region) placed any number of times.
std::vector<Piece> assembly_pieces(const DeckNode& a, const Problem& P, const std::string& deck_file) {
  std::vector<Piece> pieces;
  std::set<std::string> names;
  double total = 0.0;  // zones of the assembled mesh so far
  for (const auto& pn : a.child("pieces").list()) {
    Piece pc;
    pc.name = pn.str("name");
    if (!names.insert(pc.name).second) pn.fail("name", "duplicate piece name '" + pc.name + "'");
    const int region = region_index(P, pn, "region");
    const DeckNode r = pn.child("rectangle");
    std::vector<Placement> packed;
    double side = 0.0;
    if (pn.has("packing_file") && pn.has("packing_spec"))
      pn.fail("packing_spec", "give packing_file or packing_spec, not both");
    if (pn.has("packing_file")) packed = read_packing_file(pn, "packing_file", pn.str("packing_file"), deck_file, side);
    if (pn.has("packing_spec")) {
      const std::string csv = cached_packing_of_spec_file(pn, deck_file);
      packed = read_packing_file(pn, "packing_spec", csv, "", side);
    }
    if (!r.has("length") && side <= 0.0) r.fail("length", "missing required key (x extent)");
    if (!r.has("height") && side <= 0.0) r.fail("height", "missing required key (y extent)");
    const double L = r.has("length") ? r.real("length") : side, H = r.has("height") ? r.real("height") : side;
    // centred on the piece's origin, so a placement's angle turns it about its centre
    mesh_budget(r, "ny", static_cast<double>(r.integer("nx")) * r.integer("ny"));
    pc.mesh = rectangle(region, L, H, r.integer("nx"), r.integer("ny"));
    for (const auto& pl : pn.child("placements").list())
      pc.at.push_back({pl.real("x"), pl.real("y"), pl.real("angle")});
    if (pn.has("placements_file")) {
      const auto f = read_placements_file(pn, deck_file);
      pc.at.insert(pc.at.end(), f.begin(), f.end());
    }
    pc.at.insert(pc.at.end(), packed.begin(), packed.end());
    if (pc.at.empty()) pn.fail("placements", "the piece has no placements (placements, placements_file or packing_file)");
    // the whole mesh, every copy of every piece so far, before it is assembled
    total += static_cast<double>(r.integer("nx")) * r.integer("ny") * static_cast<double>(pc.at.size());
    mesh_budget(pn, "placements", total);
    pieces.push_back(std::move(pc));
  }
  if (pieces.empty()) a.fail("pieces", "needs at least one piece");
  return pieces;
}

// mesh.layers: bodies stacked along x with a common width, each a rectangle of zones or a packed
// layer of grains, `gap` apart, optionally between two fixed side walls (frictionless walls through
// contact: the grains' symmetry planes). Node sets: every layer's <name>.xmin ... (grains:
// <name>[i].xmin ...), ymin / ymax (every rectangle layer's nodes on y = 0 / y = width), walls.
struct LayerInfo {
  double x0 = 0.0, x1 = 0.0;  // x extent
  bool grains = false;
};
std::vector<Piece> layer_pieces(const DeckNode& L, const Problem& P, const std::string& deck_file,
                                std::vector<LayerInfo>& info) {
  const double W = L.real("width"), gap = L.real("gap");
  double x = L.real("x0");
  double total = 0.0;  // zones of the layers so far
  std::vector<Piece> pieces;
  std::set<std::string> names;
  for (const auto& ln : L.child("stack").list()) {
    Piece pc;
    pc.name = ln.str("name");
    if (!names.insert(pc.name).second) ln.fail("name", "duplicate layer name '" + pc.name + "'");
    const int region = region_index(P, ln, "region");
    LayerInfo li;
    li.x0 = x;
    const bool packed = ln.has("packing") || ln.has("packing_file");
    if (packed) {
      if (ln.has("packing") && ln.has("packing_file")) ln.fail("packing_file", "give packing or packing_file, not both");
      if (ln.has("length")) ln.fail("length", "a packed layer's length is its packing's (packing.length)");
      const Material& M = P.materials[P.region_material[region]];
      if (M.strength.type == kYieldNone)
        ln.fail("region", "the grains' material '" + P.material_names[P.region_material[region]] +
                              "' has no strength: a grain must be elastic-plastic (materials.<name>.strength)");
      double side = 0.0, length = 0.0;
      std::string csv;
      if (ln.has("packing")) {
        const PackSpec spec = inline_pack_spec(ln.child("packing"), W);
        csv = cached_packing(spec, ln, "packing", ln.where("packing"), deck_file);
        length = spec.length;
      } else {
        csv = deck_relative(ln.str("packing_file"), deck_file);
        length = ln.real("packing_length");
      }
      std::vector<Placement> at = read_packing_file(ln, ln.has("packing") ? "packing" : "packing_file", csv, "", side);
      for (size_t i = 0; i < at.size(); ++i) {  // every grain's centre in its box [0, length] x [0, width]
        const double s = 0.5 * side;
        if (at[i].x < -s || at[i].x > length + s || at[i].y < -s || at[i].y > W + s)
          ln.fail(ln.has("packing") ? "packing" : "packing_file",
                  "'" + csv + "' grain " + std::to_string(i) + " (counting from 0) at (" + tok_of(at[i].x) +
                      ", " + tok_of(at[i].y) + ") is outside its box [0, " + tok_of(length) + "] x [0, " + tok_of(W) + "]");
      }
      for (auto& a : at) a.x += x;  // the packing's floor x = 0 on the layer's start
      const int n = ln.integer("zones_per_side");
      total += static_cast<double>(n) * n * static_cast<double>(at.size());
      mesh_budget(ln, "zones_per_side", total);  // every grain's zones and every layer's so far
      pc.mesh = rectangle(region, side, side, n, n);
      pc.at = std::move(at);
      li.x1 = x + length;
      li.grains = true;
    } else {
      if (!ln.has("length")) ln.fail("length", "missing required key (the layer's length along x)");
      const double len = ln.real("length"), h = ln.real("zone");
      const double fx = std::max(1.0, std::round(len / h)), fy = std::max(1.0, std::round(W / h));
      total += fx * fy;
      mesh_budget(ln, "zone", total);  // before a count that may not fit an int is taken as one
      const int nx = static_cast<int>(fx), ny = static_cast<int>(fy);
      pc.mesh = rectangle(region, len, W, nx, ny);
      pc.at = {Placement{x + 0.5 * len, 0.5 * W, 0.0}};
      li.x1 = x + len;
    }
    info.push_back(li);
    x = li.x1 + gap;
    pieces.push_back(std::move(pc));
  }
  if (pieces.empty()) L.fail("stack", "needs at least one layer");
  const DeckNode w = L.child("side_walls");
  if (w.valid()) {
    double g0 = 1e300, g1 = -1e300;  // the walls span the grain layers, and `overhang` beyond
    for (const auto& li : info)
      if (li.grains) g0 = std::min(g0, li.x0), g1 = std::max(g1, li.x1);
    if (g0 > g1) w.fail("", "side walls need a packed layer to hold");
    const double t = w.real("thickness"), h = w.real("zone");
    const double a = g0 - w.real("overhang"), b = g1 + w.real("overhang"), len = b - a;
    const double fx = std::max(1.0, std::round(len / h)), fy = std::max(1.0, std::round(t / h));
    total += 2.0 * fx * fy;
    mesh_budget(w, "zone", total);
    const int nx = static_cast<int>(fx), ny = static_cast<int>(fy);
    const int region = region_index(P, w, "region");
    for (const char* side : {"wall_low", "wall_high"}) {
      Piece pc;
      pc.name = side;
      pc.mesh = rectangle(region, len, t, nx, ny);
      const double y = side[5] == 'l' ? -gap - 0.5 * t : W + gap + 0.5 * t;
      pc.at = {Placement{0.5 * (a + b), y, 0.0}};
      pieces.push_back(std::move(pc));
    }
  }
  return pieces;
}

// The layers' union node sets: ymin / ymax of the rectangle layers, and the walls' every node.
void layer_sets(HostMesh& hm, const DeckNode& L, const std::vector<LayerInfo>& info) {
  std::vector<int> lo, hi, walls;
  size_t i = 0;
  for (const auto& ln : L.child("stack").list()) {
    if (!info[i++].grains) {
      const std::string n = ln.str("name");
      lo.insert(lo.end(), hm.node_sets[n + ".ymin"].begin(), hm.node_sets[n + ".ymin"].end());
      hi.insert(hi.end(), hm.node_sets[n + ".ymax"].begin(), hm.node_sets[n + ".ymax"].end());
    }
  }
  for (const char* side : {"wall_low", "wall_high"}) {  // every node of the wall bodies
    auto it = hm.body_names.find(side);
    if (it == hm.body_names.end()) continue;
    for (int n = 0; n < hm.num_nodes(); ++n)
      if (std::find(it->second.begin(), it->second.end(), hm.node_body[n]) != it->second.end()) walls.push_back(n);
  }
  std::sort(walls.begin(), walls.end());
  walls.erase(std::unique(walls.begin(), walls.end()), walls.end());
  hm.node_sets["ymin"] = lo;
  hm.node_set_normal["ymin"] = {0.0, -1.0};
  hm.node_sets["ymax"] = hi;
  hm.node_set_normal["ymax"] = {0.0, 1.0};
  if (!walls.empty()) hm.node_sets["walls"] = walls;
}

}  // namespace

// The host mesh from whichever generator the deck names, through the assembler.
HostMesh build_host_mesh(const DeckNode& root, const Problem& P, const std::string& deck_file) {
  const DeckNode mesh = root.child("mesh");
  const std::string gen = mesh.only_key();
  std::vector<Piece> pieces;
  if (gen == "blocks") {
    const DeckNode b = mesh.child("blocks");
    std::vector<BlockSpec> blocks;
    std::set<std::string> names;
    for (const auto& s : b.child("stack").list()) {
      BlockSpec bs;
      bs.name = s.str("name");
      if (!names.insert(bs.name).second) s.fail("name", "duplicate block name '" + bs.name + "'");
      bs.region = region_index(P, s, "region");
      bs.length = s.real("length");
      bs.nx = s.integer("nx");
      bs.body = s.integer("body");
      for (const auto& band : s.child("bands").list()) bs.bands.emplace_back(band.real("y_min"), region_index(P, band, "region"));
      blocks.push_back(bs);
    }
    if (blocks.empty()) b.fail("stack", "needs at least one block");
    double nxs = 0.0;
    for (const auto& bs : blocks) nxs += bs.nx;
    mesh_budget(b, "ny", nxs * b.integer("ny"));
    if (b.pick<bool>("interfaces", {{"glued", true}, {"contact", false}}))
      for (auto& bs : blocks) bs.body = 0;  // one body: every block shares its interface nodes
    pieces.push_back({"blocks",
                      generate_blocks(blocks, b.real("height"), b.integer("ny"), b.real("x0"), b.real("y0"),
                                      b.real("saltzman_skew")),
                      {Placement{}}, true});
  } else if (gen == "polar") {
    const DeckNode p = mesh.child("polar");
    if (p.real("r_inner") >= p.real("radius")) p.fail("r_inner", "the inner radius must be below the outer radius");
    mesh_budget(p, "ntheta", static_cast<double>(p.integer("nr")) * p.integer("ntheta"));
    pieces.push_back({"polar",
                      generate_polar(p.real("radius"), p.integer("nr"), p.integer("ntheta"), p.real("angle"),
                                     region_index(P, p, "region"), p.real("r_inner")),
                      {Placement{}}, true});
  } else if (gen == "assembly") {
    pieces = assembly_pieces(mesh.child("assembly"), P, deck_file);
  } else if (gen == "layers") {
    std::vector<LayerInfo> info;
    const DeckNode L = mesh.child("layers");
    HostMesh hm = assemble(layer_pieces(L, P, deck_file, info));
    layer_sets(hm, L, info);
    for (const auto& li : info)
      if (li.grains && !root.has("contact"))
        L.fail("stack", "a packed layer's grains need the deck's `contact` section (without it they pass through "
                        "each other and the plates): add `contact: {}`");
    return hm;
  } else {
    mesh.fail(gen, "unknown mesh generator '" + gen + "' (this crush has blocks, polar, assembly, layers)");
  }
  return assemble(pieces);
}

}  // namespace crush
