// crush: deck loading, --set overrides and validation against the schema.
#include "deck/deck.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace crush {

namespace {

std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

std::string parent_of(const std::string& p) {
  if (p.size() >= 2 && p.compare(p.size() - 2, 2, "[]") == 0) return p.substr(0, p.size() - 2);
  const auto dot = p.rfind('.');
  const auto br = p.rfind("[]");
  if (dot == std::string::npos && br == std::string::npos) return "";
  if (br != std::string::npos && (dot == std::string::npos || br + 2 > dot)) return p.substr(0, br + 2);
  return p.substr(0, dot);
}

std::string last_of(const std::string& p) {
  const auto dot = p.rfind('.');
  const auto br = p.rfind("[]");
  size_t start = 0;
  if (dot != std::string::npos) start = dot + 1;
  if (br != std::string::npos && br + 2 > start) start = br + 2;
  return p.substr(start);
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> d(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t prev = d[0];
    d[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

std::vector<const KeySpec*> children_of(const std::string& spath) {
  std::vector<const KeySpec*> out;
  for (const auto& s : deck_schema())
    if (parent_of(s.path) == spath && s.path != spath) out.push_back(&s);
  return out;
}

std::string type_name(KeyType t) {
  switch (t) {
    case KeyType::Section: return "section";
    case KeyType::Named: return "map of named sections";
    case KeyType::List: return "list of sections";
    case KeyType::Real: return "real";
    case KeyType::Int: return "integer";
    case KeyType::Bool: return "bool";
    case KeyType::String: return "string";
    case KeyType::Enum: return "choice";
    case KeyType::RealList: return "list of reals";
  }
  return "?";
}

std::string fmt_num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string range_text(const KeySpec& s) {
  const bool has_lo = s.lo > -1e299, has_hi = s.hi < 1e299;
  if (!has_lo && !has_hi) return "";
  std::string r = (has_lo ? (s.lo_open ? "(" : "[") + fmt_num(s.lo) : std::string("(-inf"));
  r += ", ";
  r += has_hi ? fmt_num(s.hi) + (s.hi_open ? ")" : "]") : std::string("inf)");
  return r;
}

bool in_range(const KeySpec& s, double v) {
  if (s.lo_open ? !(v > s.lo) : !(v >= s.lo)) return false;
  if (s.hi_open ? !(v < s.hi) : !(v <= s.hi)) return false;
  return true;
}

bool parse_real(const YAML::Node& n, double& v) {
  if (!n.IsScalar()) return false;
  const std::string t = n.Scalar();
  if (t.empty()) return false;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}

}  // namespace

const KeySpec* find_spec(const std::string& schema_path) {
  for (const auto& s : deck_schema())
    if (s.path == schema_path) return &s;
  return nullptr;
}

// ------------------------------------------------------------------------------------------
Deck Deck::load(const std::string& file, const std::vector<std::string>& overrides, bool allow_new) {
  // a deck is a regular file of at most kMaxDeckBytes: `crush check /dev/zero` must not read forever
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) throw DeckError(file + ": cannot open deck file: no such file");
  if (fs::is_directory(st)) throw DeckError(file + ": is a directory, not a deck file");
  if (!fs::is_regular_file(st)) throw DeckError(file + ": not a regular file (a device, pipe or socket is not a deck)");
  const auto size = fs::file_size(file, ec);
  if (!ec && size > kMaxDeckBytes)
    throw DeckError(file + ": " + std::to_string(size) + " bytes: larger than a deck may be (" +
                    std::to_string(kMaxDeckBytes >> 20) + " MB)");
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DeckError(file + ": cannot open deck file: " + std::string(errno ? std::strerror(errno) : "unreadable"));
  std::string text(static_cast<size_t>(ec ? 0 : size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (in.bad()) throw DeckError(file + ": cannot read deck file");
  return from_string(text, file, overrides, allow_new);
}

namespace {
const char* const kPlainNameRule =
    " (letters, digits, '_' and '-', starting with a letter or '_', at most 64: names become CSV columns, file "
    "names and node-set prefixes)";
}  // namespace

size_t utf8_invalid_at(const std::string& s) {
  size_t i = 0;
  const size_t n = s.size();
  while (i < n) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || i + len > n) return i;
    unsigned cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    for (size_t k = 1; k < len; ++k) {
      const unsigned char t = static_cast<unsigned char>(s[i + k]);
      if ((t >> 6) != 0x2) return i;
      cp = (cp << 6) | (t & 0x3F);
    }
    // overlong forms, surrogates and code points past U+10FFFF are not UTF-8 either
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      return i;
    i += len;
  }
  return std::string::npos;
}

namespace {
// a byte as the messages name it: 0x0A
std::string hex_byte(char c) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%02X", static_cast<unsigned char>(c));
  return b;
}

// a deck is UTF-8 text: anything else would reach summary.json and the CSVs as bytes no reader takes
void require_utf8(const std::string& text, const std::string& where) {
  const size_t at = utf8_invalid_at(text);
  if (at == std::string::npos) return;
  size_t line = 1, col = 1;
  for (size_t i = 0; i < at; ++i) text[i] == '\n' ? (++line, col = 1) : ++col;
  throw DeckError(where + ":" + std::to_string(line) + ":" + std::to_string(col) + ": malformed text: byte " +
                  hex_byte(text[at]) + " is not UTF-8 (a deck is UTF-8 text: save it so, or write the character in ASCII)");
}
}  // namespace

bool plain_name(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(s[0])) return false;
  for (char c : s)
    if (!alpha(c) && !(c >= '0' && c <= '9') && c != '-') return false;
  return true;
}

