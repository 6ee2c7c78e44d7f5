#include "rl/checkpoint_fields.h"

#include <bit>
#include <vector>

namespace sb::rl {

namespace {

struct GroupColumns {
  std::vector<std::string> names;
  std::vector<int64_t> starts, sizes;
};

GroupColumns Columns(const env::EnvSpec& spec) {
  GroupColumns c;
  for (const auto& g : spec.obs_groups) {
    c.names.push_back(g.name);
    c.starts.push_back(g.start);
    c.sizes.push_back(g.size);
  }
  return c;
}

}  // namespace

void PutTextPairs(const std::string& key, const TextPairs& pairs, CheckpointWriter* out) {
  std::vector<std::string> names, values;
  for (const auto& [name, value] : pairs) {
    names.push_back(name);
    values.push_back(value);
  }
  out->PutStrings(key + ".names", names);
  out->PutStrings(key + ".values", values);
}

TextPairs GetTextPairs(const CheckpointReader& in, const std::string& key) {
  const std::vector<std::string> names = in.GetStrings(key + ".names");
  const std::vector<std::string> values = in.GetStrings(key + ".values");
  if (names.size() != values.size())
    in.Fail(key + ".values", std::to_string(values.size()) + " values for " +
                                 std::to_string(names.size()) + " names");
  TextPairs pairs;
  for (size_t k = 0; k < names.size(); ++k) pairs.emplace_back(names[k], values[k]);
  return pairs;
}

void PutEnvLayout(const env::EnvSpec& spec, CheckpointWriter* out) {
  out->PutString("task", spec.task);
  out->PutInt("task_version", spec.version);
  out->PutInt("obs_dim", spec.obs_dim);
  out->PutInt("act_dim", spec.act_dim);
  const GroupColumns c = Columns(spec);
  out->PutStrings("obs_groups.names", c.names);
  out->PutInts("obs_groups.starts", c.starts);
  out->PutInts("obs_groups.sizes", c.sizes);
}

void ExpectEnvLayout(const CheckpointReader& in, const env::EnvSpec& spec, bool any_version) {
  in.ExpectString("task", spec.task);
  if (!any_version) in.ExpectInts("task_version", {spec.version});
  in.ExpectInts("obs_dim", {spec.obs_dim});
  in.ExpectInts("act_dim", {spec.act_dim});
  const GroupColumns c = Columns(spec);
  in.ExpectStrings("obs_groups.names", c.names);
  in.ExpectInts("obs_groups.starts", c.starts);
  in.ExpectInts("obs_groups.sizes", c.sizes);
}

void PutRngState(const std::string& name, const Rng::State& s, CheckpointWriter* out) {
  out->PutU64s(name, {s.s[0], s.s[1], s.s[2], s.s[3], std::bit_cast<uint64_t>(s.spare),
                      s.has_spare ? 1ULL : 0ULL});
}

Rng::State GetRngState(const CheckpointReader& in, const std::string& name) {
  const std::vector<uint64_t> v = in.GetU64s(name, 6);
  Rng::State s{};
  for (int i = 0; i < 4; ++i) s.s[i] = v[i];
  s.spare = std::bit_cast<double>(v[4]);
  s.has_spare = v[5] != 0;
  return s;
}

void PutNormalizer(const std::string& key, const RunningMeanStd& s, CheckpointWriter* out) {
  out->PutDoubles(key + ".sum", s.sum());
  out->PutDoubles(key + ".sumsq", s.sumsq());
  out->PutDouble(key + ".count", s.count());
}

void GetNormalizer(const CheckpointReader& in, const std::string& key, RunningMeanStd* s) {
  s->SetState(in.GetDoubles(key + ".sum", s->dim()), in.GetDoubles(key + ".sumsq", s->dim()),
              in.GetDouble(key + ".count"));
}

void PutObsNormalizer(const std::string& prefix, const ObsNormalizer& norm, CheckpointWriter* out) {
  for (size_t k = 0; k < norm.groups().size(); ++k)
    PutNormalizer(prefix + norm.groups()[k].name, norm.stats()[k], out);
}

void GetObsNormalizer(const CheckpointReader& in, const std::string& prefix, ObsNormalizer* norm) {
  for (size_t k = 0; k < norm->groups().size(); ++k)
    GetNormalizer(in, prefix + norm->groups()[k].name, &norm->mutable_stats()[k]);
}

void PutAdam(const std::string& key, const Adam& a, CheckpointWriter* out) {
  out->PutDoubles(key + ".m", a.m());
  out->PutDoubles(key + ".v", a.v());
  out->PutInt(key + ".t", a.t());
}

void GetAdam(const CheckpointReader& in, const std::string& key, Adam* a) {
  a->SetState(in.GetDoubles(key + ".m", a->num_params()),
              in.GetDoubles(key + ".v", a->num_params()), in.GetInt(key + ".t"));
}

}  // namespace sb::rl
