#include <catch2/catch.hpp>

#include "shipdynamics/SceneSection.hpp"

using namespace slosh;

TEST_CASE("UnknownKeyIsAnErrorNamingFileLineAndKey", "[scene]") {
  auto s = SceneSection::load_string("depth: 0.5\nbreadht: 1.0\n", "tank.yaml");
  s.number("depth", Range::positive(), "m");
  try {
    s.finish();
    FAIL("finish() accepted a misspelled key");
  } catch (const SceneError& e) {
    const std::string m = e.what();
    CHECK(m.find("tank.yaml:2") != std::string::npos);
    CHECK(m.find("'breadht'") != std::string::npos);
  }
}

TEST_CASE("OutOfRangeAndWrongTypeNameTheExpectation", "[scene]") {
  auto s = SceneSection::load_string("sub:\n  depth: -1\n  name: [1, 2]\n", "x.yaml");
  auto sub = s.section("sub");
  CHECK_THROWS_WITH(sub.number("depth", Range::positive(), "m"),
                    Catch::Contains("x.yaml:2") && Catch::Contains("'sub.depth'") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(sub.text("name"), Catch::Contains("expected a text value"));
  CHECK_THROWS_WITH(sub.number("missing", Range::positive(), "m"), Catch::Contains("required"));
}