Deck Deck::from_string(const std::string& text, const std::string& name,
                       const std::vector<std::string>& overrides, bool allow_new) {
  require_utf8(text, name);
  for (const auto& o : overrides) require_utf8(o, "--set " + o.substr(0, o.find('=')));
  Deck d;
  d.file_ = name;
  d.text_ = text;
  try {
    d.root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream o;
    o << name << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": malformed YAML: " << e.msg;
    throw DeckError(o.str());
  }
  if (!d.root_.IsDefined() || d.root_.IsNull()) throw DeckError(name + ":1:1: the deck is empty");
  if (!d.root_.IsMap()) throw DeckError(name + ":1:1: the deck must be a map of sections (key: value)");
  d.allow_new_ = allow_new;
  for (const auto& o : overrides) d.apply_override(o);
  d.validate();
  return d;
}

namespace {
// how many places of the tree hold node n (more than one: a YAML anchor and its aliases)
int holders(const YAML::Node& root, const YAML::Node& n) {
  int k = 0;
  std::vector<YAML::Node> todo{root};
  while (!todo.empty()) {
    const YAML::Node cur = todo.back();
    todo.pop_back();
    if (cur.IsMap()) {
      for (const auto& kv : cur) {
        if (kv.second.is(n)) ++k;
        if (kv.second.IsMap() || kv.second.IsSequence()) todo.push_back(kv.second);
      }
    } else if (cur.IsSequence()) {
      for (const auto& e : cur) {
        if (e.is(n)) ++k;
        if (e.IsMap() || e.IsSequence()) todo.push_back(e);
      }
    }
  }
  return k;
}
}  // namespace

// An override must not reach through a YAML alias: yaml-cpp shares the anchor's node among its
// aliases, so editing one copy would silently edit every copy.
void Deck::refuse_shared(const std::string& a, const YAML::Node& n, const std::string& dpath) const {
  if ((n.IsMap() || n.IsSequence() || n.IsScalar()) && holders(root_, n) > 1) {
    const YAML::Mark m = n.Mark();
    throw DeckError("--set " + a + ": '" + dpath + "' is a YAML anchor shared with its aliases (" + file_ +
                    (m.line >= 0 ? ":" + std::to_string(m.line + 1) : std::string()) +
                    "): editing it would change every copy; write the copies out in the deck, or edit the anchor there");
  }
}

