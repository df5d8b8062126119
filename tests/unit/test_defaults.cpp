// Every struct default equals the schema's default for the key that sets it: code that builds a
// struct without a deck (tests, benchmarks, a driver) gets what a deck without the key gets.
#include <gtest/gtest.h>

#include <string>

#include "contact/contact.hpp"
#include "deck/deck.hpp"
#include "hydro/hydro_state.hpp"
#include "hydro/integrator.hpp"
#include "io/analysis.hpp"
#include "setup/problem.hpp"

namespace {

double schema_default(const std::string& key) {
  const crush::KeySpec* s = crush::find_spec(key);
  if (!s) ADD_FAILURE() << key << ": not in the schema";
  if (!s || s->def.empty()) return -12345.678;
  if (s->def == "true") return 1.0;
  if (s->def == "false") return 0.0;
  return std::stod(s->def);
}

std::string schema_choice(const std::string& key) {
  const crush::KeySpec* s = crush::find_spec(key);
  return s ? s->def : "?";
}

#define EXPECT_DEFAULT(value, key) EXPECT_EQ(static_cast<double>(value), schema_default(key)) << (key)

}  // namespace

TEST(StructDefaults, HydroParamsEqualTheSchema) {
  const crush::HydroParams h;
  EXPECT_DEFAULT(h.cfl, "hydro.cfl");
  EXPECT_DEFAULT(h.cflv, "hydro.cflv");
  EXPECT_DEFAULT(h.growth, "hydro.growth");
  EXPECT_DEFAULT(h.q1, "hydro.q1");
  EXPECT_DEFAULT(h.q2, "hydro.q2");
  EXPECT_DEFAULT(h.q_gamma, "hydro.q_gamma");
  EXPECT_DEFAULT(h.hg_alpha, "hydro.hourglass");
  EXPECT_DEFAULT(h.hg_cs_min, "hydro.hourglass_cs_min");
  EXPECT_EQ(h.viscosity, crush::kViscosityTensor);
  EXPECT_EQ(schema_choice("hydro.viscosity"), "tensor");
  EXPECT_EQ(h.geometry, crush::kPlanar);
  EXPECT_EQ(schema_choice("geometry"), "planar");
  // edge_limiter is "the edge viscosity with its limiter": off with the default tensor form, and
  // the limiter key itself defaults on for when the edge form is chosen
  EXPECT_FALSE(h.edge_limiter);
  EXPECT_DEFAULT(1, "hydro.edge_limiter");
  const crush::StepControl sc;
  EXPECT_DEFAULT(sc.dt_max, "time.dt_max");
  EXPECT_DEFAULT(sc.growth, "hydro.growth");
}

TEST(StructDefaults, ContactParamsEqualTheSchema) {
  const crush::ContactParams c;
  EXPECT_DEFAULT(c.capture, "contact.capture");
  EXPECT_DEFAULT(c.search_every, "contact.search_every");
  EXPECT_DEFAULT(c.iterations, "contact.iterations");
  EXPECT_DEFAULT(c.sweep_tolerance, "contact.sweep_tolerance");
  EXPECT_DEFAULT(c.relaxation, "contact.relaxation");
  EXPECT_DEFAULT(c.recovery_speed, "contact.recovery_speed");
  EXPECT_DEFAULT(c.max_candidates, "contact.max_candidates");
  EXPECT_DEFAULT(c.dt_fraction, "contact.dt_fraction");
  EXPECT_DEFAULT(c.penalty_scale, "contact.penalty_scale");
  EXPECT_DEFAULT(c.penalty_damping, "contact.penalty_damping");
  EXPECT_DEFAULT(c.penalty_dt_bound, "contact.penalty_dt_bound");
  EXPECT_EQ(c.method == crush::kContactKinematic ? "kinematic" : "penalty", schema_choice("contact.method"));
  const crush::Problem P;
  EXPECT_DEFAULT(P.overlap_tolerance, "contact.overlap_tolerance");
}

TEST(StructDefaults, RunParamsEqualTheSchema) {
  const crush::AnalysisParams a;
  EXPECT_DEFAULT(a.time_zero, "analysis.time_zero");
  EXPECT_DEFAULT(a.arrival_fraction, "analysis.arrival_fraction");
  EXPECT_DEFAULT(a.onset_fraction, "analysis.onset_fraction");
  EXPECT_DEFAULT(a.plateau_delay, "analysis.plateau_delay");
  EXPECT_DEFAULT(a.plateau_window, "analysis.plateau_window");
  EXPECT_DEFAULT(a.pre_arrival_margin, "analysis.pre_arrival_margin");
  const crush::CheckpointParams k;
  EXPECT_DEFAULT(k.every_cycles, "checkpoint.every_cycles");
  EXPECT_DEFAULT(k.every_seconds, "checkpoint.every_seconds");
  EXPECT_DEFAULT(k.keep, "checkpoint.keep");
  EXPECT_DEFAULT(k.at_end, "checkpoint.at_end");
  EXPECT_DEFAULT(k.on_signal, "checkpoint.on_signal");
  const crush::Problem P;
  EXPECT_DEFAULT(P.gauge_every, "output.gauge_every");
  EXPECT_DEFAULT(P.progress_interval, "output.progress_interval");
}
