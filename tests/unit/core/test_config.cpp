#include <gtest/gtest.h>

#include "core/config.hpp"
#include "core/error.hpp"

using namespace floes;

namespace {
Schema make_schema() {
  Schema s;
  s.add_double("dynamics.dt_factor", 0.15, "1", 0.0, 1.0, "fraction of the stable step");
  s.add_double("domain.length", 100e3, "m", 0.0, {}, "domain side length");
  s.add_int("run.steps", 10, 1, {}, "number of steps");
  s.add_choice("contact.model", "hooke", {"hooke", "hertz", "hopkins"}, "contact model");
  s.add_bool("forcing.coriolis", true, "Coriolis on");
  s.add_double_list("packing.radius_range", {1.0, 2.0}, "m", 0.0, {}, "radius range");
  return s;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, DefaultsAndValues) {
  Schema s = make_schema();
  Config c = Config::from_yaml(s, "dynamics:\n  dt_factor: 0.2\nrun:\n  steps: 4\n", "a.yaml");
  EXPECT_DOUBLE_EQ(c.get_double("dynamics.dt_factor"), 0.2);
  EXPECT_EQ(c.get_int("run.steps"), 4);
  EXPECT_DOUBLE_EQ(c.get_double("domain.length"), 100e3);
  EXPECT_TRUE(c.is_set("run.steps"));
  EXPECT_FALSE(c.is_set("domain.length"));
}

TEST(Config, UnitsAreConverted) {
  Schema s = make_schema();
  Config c = Config::from_yaml(s, "domain:\n  length: 25 km\n", "a.yaml");
  EXPECT_DOUBLE_EQ(c.get_double("domain.length"), 25000.0);
  std::string m = message_of([&] { Config::from_yaml(s, "domain:\n  length: 3 s\n", "a.yaml"); });
  EXPECT_NE(m.find("a.yaml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("cannot be converted to 'm'"), std::string::npos) << m;
}

TEST(Config, UnknownKeyNamesFileLineAndSuggestion) {
  Schema s = make_schema();
  std::string m = message_of(
      [&] { Config::from_yaml(s, "run:\n  steps: 3\ndynamics:\n  dt_factr: 0.1\n", "x.yaml"); });
  EXPECT_NE(m.find("x.yaml:4"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key 'dynamics.dt_factr'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'dynamics.dt_factor'"), std::string::npos) << m;
}

TEST(Config, WrongTypeAndRange) {
  Schema s = make_schema();
  std::string m = message_of([&] { Config::from_yaml(s, "run:\n  steps: many\n", "x.yaml"); });
  EXPECT_NE(m.find("x.yaml:2: key 'run.steps' expects an integer, got 'many'"), std::string::npos)
      << m;
  m = message_of([&] { Config::from_yaml(s, "dynamics:\n  dt_factor: 2\n", "x.yaml"); });
  EXPECT_NE(m.find("out of range [0, 1]"), std::string::npos) << m;
  m = message_of([&] { Config::from_yaml(s, "contact:\n  model: lj\n", "x.yaml"); });
  EXPECT_NE(m.find("is not one of: hooke, hertz, hopkins"), std::string::npos) << m;
  m = message_of([&] { Config::from_yaml(s, "run: [1, 2\n", "x.yaml"); });
  EXPECT_NE(m.find("malformed YAML"), std::string::npos) << m;
  m = message_of([&] { Config::from_file(s, "/nonexistent/x.yaml"); });
  EXPECT_NE(m.find("/nonexistent/x.yaml: cannot open"), std::string::npos) << m;
}

TEST(Config, OverridesAndRoundTrip) {
  Schema s = make_schema();
  Config c(s);
  c.set_override("packing.radius_range=[3, 4]");
  c.set_override("forcing.coriolis=false");
  EXPECT_EQ(c.get_double_list("packing.radius_range")[1], 4.0);
  EXPECT_FALSE(c.get_bool("forcing.coriolis"));
  std::string m = message_of([&] { c.set_override("run.stpes=3"); });
  EXPECT_NE(m.find("did you mean 'run.steps'"), std::string::npos) << m;
  Config back = Config::from_yaml(s, c.to_yaml(), "echo");
  EXPECT_EQ(back.get_double_list("packing.radius_range")[0], 3.0);
  EXPECT_FALSE(back.get_bool("forcing.coriolis"));
}