void Deck::apply_override(const std::string& a) {
  const auto eq = a.find('=');
  if (eq == std::string::npos || eq == 0)
    throw DeckError("--set " + a + ": expected key.path=value");
  const std::string path = a.substr(0, eq), value = a.substr(eq + 1);
  std::vector<std::string> comps;
  std::stringstream ps(path);
  // a list element by index is `list.0` or, as the deck's messages write it, `list[0]`
  for (std::string c; std::getline(ps, c, '.');) {
    if (c.empty()) throw DeckError("--set " + a + ": empty component in key path");
    const auto open = c.find('[');
    if (open == std::string::npos) {
      if (c.find(']') != std::string::npos) throw DeckError("--set " + a + ": ']' without '[' in '" + c + "'");
      comps.push_back(c);
      continue;
    }
    if (open == 0) throw DeckError("--set " + a + ": '" + c + "' has no key before '['");
    comps.push_back(c.substr(0, open));
    for (size_t i = open; i < c.size();) {
      const auto close = c.find(']', i);
      if (c[i] != '[' || close == std::string::npos || close == i + 1)
        throw DeckError("--set " + a + ": '" + c + "': expected key[index]");
      comps.push_back(c.substr(i + 1, close - i - 1));
      i = close + 1;
    }
  }
  YAML::Node val;
  try {
    val = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw DeckError("--set " + a + ": value is not valid YAML: " + e.msg);
  }
  YAML::Node cur = root_;
  std::string dpath, spath;  // the display path and the schema path ("materials.*", "gauges[]")
  for (size_t i = 0; i < comps.size(); ++i) {
    const std::string& c = comps[i];
    const bool last = i + 1 == comps.size();
    if (cur.IsSequence()) {
      spath += "[]";
      // a list element by index or by its `name`
      // (range-checked as the full number: 4294967296 is no element, not element 0)
      long long idx = -1;
      const bool digits = !c.empty() && c.find_first_not_of("0123456789") == std::string::npos;
      if (digits) {
        errno = 0;
        char* end = nullptr;
        const unsigned long long v = std::strtoull(c.c_str(), &end, 10);
        idx = (errno == ERANGE || v >= cur.size()) ? static_cast<long long>(cur.size()) : static_cast<long long>(v);
      }
      for (size_t j = 0; !digits && idx < 0 && j < cur.size(); ++j)
        if (cur[j].IsMap() && cur[j]["name"] && cur[j]["name"].IsScalar() && cur[j]["name"].Scalar() == c)
          idx = static_cast<long long>(j);
      if (idx < 0 || idx >= static_cast<long long>(cur.size()))
        throw DeckError("--set " + a + ": '" + dpath + "' has no element '" + c + "'");
      refuse_shared(a, cur[idx], dpath + "[" + std::to_string(idx) + "]");
      dpath += "[" + std::to_string(idx) + "]";
      if (last) {
        cur[idx] = val;
      } else {
        YAML::Node next = cur[idx];
        cur.reset(next);
      }
      continue;
    }
    if (!cur.IsMap() && cur.IsDefined() && !cur.IsNull())
      throw DeckError("--set " + a + ": '" + dpath + "' is not a section");
    // a name under a map of named entities (materials, regions, ...) that the deck does not have:
    // a typo would otherwise create an entity and fail later on a missing key; refused with the
    // names the deck has, unless the user asked for new entities (--allow-new)
    const KeySpec* here = spath.empty() ? nullptr : find_spec(spath);
    if (here && here->type == KeyType::Named && !cur[c] && !allow_new_) {
      std::vector<std::string> names;
      if (cur.IsMap())
        for (auto it = cur.begin(); it != cur.end(); ++it) names.push_back(it->first.as<std::string>());
      std::string best, list;
      size_t bd = 1000;
      for (const auto& n : names) {
        const size_t dd = edit_distance(c, n);
        if (dd < bd) bd = dd, best = n;
        list += (list.empty() ? "" : ", ") + n;
      }
      std::string msg = "--set " + a + ": the deck's '" + (dpath.empty() ? spath : dpath) + "' has no '" + c + "'";
      if (!best.empty() && bd <= std::max<size_t>(2, c.size() / 3)) msg += " (did you mean '" + best + "'?)";
      else if (!list.empty()) msg += " (it has: " + list + ")";
      throw DeckError(msg + "; to add a new one, give --allow-new");
    }
    spath = here && here->type == KeyType::Named ? spath + ".*" : join(spath, c);
    dpath = join(dpath, c);
    if (cur[c]) refuse_shared(a, cur[c], dpath);
    if (last) {
      cur[c] = val;
    } else {
      if (!cur[c]) cur[c] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[c];
      cur.reset(next);
    }
  }
  overridden_.insert(dpath);
}

