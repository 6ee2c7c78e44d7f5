#include "app/action_csv.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace sb::app {
namespace {

TEST_CASE("action csv: a header, comments, blank lines, blanks and CRLF") {
  const std::string text =
      "# from a scripted run\n"
      "a0, a1 ,a2\r\n"
      "\n"
      "1, -2.5 ,3e-1\r\n"
      "   # an indented comment\n"
      "\t0,0,-0\n"
      "4,5,6";  // no newline at the end
  const std::vector<Eigen::VectorXd> rows = ParseActionCsv(text, "a.csv", 3);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0] == Eigen::Vector3d(1, -2.5, 0.3));
  CHECK(rows[1] == Eigen::Vector3d(0, 0, 0));
  CHECK(rows[2] == Eigen::Vector3d(4, 5, 6));
}

TEST_CASE("action csv: only the first row may be a header") {
  CHECK(ParseActionCsv("1,2\n", "a.csv", 2).size() == 1);
  CHECK_THROWS_WITH_AS(ParseActionCsv("x,y\nu,v\n", "a.csv", 2),
                       "a.csv:2: column 1: value 'u': not a number", InputError);
}

TEST_CASE("action csv: bad rows name file, line, column and value") {
  const std::pair<const char*, const char*> cases[] = {
      {"1,2\n3\n", "a.csv:2: expected 2 action values, got 1"},
      {"1,2,3\n", "a.csv:1: expected 2 action values, got 3"},
      {"h\n\n1,zz\n", "a.csv:3: column 2: value 'zz': not a number"},
      {"1,2\n1, \n", "a.csv:2: column 2: value '': not a number"},
      {"1,inf\n", "a.csv:1: column 2: value 'inf': not finite"},
      {"nan,1\n", "a.csv:1: column 1: value 'nan': not finite"},
      {"1,2x\n", "a.csv:1: column 2: value '2x': not a number"},
      {"1,1e999\n", "a.csv:1: column 2: value '1e999': not a number"},
      {"", "a.csv: no action rows"},
      {"a,b\n# only a header\n", "a.csv: no action rows"},
  };
  for (const auto& [text, message] : cases) {
    CAPTURE(text);
    CHECK_THROWS_WITH_AS(ParseActionCsv(text, "a.csv", 2), message, InputError);
  }
}

TEST_CASE("action csv: ReadActionCsv reads the file and names it") {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "sb_action_csv_test.csv";
  std::ofstream(path) << "a0\n0.5\n-0.5\n";
  const std::vector<Eigen::VectorXd> rows = ReadActionCsv(path.string(), 1);
  std::filesystem::remove(path);
  REQUIRE(rows.size() == 2);
  CHECK(rows[1][0] == -0.5);
  CHECK_THROWS_AS(ReadActionCsv(path.string(), 1), InputError);
}

}  // namespace
}  // namespace sb::app
