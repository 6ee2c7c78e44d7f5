#pragma once
// Fields that several checkpoint kinds share (the trainer's and the HRL trainer's), written and
// checked in one place so that the two kinds name and lay them out alike.
#include <string>
#include <utility>
#include <vector>

#include "common/rng.h"
#include "env/env.h"
#include "rl/adam.h"
#include "rl/checkpoint.h"
#include "rl/normalizer.h"

namespace sb::rl {

// task, task_version, obs_dim, act_dim, obs_groups.{names,starts,sizes}
void PutEnvLayout(const env::EnvSpec& spec, CheckpointWriter* out);
// Throws InputError naming the file and the first field that is not spec's.
// any_version: accept another version of the same task (a warm start across a physics change:
// the layout must still match).
void ExpectEnvLayout(const CheckpointReader& in, const env::EnvSpec& spec,
                     bool any_version = false);

// Name/value texts (a config's fields as text, provenance) as key.names and key.values, in
// order; Get refuses lists of different lengths.
using TextPairs = std::vector<std::pair<std::string, std::string>>;
void PutTextPairs(const std::string& key, const TextPairs& pairs, CheckpointWriter* out);
TextPairs GetTextPairs(const CheckpointReader& in, const std::string& key);

// An Rng's whole state as 6 u64: xoshiro s0..s3, the spare normal's bits, has_spare.
void PutRngState(const std::string& name, const Rng::State& state, CheckpointWriter* out);
Rng::State GetRngState(const CheckpointReader& in, const std::string& name);

// A running mean and variance as key.{sum,sumsq,count}; Get checks the sizes against s.
void PutNormalizer(const std::string& key, const RunningMeanStd& s, CheckpointWriter* out);
void GetNormalizer(const CheckpointReader& in, const std::string& key, RunningMeanStd* s);
// Every group of an observation normaliser, as prefix + <group name>.{sum,sumsq,count}.
void PutObsNormalizer(const std::string& prefix, const ObsNormalizer& norm, CheckpointWriter* out);
void GetObsNormalizer(const CheckpointReader& in, const std::string& prefix, ObsNormalizer* norm);

// Adam's moments and step count as key.{m,v,t}; Get checks the sizes against a.
void PutAdam(const std::string& key, const Adam& a, CheckpointWriter* out);
void GetAdam(const CheckpointReader& in, const std::string& key, Adam* a);

}  // namespace sb::rl
