#pragma once
// The checks a command makes before a run spans ranks (docs/distributed.md, "Bad input"): that
// every rank runs the same binary on the same task and configuration, and that every rank sees
// the run directory rank 0 writes. Each is collective: every rank calls it, and when any rank
// finds a problem every rank throws rl::AgreedInputError with it, so rank 0 alone reports it.
#include <string>

#include "rl/collective.h"

namespace sb::dist {

// What a rank runs, compared field by field with rank 0's.
struct RankIdentity {
  std::string config;  // a digest of the resolved configuration and the flags
  std::string task;    // "<task> v<version>"
  std::string binary;  // ExecutableDigest()
};
// This process's identity: config_text digested (Fnv1aHex), the executable's digest.
RankIdentity ThisRankIdentity(const std::string& config_text, const std::string& task,
                              int task_version);
// config_what names what the config digest covers, for the message.
void RequireRanksAgree(rl::Collective& comm, const RankIdentity& mine,
                       const std::string& config_what);

// Rank 0 writes a token into run_dir (created) and every other rank must read it back; the
// token is removed afterwards.
void RequireSharedRunDir(rl::Collective& comm, const std::string& run_dir);

}  // namespace sb::dist
