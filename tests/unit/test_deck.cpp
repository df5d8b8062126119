// Deck validation: every mistake is an error naming the file, line and key.
#include <gtest/gtest.h>

#include "deck/deck.hpp"
#include "setup/problem.hpp"

using namespace crush;

namespace {
const char* kGood = R"(title: t
mesh:
  blocks:
    height: 0.1
    stack:
      - {name: a, region: gas, length: 1.0, nx: 10}
materials:
  air:
    eos: {ideal_gas: {gamma: 1.4}}
regions:
  gas: {material: air, rho: 1.0, p: 1.0}
gauges:
  - {name: g1, x: 0.5, y: 0.05}
time:
  end: 0.1
)";

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    const Deck d = Deck::from_string(text, "bad.yaml", sets);
    build_problem(d);
  } catch (const DeckError& e) {
    return e.what();
  }
  return "";
}
std::string replace(std::string s, const std::string& a, const std::string& b) {
  const auto p = s.find(a);
  EXPECT_NE(p, std::string::npos) << a;
  return s.replace(p, a.size(), b);
}
}  // namespace

TEST(Deck, GoodDeckLoadsWithDefaults) {
  const Deck d = Deck::from_string(kGood, "good.yaml");
  EXPECT_DOUBLE_EQ(d.root().child("hydro").real("cfl"), 0.6);
  EXPECT_DOUBLE_EQ(d.root().child("time").real("end"), 0.1);
  EXPECT_EQ(error_of(kGood), "");
}

TEST(Deck, UnknownKeyNamesLineAndSuggests) {
  const std::string e = error_of(replace(kGood, "  end: 0.1", "  ends: 0.1"));
  EXPECT_NE(e.find("bad.yaml:15:3: key 'time.ends': unknown key (did you mean 'end'?)"), std::string::npos) << e;
}

TEST(Deck, MissingRequiredKey) {
  const std::string e = error_of(replace(kGood, "rho: 1.0, p: 1.0", "p: 1.0"));
  EXPECT_NE(e.find("bad.yaml:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'regions.gas.rho': missing required key"), std::string::npos) << e;
}

