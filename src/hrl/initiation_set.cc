#include "hrl/initiation_set.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "rl/checkpoint.h"

namespace sb::hrl {

static_assert(std::endian::native == std::endian::little, "initiation sets assume little-endian");

namespace {

constexpr char kMagic[8] = {'S', 'B', 'I', 'N', 'I', 'T', '\r', '\n'};
constexpr size_t kTrailerSize = 4;         // CRC-32
constexpr uint32_t kMaxNameLength = 4096;  // guards against absurd lengths in damaged files

template <class T>
void Append(std::string* out, T value) {
  char buf[sizeof(T)];
  std::memcpy(buf, &value, sizeof(T));
  out->append(buf, sizeof(T));
}

void AppendString(std::string* out, const std::string& s) {
  Append<uint32_t>(out, static_cast<uint32_t>(s.size()));
  *out += s;
}

[[noreturn]] void Fail(const std::string& source, const std::string& field,
                       const std::string& problem) {
  throw InputError(source + ": field '" + field + "': " + problem);
}

// Sequential reader over the verified body (everything before the CRC).
class Cursor {
 public:
  Cursor(const std::string& source, const std::string& bytes, size_t end)
      : source_(source), bytes_(bytes), end_(end) {}

  template <class T>
  T Read(const char* field) {
    Need(sizeof(T), field);
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string ReadString(const char* field) {
    const uint32_t n = Read<uint32_t>(field);
    if (n > kMaxNameLength)
      Fail(source_, field,
           "length " + std::to_string(n) + " exceeds " + std::to_string(kMaxNameLength));
    Need(n, field);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  void Need(uint64_t n, const char* field) const {
    if (n > end_ - at_)
      Fail(source_, field,
           "file ends early (needs " + std::to_string(n) + " more bytes, " +
               std::to_string(end_ - at_) + " left)");
  }
  const char* Here() const { return bytes_.data() + at_; }
  void Skip(size_t n) { at_ += n; }
  size_t remaining() const { return end_ - at_; }

 private:
  const std::string& source_;
  const std::string& bytes_;
  size_t end_;
  size_t at_ = 0;
};

std::string GroupsText(const std::vector<env::ObsGroup>& groups) {
  std::ostringstream out;
  for (size_t i = 0; i < groups.size(); ++i)
    out << (i ? "," : "") << groups[i].name << ":" << groups[i].size;
  return out.str();
}

}  // namespace

InitiationSet MakeInitiationSet(const env::EnvSpec& spec, double portion_start,
                                double portion_end) {
  SB_CHECK(0.0 <= portion_start && portion_start <= portion_end && portion_end <= 1.0,
           "portion [" << portion_start << ", " << portion_end << ") outside [0, 1]");
  InitiationSet set;
  set.task = spec.task;
  set.task_version = spec.version;
  set.groups = spec.obs_groups;
  set.obs_dim = spec.obs_dim;
  set.portion_start = portion_start;
  set.portion_end = portion_end;
  set.states.resize(spec.obs_dim, 0);
  return set;
}

int AddEpisode(const Eigen::Ref<const Eigen::MatrixXd>& episode_obs, InitiationSet* set) {
  SB_CHECK(episode_obs.rows() == set->obs_dim,
           "episode rows " << episode_obs.rows() << " != obs_dim " << set->obs_dim);
  const int length = static_cast<int>(episode_obs.cols());
  const int begin = static_cast<int>(std::floor(length * set->portion_start));
  const int end = static_cast<int>(std::floor(length * set->portion_end));
  const int rows = std::max(end - begin, 0);
  const int old = set->num_states();
  set->states.conservativeResize(set->obs_dim, old + rows);
  if (rows > 0) set->states.rightCols(rows) = episode_obs.middleCols(begin, rows).cast<float>();
  set->episode_rows.push_back(rows);
  return rows;
}

std::string SerializeInitiationSet(const InitiationSet& set, uint32_t version) {
  int tiled = 0;
  for (const auto& g : set.groups) {
    SB_CHECK(g.start == tiled && g.size > 0, "group '" << g.name << "' does not tile");
    tiled += g.size;
  }
  SB_CHECK(tiled == set.obs_dim, "groups cover " << tiled << " of obs_dim " << set.obs_dim);
  SB_CHECK(set.states.rows() == set.obs_dim, "states have " << set.states.rows() << " rows");
  int64_t rows = 0;
  for (int r : set.episode_rows) rows += r;
  SB_CHECK(rows == set.num_states(), "episode rows sum " << rows << " != " << set.num_states());
  SB_CHECK(static_cast<int>(set.episode_rows.size()) <= set.episodes_run,
           "more kept episodes than were run");
  SB_CHECK(
      0.0 <= set.portion_start && set.portion_start <= set.portion_end && set.portion_end <= 1.0,
      "portion outside [0, 1]");

  std::string out(kMagic, sizeof(kMagic));
  Append<uint32_t>(&out, version);
  AppendString(&out, set.task);
  Append<uint32_t>(&out, static_cast<uint32_t>(set.task_version));
  Append<uint32_t>(&out, static_cast<uint32_t>(set.groups.size()));
  for (const auto& g : set.groups) {
    AppendString(&out, g.name);
    Append<uint32_t>(&out, static_cast<uint32_t>(g.size));
  }
  Append<uint32_t>(&out, static_cast<uint32_t>(set.obs_dim));
  Append<double>(&out, set.portion_start);
  Append<double>(&out, set.portion_end);
  Append<uint32_t>(&out, static_cast<uint32_t>(set.episodes_run));
  Append<uint32_t>(&out, static_cast<uint32_t>(set.episode_rows.size()));
  for (int r : set.episode_rows) Append<uint32_t>(&out, static_cast<uint32_t>(r));
  Append<uint64_t>(&out, static_cast<uint64_t>(set.num_states()));
  // column-major (obs_dim x N) storage is exactly N rows of obs_dim floats
  out.append(reinterpret_cast<const char*>(set.states.data()),
             sizeof(float) * static_cast<size_t>(set.states.size()));
  Append<uint32_t>(&out, rl::Crc32(out));
  return out;
}

void WriteInitiationSet(const std::string& path, const InitiationSet& set) {
  WriteFileAtomic(path, SerializeInitiationSet(set));
}

InitiationSet ParseInitiationSet(const std::string& source, const std::string& bytes) {
  // size, magic, checksum, version
  if (bytes.size() < sizeof(kMagic) + 4 + kTrailerSize)
    Fail(source, "magic",
         "file is " + std::to_string(bytes.size()) + " bytes, too short for an initiation set");
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    Fail(source, "magic", "not an initiation-set file (expected \"SBINIT\\r\\n\")");
  const size_t body = bytes.size() - kTrailerSize;
  uint32_t stored;
  std::memcpy(&stored, bytes.data() + body, sizeof(stored));
  const uint32_t computed = rl::Crc32(std::string_view(bytes.data(), body));
  if (stored != computed) {
    std::ostringstream msg;
    msg << std::hex << "file is truncated or corrupted (stored CRC-32 0x" << stored
        << ", computed 0x" << computed << ")";
    Fail(source, "checksum", msg.str());
  }
  Cursor in(source, bytes, body);
  in.Skip(sizeof(kMagic));
  const uint32_t version = in.Read<uint32_t>("version");
  if (version == 0 || version > kInitiationSetFormatVersion)
    Fail(source, "version",
         "value '" + std::to_string(version) + "': this build reads format versions 1.." +
             std::to_string(kInitiationSetFormatVersion));

  // header
  InitiationSet set;
  set.task = in.ReadString("task");
  if (set.task.empty()) Fail(source, "task", "empty task name");
  set.task_version = static_cast<int>(in.Read<uint32_t>("task_version"));
  const uint32_t num_groups = in.Read<uint32_t>("groups");
  in.Need(static_cast<uint64_t>(num_groups) * 8, "groups");
  // why: the sizes are summed in 64 bits and bounded, so a corrupt file cannot overflow them
  // (found by tests/fuzz: regressions/initiation_set_group_size_overflow.sbis)
  constexpr int64_t kMaxObsDim = 1 << 20;
  int64_t start = 0;
  for (uint32_t i = 0; i < num_groups; ++i) {
    env::ObsGroup g;
    g.name = in.ReadString("groups");
    const uint32_t size = in.Read<uint32_t>("groups");
    if (g.name.empty() || size == 0 || size > kMaxObsDim || start + size > kMaxObsDim)
      Fail(source, "groups",
           "group " + std::to_string(i) + " has an empty name, size 0, or sizes past " +
               std::to_string(kMaxObsDim) + " in all");
    g.size = static_cast<int>(size);
    g.start = static_cast<int>(start);
    start += size;
    set.groups.push_back(g);
  }
  set.obs_dim = static_cast<int>(in.Read<uint32_t>("obs_dim"));
  if (set.obs_dim != start)
    Fail(source, "obs_dim",
         "value '" + std::to_string(set.obs_dim) + "': groups " + GroupsText(set.groups) +
             " sum to " + std::to_string(start));
  set.portion_start = in.Read<double>("portion_start");
  set.portion_end = in.Read<double>("portion_end");
  if (!(0.0 <= set.portion_start && set.portion_start <= set.portion_end && set.portion_end <= 1.0))
    Fail(source, "portion_end", "portion [start, end) is not inside [0, 1]");
  set.episodes_run = static_cast<int>(in.Read<uint32_t>("episodes_run"));
  const uint32_t kept = in.Read<uint32_t>("episodes_kept");
  if (kept > static_cast<uint32_t>(set.episodes_run))
    Fail(source, "episodes_kept",
         "value '" + std::to_string(kept) + "': more than episodes_run " +
             std::to_string(set.episodes_run));
  in.Need(static_cast<uint64_t>(kept) * 4, "episode_rows");
  uint64_t row_sum = 0;
  for (uint32_t i = 0; i < kept; ++i) {
    set.episode_rows.push_back(static_cast<int>(in.Read<uint32_t>("episode_rows")));
    row_sum += static_cast<uint64_t>(set.episode_rows.back());
  }
  const uint64_t count = in.Read<uint64_t>("count");
  if (count != row_sum)
    Fail(source, "count",
         "value '" + std::to_string(count) + "': episode_rows sum to " + std::to_string(row_sum));

  // states
  const uint64_t floats = count * static_cast<uint64_t>(set.obs_dim);
  if (set.obs_dim > 0 && floats / static_cast<uint64_t>(set.obs_dim) != count)
    Fail(source, "count", "value '" + std::to_string(count) + "': too large");
  in.Need(floats * sizeof(float), "states");
  if (in.remaining() != floats * sizeof(float))
    Fail(source, "states",
         std::to_string(in.remaining() - floats * sizeof(float)) + " unexpected trailing bytes");
  set.states.resize(set.obs_dim, static_cast<Eigen::Index>(count));
  if (floats > 0) std::memcpy(set.states.data(), in.Here(), floats * sizeof(float));
  if (!set.states.allFinite()) Fail(source, "states", "non-finite value");
  return set;
}

InitiationSet ReadInitiationSet(const std::string& path) {
  return ParseInitiationSet(path, ReadFile(path));
}

void CheckInitiationSetMatches(const std::string& source, const InitiationSet& set,
                               const env::EnvSpec& spec) {
  if (set.task != spec.task)
    Fail(source, "task", "value '" + set.task + "': expected '" + spec.task + "'");
  if (set.task_version != spec.version)
    Fail(source, "task_version",
         "value '" + std::to_string(set.task_version) + "': expected '" +
             std::to_string(spec.version) + "' (the task changed since collection; re-collect)");
  const std::string have = GroupsText(set.groups), want = GroupsText(spec.obs_groups);
  if (have != want) Fail(source, "groups", "value '" + have + "': expected '" + want + "'");
}

InitiationSet ReadInitiationSet(const std::string& path, const env::EnvSpec& spec) {
  InitiationSet set = ReadInitiationSet(path);
  CheckInitiationSetMatches(path, set, spec);
  return set;
}

}  // namespace sb::hrl
