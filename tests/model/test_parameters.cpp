// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

#include "aug/core/error_message.hpp"
#include "aug/model/glider.hpp"

using aug::GliderParameters;

TEST_CASE("Graver defaults validate", "[model][parameters]") {
  CHECK(GliderParameters<double>{}.validate().ok());
  CHECK(GliderParameters<float>{}.validate().ok());
}

TEST_CASE("validation names the bad field and value", "[model][parameters]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* field;
    double GliderParameters<double>::*member;
    double bad;
  };
  const Case cases[] = {
      {"m_h", &GliderParameters<double>::m_h, -1.0},
      {"m_h", &GliderParameters<double>::m_h, 0.0},
      {"m_p", &GliderParameters<double>::m_p, nan},
      {"m_df", &GliderParameters<double>::m_df, -50},
      {"J2", &GliderParameters<double>::J2, 0.0},
      {"J2", &GliderParameters<double>::J2, inf},
      {"g", &GliderParameters<double>::g, -9.81},
      {"m_f1", &GliderParameters<double>::m_f1, -5},
      {"m_f3", &GliderParameters<double>::m_f3, nan},
      {"r_p3", &GliderParameters<double>::r_p3, nan},
  };
  for (const auto& c : cases) {
    GliderParameters<double> p;
    p.*c.member = c.bad;
    const auto s = p.validate();
    INFO(c.field << " = " << c.bad);
    REQUIRE_FALSE(s.ok());
    CHECK(std::string(s.error().field) == c.field);
    if (!std::isnan(c.bad)) CHECK(s.error().value == c.bad);
  }
}

TEST_CASE("hydrodynamic coefficients are checked", "[model][parameters]") {
  GliderParameters<double> p;
  p.hydro.K_q1 = 50;  // the paper's printed sign: anti-damping
  auto s = p.validate();
  REQUIRE_FALSE(s.ok());
  CHECK(std::string(s.error().field) == "K_q1");
  CHECK(aug::to_message(s.error()).find("50") != std::string::npos);

  p = {};
  p.hydro.K_M = std::numeric_limits<double>::quiet_NaN();
  s = p.validate();
  REQUIRE_FALSE(s.ok());
  CHECK(std::string(s.error().field) == "K_M");

  p = {};
  p.hydro.K_L = 0;
  CHECK_FALSE(p.validate().ok());

  auto model = aug::GliderModel<double>::create(p);
  REQUIRE_FALSE(model.ok());
  CHECK(std::string(model.error().field) == "K_L");
  CHECK_THROWS_AS(aug::value_or_throw(model), aug::InvalidArgument);
}

TEST_CASE("Expected: a value, or a Failure whose message the apps' boundary throws", "[core]") {
  aug::Expected<int> ok = 3;
  REQUIRE(ok.ok());
  CHECK(ok.value() == 3);
  CHECK(aug::value_or_throw(std::move(ok)) == 3);

  GliderParameters<double> p;
  p.hydro.K_L = 0;
  const auto refused = aug::Expected<int>::from(p.validate().error(), "plant: ");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().rfind("plant: K_L = 0: ", 0) == 0);
  CHECK_THROWS_WITH(aug::value_or_throw(aug::Expected<int>(refused)),
                    Catch::StartsWith("plant: K_L = 0"));
}

TEST_CASE("r_p3 = 0 is a valid plant (the pitch law refuses it, not the model)", "[model]") {
  GliderParameters<double> p;
  p.r_p3 = 0;
  REQUIRE(p.validate().ok());
  aug::GliderModel<double> m(p);
  aug::GliderState<double> x = aug::GliderState<double>::Zero();
  x[aug::state::v1] = 0.3;
  x[aug::state::m_b] = 1.0;
  CHECK(m.pitch_split(x).g1 == 0.0);
}

TEST_CASE("scaled() multiplies every hydrodynamic coefficient", "[model][parameters]") {
  const aug::Hydrodynamics<double> h{0.5, 132.5, 2.15, 25, 0.25, -100, -50, -50};
  const auto s = h.scaled(1.3);
  CHECK(s.K_L0 == Approx(0.65));
  CHECK(s.K_L == Approx(132.5 * 1.3));
  CHECK(s.K_D0 == Approx(2.15 * 1.3));
  CHECK(s.K_D == Approx(25 * 1.3));
  CHECK(s.K_M0 == Approx(0.325));
  CHECK(s.K_M == Approx(-130));
  CHECK(s.K_q1 == Approx(-65));
  CHECK(s.K_q2 == Approx(-65));
}

TEST_CASE("the table of parameter names covers every field, by its own name",
          "[model][parameters]") {
  using aug::kGliderParameterCount;
  using aug::kGliderParameterFields;
  const char* const names[] = {"m_h",  "m_p", "m_df", "m_f1", "m_f3", "J2",  "r_p3", "g",   "r_b",
                               "K_L0", "K_L", "K_D0", "K_D",  "K_M0", "K_M", "K_q1", "K_q2"};
  static_assert(std::size(names) == kGliderParameterCount);
  GliderParameters<double> p;
  // Each row reaches a distinct field: give field i the value i + 1 through the table.
  for (std::size_t i = 0; i < kGliderParameterCount; ++i) {
    const auto& f = kGliderParameterFields<double>[i];
    INFO(f.name);
    CHECK(std::string(f.name) == names[i]);
    CHECK(std::string(f.unit).size() > 0);
    CHECK(aug::glider_parameter_index(f.name) == i);
    CHECK(aug::is_glider_parameter(f.name));
    f.of(p) = double(i + 1);
  }
  CHECK(p.m_h == 1);
  CHECK(p.m_p == 2);
  CHECK(p.m_df == 3);
  CHECK(p.m_f1 == 4);
  CHECK(p.m_f3 == 5);
  CHECK(p.J2 == 6);
  CHECK(p.r_p3 == 7);
  CHECK(p.g == 8);
  CHECK(p.r_b == 9);
  CHECK(p.hydro.K_L0 == 10);
  CHECK(p.hydro.K_L == 11);
  CHECK(p.hydro.K_D0 == 12);
  CHECK(p.hydro.K_D == 13);
  CHECK(p.hydro.K_M0 == 14);
  CHECK(p.hydro.K_M == 15);
  CHECK(p.hydro.K_q1 == 16);
  CHECK(p.hydro.K_q2 == 17);
  const GliderParameters<float> q;
  CHECK(kGliderParameterFields<float>[11].of(q) == 2.15f);  // the const accessor, on float
  CHECK(aug::glider_parameter_index("K_d0") == kGliderParameterCount);
  CHECK_FALSE(aug::is_glider_parameter("hydro"));
  // validate() names its fields by the table's names.
  for (std::size_t i = 0; i < kGliderParameterCount; ++i) {
    GliderParameters<double> bad;
    kGliderParameterFields<double>[i].of(bad) = std::numeric_limits<double>::quiet_NaN();
    const auto s = bad.validate();
    REQUIRE_FALSE(s.ok());
    CHECK(std::string(s.error().field) == kGliderParameterFields<double>[i].name);
  }
}
