#include "env/config.h"

#include <doctest/doctest.h>

#include <functional>

#include "common/error.h"
#include "support/input_error.h"

namespace sb::env {
namespace {

struct DemoConfig {
  double speed = 3.0;  // m/s
  int steps = 5;
  bool flag = true;
  template <class V>
  void Visit(V& v) {
    v("speed", speed, "m/s");
    v("steps", steps, "count");
    v("flag", flag, "switch");
  }
};

using sb::testing::InputErrorOf;

TEST_CASE("ParseConfigText reads key = value lines with comments and quotes") {
  const auto items =
      ParseConfigText("# header\nspeed = 2.5  # m/s\n\n steps=7\nflag = \"false\"\n", "run.toml");
  REQUIRE(items.size() == 3);
  CHECK(items[0].key == "speed");
  CHECK(items[0].value == "2.5");
  CHECK(items[0].line == 2);
  CHECK(items[1].key == "steps");
  CHECK(items[1].line == 4);
  CHECK(items[2].value == "false");
}

TEST_CASE("ParseConfigText rejects malformed lines naming file and line") {
  CHECK(InputErrorOf([] { ParseConfigText("speed = 1\nnonsense\n", "a.toml"); }).find("a.toml:2") ==
        0);
  CHECK(InputErrorOf([] { ParseConfigText("[section]\n", "a.toml"); }).find("sections") !=
        std::string::npos);
  CHECK(InputErrorOf([] { ParseConfigText("x = [1, 2]\n", "a.toml"); }).find("arrays") !=
        std::string::npos);
  CHECK(InputErrorOf([] { ParseConfigText("x = \n", "a.toml"); }).find("missing value") !=
        std::string::npos);
  CHECK(InputErrorOf([] { ParseConfigText("x y = 1\n", "a.toml"); }).find("invalid character") !=
        std::string::npos);
}

TEST_CASE("ParseConfigList splits on commas") {
  const auto items = ParseConfigList("speed=1.5, steps = 2", "--set");
  REQUIRE(items.size() == 2);
  CHECK(items[1].key == "steps");
  CHECK(items[1].value == "2");
  CHECK(items[1].line == 0);
}

TEST_CASE("ApplyOverrides sets typed fields") {
  DemoConfig c;
  ApplyOverrides(ParseConfigList("speed=1.25,steps=9,flag=false", "--set"), &c);
  CHECK(c.speed == 1.25);
  CHECK(c.steps == 9);
  CHECK(c.flag == false);
  const auto changed = NonDefaultFields(c);
  CHECK(changed.size() == 3);
}

TEST_CASE("ApplyOverrides: unknown key names the key and the closest, config unchanged") {
  DemoConfig c;
  const std::string msg =
      InputErrorOf([&] { ApplyOverrides(ParseConfigText("speed = 9\nsped = 1\n", "o.toml"), &c); });
  CHECK(msg.find("o.toml:2") == 0);
  CHECK(msg.find("unknown key 'sped'") != std::string::npos);
  CHECK(msg.find("closest: speed") != std::string::npos);
  CHECK(c.speed == 3.0);  // the first, valid line did not stick either
}

TEST_CASE("ApplyOverrides: wrong value types are errors with key and value") {
  DemoConfig c;
  CHECK(InputErrorOf([&] {
          ApplyOverrides(ParseConfigList("speed=fast", "--set"), &c);
        }).find("key 'speed': value 'fast': not a number") != std::string::npos);
  CHECK(InputErrorOf([&] {
          ApplyOverrides(ParseConfigList("steps=2.5", "--set"), &c);
        }).find("not an integer") != std::string::npos);
  CHECK(InputErrorOf([&] {
          ApplyOverrides(ParseConfigList("flag=yes", "--set"), &c);
        }).find("not a boolean") != std::string::npos);
  CHECK(InputErrorOf([&] { ApplyOverrides(ParseConfigList("speed=inf", "--set"), &c); }) != "");
  CHECK(InputErrorOf([&] { ApplyOverrides(ParseConfigList("speed=1.5x", "--set"), &c); }) != "");
}

TEST_CASE("DescribeConfig lists fields in Visit order with round-trip values") {
  DemoConfig c;
  c.speed = 0.1;
  const auto fields = DescribeConfig(c);
  REQUIRE(fields.size() == 3);
  CHECK(fields[0].name == "speed");
  CHECK(fields[0].value == "0.1");
  CHECK(fields[0].doc == "m/s");
  CHECK(fields[2].value == "true");
}

}  // namespace
}  // namespace sb::env
