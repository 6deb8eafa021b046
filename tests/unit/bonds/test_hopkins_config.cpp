// The hopkins and hertz config keys: declared once, read with units, cross-checked loudly.
#include <gtest/gtest.h>

#include <cmath>

#include "bonds/hopkins_contact.hpp"
#include "contact/hertz.hpp"
#include "core/config.hpp"
#include "core/error.hpp"

using namespace floes;

namespace {
Schema schema() {
  Schema s;
  HopkinsContact::declare_config(s);
  HertzContact::declare_config(s);
  return s;
}
}  // namespace

TEST(HopkinsConfig, ReadsKeysWithUnits) {
  const Schema s = schema();
  const Config c = Config::from_yaml(s,
                                     "contact:\n"
                                     "  hopkins:\n"
                                     "    E: 2 GPa\n"
                                     "    nu: 0.25\n"
                                     "    sigma_t0: 300 kPa\n"
                                     "    friction_angle: 40\n"
                                     "    strength: power_law\n"
                                     "    c_r: 3.0e4\n"
                                     "    zeta_b: 0.1\n",
                                     "test.yaml");
  const HopkinsParams p = HopkinsContact::params_from_config(c);
  EXPECT_DOUBLE_EQ(p.E, 2e9);
  EXPECT_DOUBLE_EQ(p.nu, 0.25);
  EXPECT_DOUBLE_EQ(p.sigma_t0, 3e5);
  EXPECT_NEAR(p.friction_angle, 40 * M_PI / 180, 1e-15);
  EXPECT_EQ(p.strength, StrengthLaw::PowerLaw);
  EXPECT_DOUBLE_EQ(p.c_r, 3e4);
  EXPECT_DOUBLE_EQ(p.zeta_b, 0.1);
  EXPECT_EQ(p.calibration, BondCalibration::Hexagonal);
  HopkinsContact model(p);
  EXPECT_EQ(model.name(), "hopkins");
}

TEST(HopkinsConfig, UnrepresentablePoissonRatioIsAnError) {
  const Schema s = schema();
  const Config c = Config::from_yaml(s, "contact:\n  hopkins:\n    nu: 0.4\n", "scene.yaml");
  try {
    HopkinsContact::params_from_config(c);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("contact.hopkins.nu"), std::string::npos) << m;
    EXPECT_NE(m.find("direct"), std::string::npos) << m;
  }
  // the direct calibration accepts it
  const Config d = Config::from_yaml(
      s, "contact:\n  hopkins:\n    nu: 0.4\n    calibration: direct\n", "scene.yaml");
  EXPECT_NO_THROW(HopkinsContact(HopkinsContact::params_from_config(d)));
}

TEST(HopkinsConfig, PowerLawStrength) {
  HopkinsParams p;
  p.strength = StrengthLaw::PowerLaw;
  p.strength_h_ref = 1.0;
  p.strength_exponent = -0.5;
  p.sigma_t0 = 1e5;
  HopkinsContact c(p);
  ElementStore e;
  ElementInit a;
  a.radius = 1;
  a.ice_area = 4;
  a.ice_volume = 16;  // h = 4 m
  e.add(a);
  a.x = 2;
  e.add(a);
  c.bonds().add(e, Domain{-10, 10, -10, 10}, {0, 1, 2.0});
  // sigma_t = sigma_t0 h (h / h_ref)^n = 1e5 * 4 * 0.5
  EXPECT_DOUBLE_EQ(c.strength(0).sigma_t, 2e5);
}

TEST(HertzConfig, ReadsKeys) {
  const Schema s = schema();
  const Config c =
      Config::from_yaml(s, "contact:\n  hertz:\n    E: 70 GPa\n    mu: 0.3\n", "lab.yaml");
  const HertzParams p = HertzContact::params_from_config(c);
  EXPECT_DOUBLE_EQ(p.E, 7e10);
  EXPECT_DOUBLE_EQ(p.mu, 0.3);
}
