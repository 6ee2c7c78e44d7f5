// HRL checkpoints (checkpoint.h container). Fields:
//   kind "hrl-trainer", task, task_version, obs_dim, act_dim, obs_groups.{names,starts,sizes}
//   primitives.names, primitives.obs_dims        the primitives' tasks and observation sizes
//   config.names / config.values                 every HrlConfig field as text (Visit order)
//   meta.names / meta.values                     provenance (e.g. the skills directory)
//   tp.<p>.{input_groups,params}, tp.<p>.norm.<group>.{sum,sumsq,count}, tp.<p>.adam.{m,v,t}
//   pp.<p>.{params,norm.sum,norm.sumsq,norm.count}, pp.<p>.adam.{m,v,t}
//   pp.<p>.initiation.{rows,crc}                 checked on load (the set comes from its file)
//   buf.<p>.{success,failure}.{size,head,data}, buf.<p>.success.labels
//                                                float32 rows as raw little-endian bytes
//   rng.update, rng.predictor.<p>, worker.<w>.rng, counters.{iteration,env_steps,wall_s}
// Over N > 1 ranks with predictors (hrl_rank_state.cc) the buffers and rng.predictor.<p> are
// each rank's, in its own file, and the checkpoint holds instead
//   ranks                                         N
//   ranks.files                                   the N rank files, relative to its directory
#include <filesystem>

#include "common/error.h"
#include "hrl/buffer_fields.h"
#include "hrl/hrl_trainer.h"
#include "hrl/model_fields.h"
#include "rl/checkpoint.h"
#include "rl/checkpoint_fields.h"