TEST(Deck, WrongTypeAndRange) {
  std::string e = error_of(replace(kGood, "nx: 10", "nx: ten"));
  EXPECT_NE(e.find("bad.yaml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("'mesh.blocks.stack[0].nx': 'ten' is not an integer"), std::string::npos) << e;
  e = error_of(replace(kGood, "rho: 1.0", "rho: -1.0"));
  EXPECT_NE(e.find("'regions.gas.rho': value -1.0 out of range (0, inf) g/cm^3"), std::string::npos) << e;
}

TEST(Deck, MalformedYamlAndDuplicates) {
  std::string e = error_of(replace(kGood, "  end: 0.1", "  end: [0.1"));
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos);
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
  e = error_of(std::string(kGood) + "  end: 0.2\n");
  EXPECT_NE(e.find("'time.end': duplicate key"), std::string::npos) << e;
}

TEST(Deck, SemanticErrorsNameTheKey) {
  std::string e = error_of(replace(kGood, "material: air", "material: steel"));
  EXPECT_NE(e.find("bad.yaml:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown material 'steel'"), std::string::npos) << e;
  e = error_of(replace(kGood, "x: 0.5, y: 0.05", "x: 2.5, y: 0.05"));
  EXPECT_NE(e.find("'gauges[0].x'"), std::string::npos) << e;
  EXPECT_NE(e.find("outside the mesh"), std::string::npos) << e;
}

TEST(Deck, OverridesApplyAndAreNamedInErrors) {
  const Deck d = Deck::from_string(kGood, "good.yaml", {"hydro.cfl=0.3", "mesh.blocks.stack.a.nx=20"});
  EXPECT_DOUBLE_EQ(d.root().child("hydro").real("cfl"), 0.3);
  EXPECT_EQ(d.root().child("mesh").child("blocks").child("stack").list()[0].integer("nx"), 20);
  const std::string e = error_of(kGood, {"hydro.cfl=1.5"});
  EXPECT_NE(e.find("--set hydro.cfl: key 'hydro.cfl': value 1.5 out of range (0, 1]"), std::string::npos) << e;
  EXPECT_NE(error_of(kGood, {"hydro.cfll=0.5"}).find("unknown key"), std::string::npos);
}

// a list element by index: `gauges.0.x` and `gauges[0].x` (as the error messages write paths)
// set the same key; a malformed bracket is an error that names the argument
TEST(Deck, OverridesTakeListIndexInBrackets) {
  for (const char* set: {"gauges.0.x=0.25", "gauges[0].x=0.25", "mesh.blocks.stack[0].nx=20"}) {
    const Deck d = Deck::from_string(kGood, "good.yaml", {set});
    const auto g = d.root().child("gauges").list()[0];
    const auto b = d.root().child("mesh").child("blocks").child("stack").list()[0];
    EXPECT_EQ(std::string(set).find("gauges") == 0 ? 0.25: 0.5, g.real("x")) << set;
    EXPECT_EQ(std::string(set).find("stack") != std::string::npos ? 20: 10, b.integer("nx")) << set;
  }
  EXPECT_NE(error_of(kGood, {"gauges[3].x=0.2"}).find("'gauges' has no element '3'"), std::string::npos)
      << error_of(kGood, {"gauges[3].x=0.2"});
  for (const char* bad: {"gauges[0.x=0.2", "gauges[].x=0.2", "[0].x=0.2", "gauges]0[.x=0.2", "gauges[0]x.y=1"})
    EXPECT_NE(error_of(kGood, {bad}).find(std::string("--set ") + bad), std::string::npos) << bad << ": "
                                                                                           << error_of(kGood, {bad});
}

TEST(Deck, SchemaDocumentsEveryKey) {
  for (const auto& s: deck_schema()) EXPECT_FALSE(s.doc.empty()) << s.path;
  const std::string md = schema_text(true);
  EXPECT_NE(md.find("`hydro.cfl`"), std::string::npos);
}

// a list index is range-checked as the whole number (4294967296 used to wrap to element
// 0), and an override that reaches through a YAML alias is refused (it would edit every copy)
TEST(Deck, OverrideIndexIsRangeCheckedNotWrapped) {
  for (const char* bad: {"gauges.4294967296.x=0.2", "gauges[4294967296].x=0.2", "gauges.18446744073709551617.x=0.2",
                          "gauges.-1.x=0.2", "gauges.1.x=0.2"}) {
    const std::string e = error_of(kGood, {bad});
    EXPECT_NE(e.find("'gauges' has no element"), std::string::npos) << bad << ": " << e;
  }
  const Deck d = Deck::from_string(kGood, "good.yaml", {"gauges.0.x=0.25"});
  EXPECT_DOUBLE_EQ(d.root().child("gauges").list()[0].real("x"), 0.25);
}

TEST(Deck, OverrideThroughAnAliasIsRefused) {
  const std::string text = replace(kGood, "  air:\n    eos: {ideal_gas: {gamma: 1.4}}\n",
                                   "  air: &gas\n    eos: {ideal_gas: {gamma: 1.4}}\n  air2: *gas\n");
  ASSERT_EQ(error_of(text), "");  // the aliased deck itself is fine
  for (const char* set: {"materials.air2.eos.ideal_gas.gamma=1.6", "materials.air.eos.ideal_gas.gamma=1.6",
                          "materials.air2={eos: {ideal_gas: {gamma: 1.3}}}"}) {
    const std::string e = error_of(text, {set});
    EXPECT_NE(e.find("is a YAML anchor shared with its aliases (bad.yaml:"), std::string::npos) << set << ": " << e;
  }
  // an unshared key beside it is still editable
  EXPECT_EQ(error_of(text, {"hydro.cfl=0.3"}), "");
}

TEST(Deck, SetNamingAnEntityTheDeckLacksIsRefusedWithADidYouMean) {
  // a typo in the entity of --set (materials.aer for air) used to create a material and then fail
  // on its missing keys; now it is refused naming the deck's own, unless new ones are allowed
  const std::string e = error_of(kGood, {"materials.aer.eos.ideal_gas.gamma=1.3"});
  EXPECT_NE(e.find("has no 'aer'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'air'?"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow-new"), std::string::npos) << e;
  const std::string r = error_of(kGood, {"regions.zzz.rho=2"});
  EXPECT_NE(r.find("it has: gas"), std::string::npos) << r;
  // an existing entity is set as before, and --allow-new lets a new one through to validation
  EXPECT_EQ(error_of(kGood, {"materials.air.eos.ideal_gas.gamma=1.3"}), "");
  const Deck d = Deck::from_string(kGood, "good.yaml", {"materials.air2.eos.ideal_gas.gamma=1.3"}, true);
  EXPECT_TRUE(d.root().child("materials").has("air2"));
}
