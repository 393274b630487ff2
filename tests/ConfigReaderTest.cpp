// Tests common/ConfigReader: errors name the file, the field and what was expected.
#include <catch2/catch.hpp>

#include "common/ConfigReader.h"

using namespace fetchworld;

TEST_CASE("config errors name file, field path and expectation") {
  const auto doc = ConfigReader::parseText(R"({"a": {"b": [ {"c": "text"} ]}, "n": 3})", "x.json");
  const ConfigReader r(doc, "x.json");
  const auto items = r.child("a").array("b");
  REQUIRE(items.size() == 1);
  CHECK_THROWS_WITH(items[0].number("c"), "x.json: a.b[0].c: expected a number");
  CHECK_THROWS_WITH(items[0].number("missing"), "x.json: a.b[0].missing: missing (required)");
  CHECK_THROWS_WITH(r.vec3("n"), "x.json: n: expected an array of three numbers [x, y, z]");
  CHECK_THROWS_WITH(r.choice("n", {"p", "q"}), "x.json: n: expected a string");
  CHECK_THROWS_WITH(r.allowOnly({"a"}), "x.json: n: unknown field");
  CHECK(r.number("n") == 3);
  CHECK(r.number("absent", 1.5) == 1.5);
}

TEST_CASE("a JSON syntax error names the file") {
  CHECK_THROWS_WITH(ConfigReader::parseText("{ not json", "bad.json"),
                    Catch::StartsWith("bad.json: not valid JSON"));
  CHECK_THROWS_WITH(ConfigReader::loadFile("/no/such/file.json"),
                    "/no/such/file.json: cannot open the file");
}