std::string Deck::location(const YAML::Node& n, const std::string& dpath) const {
  for (const auto& o : overridden_)
    if (dpath == o || dpath.rfind(o + ".", 0) == 0 || dpath.rfind(o + "[", 0) == 0)
      return "--set " + o;
  const YAML::Mark m = n.IsDefined() ? n.Mark() : YAML::Mark::null_mark();
  if (m.line < 0) return file_;
  return file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string Deck::dump() const {
  YAML::Emitter e;
  e << root_;
  return std::string(e.c_str()) + "\n";
}

void Deck::validate() const { validate_node(root_, "", ""); }

void Deck::validate_node(const YAML::Node& n, const std::string& spath, const std::string& dpath) const {
  const KeySpec* spec = spath.empty() ? nullptr : find_spec(spath);
  const bool is_list_elem = spath.size() >= 2 && spath.compare(spath.size() - 2, 2, "[]") == 0;
  const bool is_named_elem = spath.size() >= 2 && spath.compare(spath.size() - 2, 2, ".*") == 0;
  auto err = [&](const YAML::Node& at, const std::string& key, const std::string& msg) {
    throw DeckError(location(at, key) + ": key '" + key + "': " + msg);
  };
  // a key or value holding a control character (a raw NUL, or an escape such as "\x07" or "\0")
  // would not survive the deck's own dump into the run directory (deck_effective.yaml), nor the
  // CSVs and summary.json: refused, as bytes that are not UTF-8 are
  auto refuse_control = [&](const YAML::Node& at, const std::string& key) {
    if (!at.IsScalar()) return;
    // (YAML's own escapes, or a raw NUL that yaml-cpp reads as one, can make bytes that are not UTF-8)
    const std::string& v = at.Scalar();
    const std::string& name = key.empty() ? std::string("<deck>") : key;
    const size_t bad = utf8_invalid_at(v);
    if (bad != std::string::npos) err(at, name, "holds the byte " + hex_byte(v[bad]) + ", which is not UTF-8 text (remove it)");
    for (const char ch : v) {
      const unsigned char c = static_cast<unsigned char>(ch);
      if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F)
        err(at, name, "holds the control character " + hex_byte(ch) + " (a deck is plain text: remove it)");
    }
  };
  refuse_control(n, dpath);
  KeyType t = KeyType::Section;
  if (spec) t = spec->type;
  if (t == KeyType::Section || is_list_elem || is_named_elem) {
    if (!n.IsMap()) err(n, dpath.empty() ? "<deck>" : dpath, "must be a section of `key: value` lines");
    std::set<std::string> seen;
    int count = 0;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.Scalar();
      const std::string kd = join(dpath, k);
      refuse_control(it->first, kd);
      if (!seen.insert(k).second) err(it->first, kd, "duplicate key");
      const std::string ks = join(spath, k);
      const KeySpec* cs = find_spec(ks);
      if (!cs) {
        std::string best;
        size_t bd = 1000;
        for (const auto* c : children_of(spath)) {
          const size_t dd = edit_distance(k, last_of(c->path));
          if (dd < bd) bd = dd, best = last_of(c->path);
        }
        // in a one-of section (eos, porous, yield, the mesh generator) the key names a model
        std::string msg = spec && spec->oneof ? "unknown model '" + k + "' for '" + (dpath.empty() ? spath : dpath) + "'"
                                              : std::string("unknown key");
        if (!best.empty() && bd <= std::max<size_t>(2, k.size() / 3)) msg += " (did you mean '" + best + "'?)";
        else {
          msg += "; allowed here:";
          for (const auto* c : children_of(spath)) msg += " " + last_of(c->path);
        }
        err(it->first, kd, msg);
      }
      ++count;
      validate_node(it->second, ks, kd);
    }
    for (const auto* c : children_of(spath))
      if (c->required && !n[last_of(c->path)])
        err(n, join(dpath, last_of(c->path)), "missing required key (" + c->doc + ")");
    if (spec && spec->oneof && count != 1) {
      std::string opts;
      for (const auto* c : children_of(spath)) opts += " " + last_of(c->path);
      err(n, dpath, "needs exactly one of:" + opts + (count ? " (found " + std::to_string(count) + ")" : ""));
    }
    return;
  }
  if (t == KeyType::Named) {
    if (!n.IsMap()) err(n, dpath, "must be a map of named sections");
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (!seen.insert(k).second) err(it->first, join(dpath, k), "duplicate name");
      if (!plain_name(k)) err(it->first, join(dpath, k), "'" + k + "' is not a plain name" + kPlainNameRule);
      validate_node(it->second, spath + ".*", join(dpath, k));
    }
    if (spec->required && n.size() == 0) err(n, dpath, "must name at least one entry");
    return;
  }
  if (t == KeyType::List) {
    if (!n.IsSequence()) err(n, dpath, "must be a list (lines starting with '- ')");
    for (size_t i = 0; i < n.size(); ++i)
      validate_node(n[i], spath + "[]", dpath + "[" + std::to_string(i) + "]");
    return;
  }
  // leaves
  const std::string expect = " (expected " + type_name(t) + (spec->units.empty() ? "" : ", " + spec->units) + ")";
  if (t == KeyType::RealList) {
    if (!n.IsSequence()) err(n, dpath, "must be a list of reals, e.g. [0.1, 0.2]");
    for (size_t i = 0; i < n.size(); ++i) {
      double v;
      if (!parse_real(n[i], v)) err(n[i], dpath, "element " + std::to_string(i) + " is not a real number" + expect);
      if (!in_range(*spec, v))
        err(n[i], dpath, "element " + fmt_num(v) + " out of range " + range_text(*spec));
    }
    return;
  }
  if (!n.IsScalar()) err(n, dpath, "must be a single value" + expect);
  const std::string s = n.Scalar();
  switch (t) {
    case KeyType::Real: {
      double v;
      if (!parse_real(n, v)) err(n, dpath, "'" + s + "' is not a real number" + expect);
      if (!in_range(*spec, v)) err(n, dpath, "value " + s + " out of range " + range_text(*spec) +
                                                 (spec->units.empty() ? "" : " " + spec->units));
    } break;
    case KeyType::Int: {
      char* end = nullptr;
      const long v = std::strtol(s.c_str(), &end, 10);
      if (s.empty() || !end || *end != '\0') err(n, dpath, "'" + s + "' is not an integer" + expect);
      if (!in_range(*spec, static_cast<double>(v)))
        err(n, dpath, "value " + s + " out of range " + range_text(*spec));
    } break;
    case KeyType::Bool:
      if (s != "true" && s != "false") err(n, dpath, "'" + s + "' is not true or false");
      break;
    case KeyType::Enum: {
      std::stringstream cs(spec->choices);
      bool ok = false;
      for (std::string c; std::getline(cs, c, '|');) ok = ok || c == s;
      if (!ok) err(n, dpath, "'" + s + "' is not one of " + spec->choices);
    } break;
    case KeyType::String:
      if (s.empty()) err(n, dpath, "must not be empty");
      // names become CSV columns, file names and node-set prefixes
      if (spath.size() > 7 && spath.compare(spath.size() - 7, 7, "[].name") == 0 && !plain_name(s))
        err(n, dpath, "'" + s + "' is not a plain name" + kPlainNameRule);
      break;
    default: break;
  }
}