namespace sb::hrl {

using rl::GetAdam;
using rl::GetNormalizer;
using rl::PutAdam;
using rl::PutNormalizer;

namespace {

// primitives.names and primitives.obs_dims, as written and as expected
struct PrimitiveColumns {
  std::vector<std::string> names;
  std::vector<int64_t> obs_dims;
};

PrimitiveColumns Columns(const std::vector<env::EnvSpec>& prims) {
  PrimitiveColumns c;
  for (const auto& s : prims) {
    c.names.push_back(s.task);
    c.obs_dims.push_back(s.obs_dim);
  }
  return c;
}

void ExpectSpec(const rl::CheckpointReader& in, const env::EnvSpec& spec,
                const std::vector<env::EnvSpec>& prims) {
  in.ExpectString("kind", "hrl-trainer");
  rl::ExpectEnvLayout(in, spec);
  const PrimitiveColumns c = Columns(prims);
  in.ExpectStrings("primitives.names", c.names);
  in.ExpectInts("primitives.obs_dims", c.obs_dims);
}

HrlConfig ConfigFrom(const rl::CheckpointReader& in) {
  HrlConfig config;
  for (const auto& [name, value] : rl::GetTextPairs(in, "config"))
    SetHrlConfigField(in.source() + ": config", name, value, &config);
  return config;
}

void GetTransition(const rl::CheckpointReader& in, int p, TransitionPolicy* t) {
  in.ExpectStrings(ModelField("tp", p, "input_groups"), t->input_groups());
  t->SetParams(in.GetFiniteDoubles(ModelField("tp", p, "params"), t->num_params()));
  rl::GetObsNormalizer(in, ModelField("tp", p, "norm."), &t->mutable_normalizer());
}

void GetPredictor(const rl::CheckpointReader& in, int p, ProximityPredictor* pp) {
  pp->mutable_net().SetParams(
      in.GetFiniteDoubles(ModelField("pp", p, "params"), pp->net().num_params()));
  GetNormalizer(in, ModelField("pp", p, "norm"), &pp->mutable_normalizer());
}

}  // namespace

void HrlTrainer::SaveCheckpoint(const std::string& path, bool with_buffers) const {
  // the parameters are the same on every rank, so every rank refuses a non-finite one together
  for (int p = 0; p < num_primitives(); ++p)
    rl::RequireFiniteForCheckpoint(path, ModelField("tp", p, "params"), transitions_[p].GetParams(),
                                   iteration_);
  for (size_t p = 0; p < predictors_.size(); ++p)
    rl::RequireFiniteForCheckpoint(path, ModelField("pp", static_cast<int>(p), "params"),
                                   predictors_[p].net().params(), iteration_);
  const std::vector<Rng::State> worker_rngs = AllWorkerRngs();  // collective
  const bool per_rank = PerRankState();
  if (per_rank) {
    SaveRankState(path, with_buffers);
    comm().AllGather("");  // every rank file is in place before the checkpoint names them
  }
  if (comm().rank() == 0) WriteMainCheckpoint(path, with_buffers, worker_rngs);
  if (per_rank) {
    comm().AllGather("");  // the checkpoint names the new rank files: the older may go
    RemoveOlderRankStates(path);
  }
}

void HrlTrainer::WriteMainCheckpoint(const std::string& path, bool with_buffers,
                                     const std::vector<Rng::State>& worker_rngs) const {
  const bool per_rank = PerRankState();
  rl::CheckpointWriter out;
  out.PutString("kind", "hrl-trainer");
  rl::PutEnvLayout(spec_, &out);
  const PrimitiveColumns c = Columns(primitive_specs_);
  out.PutStrings("primitives.names", c.names);
  out.PutInts("primitives.obs_dims", c.obs_dims);
  rl::PutTextPairs("config", HrlConfigToStrings(config_), &out);
  rl::PutTextPairs("meta", metadata_, &out);

  for (int p = 0; p < num_primitives(); ++p) {
    const TransitionPolicy& t = transitions_[p];
    out.PutStrings(ModelField("tp", p, "input_groups"), t.input_groups());
    out.PutDoubles(ModelField("tp", p, "params"), t.GetParams());
    rl::PutObsNormalizer(ModelField("tp", p, "norm."), t.normalizer(), &out);
    PutAdam(ModelField("tp", p, "adam"), transition_adam_[p], &out);
  }
  for (size_t p = 0; p < predictors_.size(); ++p) {
    const int i = static_cast<int>(p);
    out.PutDoubles(ModelField("pp", i, "params"), predictors_[p].net().params());
    PutNormalizer(ModelField("pp", i, "norm"), predictors_[p].normalizer(), &out);
    PutAdam(ModelField("pp", i, "adam"), predictor_adam_[p], &out);
    out.PutInt(ModelField("pp", i, "initiation.rows"), initiation_rows_[p]);
    out.PutInt(ModelField("pp", i, "initiation.crc"), initiation_crc_[p]);
    if (!config_.buffers_in_checkpoint || !with_buffers || per_rank) continue;
    PutBufferFields(i, buffers_[p], &out);
  }
  rl::PutRngState("rng.update", update_rng_.GetState(), &out);
  if (!per_rank)
    for (size_t p = 0; p < predictor_rngs_.size(); ++p)
      rl::PutRngState("rng.predictor." + std::to_string(p), predictor_rngs_[p].GetState(), &out);
  for (size_t w = 0; w < worker_rngs.size(); ++w)
    rl::PutRngState("worker." + std::to_string(w) + ".rng", worker_rngs[w], &out);
  if (per_rank) {
    out.PutInt("ranks", ranks());
    std::vector<std::string> files;
    for (int r = 0; r < ranks(); ++r)
      files.push_back(std::filesystem::path(RankStatePath(path, r, iteration_))
                          .lexically_relative(std::filesystem::path(path).parent_path())
                          .string());
    out.PutStrings("ranks.files", files);
  }
  out.PutInt("counters.iteration", iteration_);
  out.PutInt("counters.env_steps", env_steps_);
  out.PutDouble("counters.wall_s", wall_s_);
  out.WriteAtomic(path);
}

int HrlTrainer::ReadCheckpointRanks(const std::string& path) {
  const rl::CheckpointReader in = rl::CheckpointReader::Open(path);
  in.ExpectString("kind", "hrl-trainer");
  return in.Has("ranks") ? static_cast<int>(in.GetInt("ranks")) : 1;
}

HrlConfig HrlTrainer::ReadCheckpointConfig(const std::string& path) {
  const rl::CheckpointReader in = rl::CheckpointReader::Open(path);
  in.ExpectString("kind", "hrl-trainer");
  return ConfigFrom(in);
}

void HrlTrainer::LoadCheckpoint(const std::string& path) {
  const rl::CheckpointReader in = rl::CheckpointReader::Open(path);
  ExpectSpec(in, spec_, primitive_specs_);
  const HrlConfig stored = ConfigFrom(in);
  const auto expect = [&](const char* field, const std::string& have, const std::string& want) {
    if (have != want) in.Fail(field, "value '" + have + "': expected '" + want + "'");
  };
  expect("config.method", stored.method, config_.method);
  expect("config.num_workers", std::to_string(stored.num_workers),
         std::to_string(config_.num_workers));
  expect("config.buffer_capacity", std::to_string(stored.buffer_capacity),
         std::to_string(config_.buffer_capacity));
  // per-rank buffers cannot be dealt out to another number of ranks
  const int stored_ranks = in.Has("ranks") ? static_cast<int>(in.GetInt("ranks")) : 1;
  if ((stored_ranks > 1 || PerRankState()) && stored_ranks != ranks())
    in.Fail("ranks", RanksMismatch(stored_ranks, ranks()));
  const int64_t iteration = in.GetInt("counters.iteration");

  // read everything into copies first, so a bad field leaves the trainer as it was
  std::vector<TransitionPolicy> transitions = transitions_;
  std::vector<rl::Adam> transition_adam = transition_adam_;
  std::vector<ProximityPredictor> predictors = predictors_;
  std::vector<rl::Adam> predictor_adam = predictor_adam_;
  std::vector<ProximityBuffers> buffers = buffers_;
  for (int p = 0; p < num_primitives(); ++p) {
    GetTransition(in, p, &transitions[p]);
    GetAdam(in, ModelField("tp", p, "adam"), &transition_adam[p]);
  }
  for (size_t p = 0; p < predictors.size(); ++p) {
    const int i = static_cast<int>(p);
    GetPredictor(in, i, &predictors[p]);
    GetAdam(in, ModelField("pp", i, "adam"), &predictor_adam[p]);
    if (in.GetInt(ModelField("pp", i, "initiation.rows")) != initiation_rows_[p] ||
        static_cast<uint32_t>(in.GetInt(ModelField("pp", i, "initiation.crc"))) !=
            initiation_crc_[p])
      in.Fail(ModelField("pp", i, "initiation.rows"),
              "the run was trained with another initiation set for " + primitive_specs_[p].task);
    if (stored_ranks > 1 || !HasBufferFields(in, i)) continue;  // per rank, or saved without
    GetBufferFields(in, i, config_.buffer_capacity, &buffers[p]);
  }
  const Rng::State update = rl::GetRngState(in, "rng.update");
  std::vector<Rng::State> predictor_rngs;
  if (stored_ranks > 1) {
    const std::vector<std::string> files = in.GetStrings("ranks.files");
    if (static_cast<int>(files.size()) != stored_ranks)
      in.Fail("ranks.files", std::to_string(files.size()) + " files for " +
                                 std::to_string(stored_ranks) + " ranks");
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    LoadRankState((dir / files[comm().rank()]).string(), static_cast<int>(iteration),
                  &predictor_rngs, &buffers);
  } else {
    for (size_t p = 0; p < predictor_rngs_.size(); ++p)
      predictor_rngs.push_back(rl::GetRngState(in, "rng.predictor." + std::to_string(p)));
  }
  std::vector<Rng::State> worker_rngs;
  for (const auto& w : workers_)
    worker_rngs.push_back(rl::GetRngState(in, "worker." + std::to_string(w->index) + ".rng"));
  const int64_t env_steps = in.GetInt("counters.env_steps");
  const double wall_s = in.GetDouble("counters.wall_s");
  std::vector<std::pair<std::string, std::string>> meta = rl::GetTextPairs(in, "meta");

  // commit (the controllers hold pointers to the models, so assign element-wise)
  for (size_t p = 0; p < transitions.size(); ++p) transitions_[p] = std::move(transitions[p]);
  transition_adam_ = std::move(transition_adam);
  for (size_t p = 0; p < predictors.size(); ++p) predictors_[p] = std::move(predictors[p]);
  predictor_adam_ = std::move(predictor_adam);
  buffers_ = std::move(buffers);
  update_rng_.SetState(update);
  for (size_t p = 0; p < predictor_rngs_.size(); ++p)
    predictor_rngs_[p].SetState(predictor_rngs[p]);
  for (size_t w = 0; w < workers_.size(); ++w) workers_[w]->rng.SetState(worker_rngs[w]);
  iteration_ = static_cast<int>(iteration);
  env_steps_ = env_steps;
  wall_s_ = wall_s;
  metadata_ = std::move(meta);
}

CompositeModels HrlModelSet::models() const {
  CompositeModels m;
  for (const TransitionPolicy& t : transitions) m.transitions.push_back(&t);
  for (const ProximityPredictor& p : predictors) m.predictors.push_back(&p);
  return m;
}

HrlModelSet LoadHrlModels(const std::string& path, const env::EnvSpec& complex_spec,
                          const std::vector<env::EnvSpec>& primitive_specs) {
  const rl::CheckpointReader in = rl::CheckpointReader::Open(path);
  ExpectSpec(in, complex_spec, primitive_specs);
  HrlModelSet set;
  set.config = ConfigFrom(in);
  set.metadata = rl::GetTextPairs(in, "meta");
  const HrlMethod method = set.config.Method();
  const int K = static_cast<int>(primitive_specs.size());
  Rng unused(0);
  if (UsesTransitions(method)) {
    for (int p = 0; p < K; ++p) {
      set.transitions.emplace_back(complex_spec, in.GetStrings(ModelField("tp", p, "input_groups")),
                                   p, K, set.config.transition, &unused);
      GetTransition(in, p, &set.transitions.back());
    }
  }
  if (UsesPredictors(method)) {
    for (int p = 0; p < K; ++p) {
      set.predictors.emplace_back(primitive_specs[p].obs_dim, set.config.proximity, &unused);
      GetPredictor(in, p, &set.predictors.back());
    }
  }
  return set;
}

bool IsHrlCheckpoint(const std::string& path) {
  try {
    const rl::CheckpointReader in = rl::CheckpointReader::Open(path);
    return in.Has("kind") && in.GetString("kind") == "hrl-trainer";
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace sb::hrl
