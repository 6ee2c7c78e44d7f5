#pragma once
// Two checkpoints compared record by record, all but the wall clock (tests of training over
// ranks: a run over ranks against the single process it must equal).
#include <sstream>
#include <string>

#include <doctest/doctest.h>

#include "rl/checkpoint.h"

namespace sb::testing {

// Every record of two checkpoints but counters.wall_s, value for value; returns how many were
// compared.
inline int CheckSameCheckpoint(const std::string& a, const std::string& b) {
  const rl::CheckpointReader ra = rl::CheckpointReader::Open(a), rb = rl::CheckpointReader::Open(b);
  REQUIRE(ra.FieldNames() == rb.FieldNames());
  std::istringstream lines(ra.Describe());
  std::string line;
  std::getline(lines, line);  // the header names the file
  int compared = 0;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string name, type;
    words >> name >> type;
    CAPTURE(name);
    if (name == "counters.wall_s") continue;
    if (type.rfind("float64", 0) == 0)
      CHECK(ra.GetDoubles(name) == rb.GetDoubles(name));
    else if (type.rfind("int64", 0) == 0)
      CHECK(ra.GetInts(name) == rb.GetInts(name));
    else if (type.rfind("uint64", 0) == 0)
      CHECK(ra.GetU64s(name) == rb.GetU64s(name));
    else
      CHECK(ra.GetStrings(name) == rb.GetStrings(name));
    ++compared;
  }
  return compared;
}

}  // namespace sb::testing