// ------------------------------------------------------------------------------------------
const KeySpec& DeckNode::spec_of(const std::string& key) const {
  const KeySpec* s = find_spec(join(spath_, key));
  if (!s) throw std::logic_error("crush: schema has no key '" + join(spath_, key) + "'");
  return *s;
}

bool DeckNode::has(const std::string& key) const { return valid() && node_.IsMap() && node_[key]; }

DeckNode DeckNode::child(const std::string& key) const {
  spec_of(key);
  YAML::Node c = has(key) ? node_[key] : YAML::Node();
  return DeckNode(deck_, c, join(spath_, key), join(dpath_, key));
}

std::string DeckNode::where(const std::string& key) const {
  const std::string kd = key.empty() ? dpath_ : join(dpath_, key);
  const YAML::Node at = (!key.empty() && has(key)) ? node_[key] : node_;
  return deck_->location(at, kd) + ": key '" + kd + "'";
}

void DeckNode::fail(const std::string& key, const std::string& msg) const {
  throw DeckError(where(key) + ": " + msg);
}

double DeckNode::real(const std::string& key) const {
  const KeySpec& s = spec_of(key);
  if (has(key)) return std::strtod(node_[key].Scalar().c_str(), nullptr);
  if (s.def.empty()) fail(key, "missing required key (" + s.doc + ")");
  return std::strtod(s.def.c_str(), nullptr);
}

