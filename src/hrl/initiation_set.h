#pragma once
// A primitive's initiation set (algorithms.md 4): the observations its trained policy visited in
// the leading portion of its successful episodes, collected by `skillbridge collect` and read by
// the proximity predictors of HRL training (algorithms.md 5.8, the never-evicted "initiation
// list" of the success buffer). The states are observation vectors of the primitive's own env
// (all groups, acc included, in the env's flat layout), so the reader checks them against that
// env's spec.
//
// File format (".sbis", little-endian, format version 1):
//   magic "SBINIT\r\n"                      8 bytes
//   u32 format version                      1
//   u32 task name length, task name bytes   e.g. "walker-forward"
//   u32 task version                        EnvSpec::version of the task at collection
//   u32 group count G; G x (u32 name length, name bytes, u32 size)
//                                           the observation groups in flat-layout order; the
//                                           sizes sum to obs_dim
//   u32 obs_dim                             floats per state
//   f64 portion_start, f64 portion_end      rows [floor(L*start), floor(L*end)) of each kept
//                                           episode of length L
//   u32 episodes_run                        episodes rolled out
//   u32 episodes_kept K; K x u32 rows       the kept (successful) episodes and how many rows
//                                           each contributed, in file order; they sum to N
//   u64 state count N
//   N x obs_dim f32                         the states, one row per state, row after row
//   u32 CRC-32 (IEEE, as zlib; rl/checkpoint.h Crc32) of every byte before it
//
// Written through WriteFileAtomic. Reading checks, in order: size, magic, checksum (truncation or
// corruption), format version (a newer one is refused), the structure, then (when given) the
// expected task, version and observation layout. Every failure throws InputError
// "<file>: field '<name>': <problem>".
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "env/env.h"

namespace sb::hrl {

inline constexpr uint32_t kInitiationSetFormatVersion = 1;

struct InitiationSet {
  std::string task;                   // the primitive's task name
  int task_version = 1;               // its EnvSpec::version
  std::vector<env::ObsGroup> groups;  // flat-layout order; they tile [0, obs_dim)
  int obs_dim = 0;
  double portion_start = 0.0;     // share of each episode's length (0 = its first state)
  double portion_end = 1.0;       // share of each episode's length (exclusive end)
  int episodes_run = 0;           // episodes rolled out during collection (kept or not)
  std::vector<int> episode_rows;  // rows contributed by each kept episode (sum = num_states())
  Eigen::MatrixXf states;         // (obs_dim x N) one column per state

  int num_states() const { return static_cast<int>(states.cols()); }
  // The states as doubles, (obs_dim x N).
  Eigen::MatrixXd StatesAsDouble() const { return states.cast<double>(); }
};

// An empty set with the task, version and groups of spec (collection fills the rest).
InitiationSet MakeInitiationSet(const env::EnvSpec& spec, double portion_start, double portion_end);

// Appends the rows [floor(L*start), floor(L*end)) of one episode's observations (obs_dim x L,
// pre-action observations s_0..s_{L-1}) as one kept episode. Returns the rows added. The caller
// counts every episode it ran (kept or not) in set->episodes_run.
int AddEpisode(const Eigen::Ref<const Eigen::MatrixXd>& episode_obs, InitiationSet* set);

// The file's bytes (format version `version`, which tests may set). SB_CHECKs the set's own
// consistency (groups tile obs_dim, rows sum to N, portions in [0, 1]).
std::string SerializeInitiationSet(const InitiationSet& set,
                                   uint32_t version = kInitiationSetFormatVersion);
// Serialize + WriteFileAtomic.
void WriteInitiationSet(const std::string& path, const InitiationSet& set);

// Parses and verifies bytes that came from `source` (a path, for messages).
InitiationSet ParseInitiationSet(const std::string& source, const std::string& bytes);
// Reads and verifies the file at path.
InitiationSet ReadInitiationSet(const std::string& path);
// As above, and also refuses a set written for another task, task version or observation
// layout than spec's ("<file>: field 'task': value 'a': expected 'b'").
InitiationSet ReadInitiationSet(const std::string& path, const env::EnvSpec& spec);
// The check of the overload above, on a set already read from `source`.
void CheckInitiationSetMatches(const std::string& source, const InitiationSet& set,
                               const env::EnvSpec& spec);

}  // namespace sb::hrl
