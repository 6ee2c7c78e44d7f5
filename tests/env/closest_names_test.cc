#include "env/closest_names.h"

#include <doctest/doctest.h>

namespace sb::env {

TEST_CASE("EditDistance") {
  CHECK(EditDistance("", "") == 0);
  CHECK(EditDistance("abc", "abc") == 0);
  CHECK(EditDistance("kitten", "sitting") == 3);
  CHECK(EditDistance("", "abc") == 3);
}

TEST_CASE("ClosestNames ranks substring matches, then edit distance") {
  const std::vector<std::string> names = {"walker-forward", "walker-backward", "walker-hurdle",
                                          "walker-jump"};
  CHECK(ClosestNames("walker-hurdel", names, 1) == std::vector<std::string>{"walker-hurdle"});
  CHECK(ClosestNames("jump", names, 1) == std::vector<std::string>{"walker-jump"});
  CHECK(ClosestNames("x", names, 2).size() == 2);
  CHECK(JoinNames({"a", "b"}) == "a, b");
}

}  // namespace sb::env