int DeckNode::integer(const std::string& key) const {
  const KeySpec& s = spec_of(key);
  if (has(key)) return static_cast<int>(std::strtol(node_[key].Scalar().c_str(), nullptr, 10));
  if (s.def.empty()) fail(key, "missing required key (" + s.doc + ")");
  return static_cast<int>(std::strtol(s.def.c_str(), nullptr, 10));
}

bool DeckNode::boolean(const std::string& key) const {
  const KeySpec& s = spec_of(key);
  if (has(key)) return node_[key].Scalar() == "true";
  if (s.def.empty()) fail(key, "missing required key (" + s.doc + ")");
  return s.def == "true";
}

std::string DeckNode::str(const std::string& key) const {
  const KeySpec& s = spec_of(key);
  if (has(key)) return node_[key].Scalar();
  if (s.def.empty() && s.required) fail(key, "missing required key (" + s.doc + ")");
  return s.def;
}

std::vector<double> DeckNode::reals(const std::string& key) const {
  const KeySpec& s = spec_of(key);
  std::vector<double> v;
  if (has(key)) {
    for (const auto& e : node_[key]) v.push_back(std::strtod(e.Scalar().c_str(), nullptr));
    return v;
  }
  std::stringstream ss(s.def);
  for (std::string t; std::getline(ss, t, ',');)
    if (!t.empty() && t != "[]") v.push_back(std::strtod(t.c_str(), nullptr));
  return v;
}

std::vector<std::pair<std::string, DeckNode>> DeckNode::named() const {
  std::vector<std::pair<std::string, DeckNode>> out;
  if (!valid()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    out.emplace_back(k, DeckNode(deck_, it->second, spath_ + ".*", join(dpath_, k)));
  }
  return out;
}

std::vector<DeckNode> DeckNode::list() const {
  std::vector<DeckNode> out;
  if (!valid()) return out;
  for (size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(deck_, node_[i], spath_ + "[]", dpath_ + "[" + std::to_string(i) + "]");
  return out;
}

std::string DeckNode::only_key() const {
  if (!valid() || !node_.IsMap() || node_.size() != 1) fail("", "needs exactly one choice");
  return node_.begin()->first.Scalar();
}

// ------------------------------------------------------------------------------------------
std::string schema_text(bool md, const std::string& filter) {
  std::ostringstream o;
  if (md) {
    o << "| key | type | units | default | range / choices | meaning |\n";
    o << "|---|---|---|---|---|---|\n";
  }
  for (const auto& s : deck_schema()) {
    if (!filter.empty() && s.path.find(filter) == std::string::npos) continue;
    std::string rng = s.type == KeyType::Enum ? s.choices : range_text(s);
    std::string def = s.def.empty() ? (s.required ? "required" : "") : s.def;
    if (s.type == KeyType::Section || s.type == KeyType::Named || s.type == KeyType::List)
      def = s.required ? "required" : (s.oneof ? "one of its keys" : "");
    if (md) {
      auto esc = [](std::string t) {
        std::string r;
        for (char c : t) r += (c == '|') ? std::string("\\|") : std::string(1, c);
        return r;
      };
      o << "| `" << s.path << "` | " << type_name(s.type) << " | " << s.units << " | " << esc(def)
        << " | " << esc(rng) << " | " << esc(s.doc) << " |\n";
    } else {
      o << s.path << "  [" << type_name(s.type);
      if (!s.units.empty()) o << ", " << s.units;
      o << "]";
      if (!def.empty()) o << "  default: " << def;
      if (!rng.empty()) o << "  range: " << rng;
      o << "\n    " << s.doc << "\n";
    }
  }
  return o.str();
}

}  // namespace crush
