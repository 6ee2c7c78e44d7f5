#include "rl/checkpoint.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include <doctest/doctest.h>

#include "common/error.h"

namespace sb::rl {
namespace {

TEST_CASE("checkpoint: CRC-32 matches the standard check value") {
  CHECK(Crc32("123456789") == 0xCBF43926u);
  CHECK(Crc32("") == 0u);
}

TEST_CASE("checkpoint: every field type round-trips exactly") {
  CheckpointWriter w;
  w.PutString("name", "walker-forward");
  w.PutStrings("list", {"a", "", "ccc"});
  w.PutInt("count", -42);
  w.PutInts("sizes", {17, 32, 32, 6});
  w.PutU64s("rng", {0xFFFFFFFFFFFFFFFFull, 1});
  const double tricky[] = {-0.0, 5e-324, 1.0 / 3.0, std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::infinity()};
  w.PutDoubles("x", std::vector<double>(std::begin(tricky), std::end(tricky)));
  const CheckpointReader r("mem", w.Serialize());
  CHECK(r.version() == kCheckpointFormatVersion);
  CHECK(r.GetString("name") == "walker-forward");
  CHECK(r.GetStrings("list") == std::vector<std::string>{"a", "", "ccc"});
  CHECK(r.GetInt("count") == -42);
  CHECK(r.GetInts("sizes", 4) == std::vector<int64_t>{17, 32, 32, 6});
  CHECK(r.GetU64s("rng")[0] == 0xFFFFFFFFFFFFFFFFull);
  const Eigen::VectorXd x = r.GetDoubles("x", 5);
  for (int i = 0; i < 5; ++i)
    CHECK(std::bit_cast<uint64_t>(x[i]) == std::bit_cast<uint64_t>(tricky[i]));
}

TEST_CASE("checkpoint: missing fields, wrong types and wrong sizes name the file and field") {
  CheckpointWriter w;
  w.PutInts("sizes", {1, 2});
  const CheckpointReader r("run/ckpt.sbck", w.Serialize());
  CHECK_THROWS_WITH_AS(r.GetString("task"), "run/ckpt.sbck: field 'task': missing", InputError);
  CHECK_THROWS_WITH_AS(r.GetDoubles("sizes"),
                       "run/ckpt.sbck: field 'sizes': has type int64, expected float64",
                       InputError);
  CHECK_THROWS_WITH_AS(r.GetInts("sizes", 3),
                       "run/ckpt.sbck: field 'sizes': has 2 values, expected 3", InputError);
  CHECK_THROWS_WITH_AS(r.ExpectInts("sizes", {1, 3}),
                       "run/ckpt.sbck: field 'sizes': value '1,2': expected '1,3'", InputError);
}

TEST_CASE("checkpoint: truncated, corrupted, foreign and newer files are refused") {
  CheckpointWriter w;
  w.PutString("task", "t");
  w.PutDoubles("p", std::vector<double>(100, 1.5));
  const std::string good = w.Serialize();
  CHECK_NOTHROW(CheckpointReader("f", good));

  const std::string truncated = good.substr(0, good.size() - 37);
  CHECK_THROWS_WITH_AS(CheckpointReader("f", truncated),
                       doctest::Contains("f: field 'checksum': file is truncated or corrupted"),
                       InputError);
  CHECK_THROWS_WITH_AS(CheckpointReader("f", good.substr(0, 10)),
                       doctest::Contains("f: field 'header': file is truncated"), InputError);

  std::string corrupted = good;
  corrupted[good.size() / 2] ^= 0x10;
  CHECK_THROWS_WITH_AS(CheckpointReader("f", corrupted), doctest::Contains("field 'checksum'"),
                       InputError);

  std::string foreign = good;
  foreign[0] = 'X';
  CHECK_THROWS_WITH_AS(CheckpointReader("f", foreign),
                       "f: field 'magic': not a skillbridge checkpoint", InputError);

  const std::string newer = w.Serialize(kCheckpointFormatVersion + 1);
  CHECK_THROWS_WITH_AS(CheckpointReader("f", newer),
                       doctest::Contains("f: field 'format_version': value '2'"), InputError);
}

}  // namespace
}  // namespace sb::rl
