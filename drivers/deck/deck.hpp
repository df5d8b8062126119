// crush: YAML decks validated against a self-documenting schema (drivers/deck/schema.cpp).
// Every error names the deck file, line, column and the full key path, like a compiler; the
// driver turns a DeckError into exit status 2 before anything is written.
#pragma once
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <initializer_list>
#include <utility>
#include <vector>

namespace crush {

enum class KeyType { Section, Named, List, Real, Int, Bool, String, Enum, RealList };

struct KeySpec {
  std::string path;     // e.g. "hydro.cfl", "materials.*.eos.ideal_gas.gamma", "gauges[].x"
  KeyType type;
  std::string units;    // "" for dimensionless or non-numeric
  std::string def;      // default as text; "" means required (for leaves) / optional (sections)
  double lo = -1e300, hi = 1e300;
  bool lo_open = false, hi_open = false;  // (lo, hi) vs [lo, hi]
  std::string choices;  // Enum: "a|b|c"
  std::string doc;
  bool required = false;
  bool oneof = false;   // Section: exactly one child key must be present
};

const std::vector<KeySpec>& deck_schema();
const KeySpec* find_spec(const std::string& schema_path);

// The largest deck file crush reads (a deck is a few kB; a typo naming a device or a huge file
// must not take the machine).
constexpr unsigned long long kMaxDeckBytes = 64ull << 20;

class DeckError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The offset of the first byte that is not part of valid UTF-8 in s, or std::string::npos.
size_t utf8_invalid_at(const std::string& s);
// A name a deck gives (region, material, gauge, block, piece): [A-Za-z_][A-Za-z0-9_-]*, <= 64 chars.
bool plain_name(const std::string& s);

class Deck;

// A position in a loaded deck: the YAML node, its schema path and its display path.
class DeckNode {
 public:
  DeckNode() = default;
  DeckNode(const Deck* d, YAML::Node n, std::string spath, std::string dpath)
      : deck_(d), node_(std::move(n)), spath_(std::move(spath)), dpath_(std::move(dpath)) {}
  bool has(const std::string& key) const;
  DeckNode child(const std::string& key) const;  // missing section: an empty node
  double real(const std::string& key) const;      // value or schema default
  int integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string str(const std::string& key) const;
  // A choice key's value as setup's enum. Every choice the schema allows must be in `map`: one
  // that is not is crush's bug (std::logic_error naming the key and the value), never a silent
  // default -- so a choice added to the schema cannot quietly take another's meaning.
  template <class E>
  E pick(const std::string& key, std::initializer_list<std::pair<const char*, E>> map) const {
    const std::string v = str(key);
    for (const auto& [name, e] : map)
      if (v == name) return e;
    throw std::logic_error(where(key) + ": the choice '" + v + "' has no meaning in crush's setup (a bug in crush)");
  }
  std::vector<double> reals(const std::string& key) const;
  std::vector<std::pair<std::string, DeckNode>> named() const;  // children of a Named map
  std::vector<DeckNode> list() const;                            // elements of a List
  std::string only_key() const;  // the single child of a one-of section
  bool valid() const { return node_.IsDefined() && !node_.IsNull(); }
  const std::string& path() const { return dpath_; }
  // "file:line:col: key 'path'" for messages about this node or one of its keys
  std::string where(const std::string& key = "") const;
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const;

 private:
  const KeySpec& spec_of(const std::string& key) const;
  const Deck* deck_ = nullptr;
  YAML::Node node_;
  std::string spath_, dpath_;
};

class Deck {
 public:
  // Load, apply `key.path=value` overrides, validate. Throws DeckError. An override that names an
  // entity the deck does not have (materials.sugr...) is refused unless allow_new.
  static Deck load(const std::string& file, const std::vector<std::string>& overrides = {}, bool allow_new = false);
  static Deck from_string(const std::string& text, const std::string& name = "<string>",
                          const std::vector<std::string>& overrides = {}, bool allow_new = false);
  DeckNode root() const { return DeckNode(this, root_, "", ""); }
  const std::string& file() const { return file_; }
  const std::string& text() const { return text_; }
  std::string location(const YAML::Node& n, const std::string& dpath) const;
  // The effective deck (overrides applied) as YAML text, written into each run directory.
  std::string dump() const;

 private:
  void apply_override(const std::string& assignment);
  void refuse_shared(const std::string& assignment, const YAML::Node& n, const std::string& dpath) const;
  void validate() const;
  void validate_node(const YAML::Node& n, const std::string& spath, const std::string& dpath) const;
  std::string file_, text_;
  YAML::Node root_;
  std::set<std::string> overridden_;
  bool allow_new_ = false;
};

// The schema as text: `crush keys` (plain) and the deck reference (docs/deck-reference.md) (markdown).
// filter: only the keys whose path holds it ("" for every key).
std::string schema_text(bool markdown, const std::string& filter = "");

}  // namespace crush
