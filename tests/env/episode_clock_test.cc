#include "env/episode_clock.h"

#include <doctest/doctest.h>

namespace sb::env {

TEST_CASE("EpisodeClock truncates exactly at the limit and refuses steps after the end") {
  EpisodeClock clock(3);
  CHECK_FALSE(clock.Tick());
  CHECK_FALSE(clock.Tick());
  CHECK(clock.Tick());
  CHECK(clock.steps() == 3);
  clock.End();
  CHECK(clock.over());
  CHECK_THROWS_AS(clock.Tick(), LogicError);
  clock.Reset();
  CHECK(clock.steps() == 0);
  CHECK_FALSE(clock.Tick());
  CHECK_THROWS_AS(EpisodeClock(0), LogicError);
}

}  // namespace sb::env
