#include "dist/rank_checks.h"

#include <chrono>
#include <filesystem>
#include <sstream>
#include <vector>

#include <unistd.h>

#include "common/atomic_file.h"
#include "dist/build_identity.h"

namespace sb::dist {

namespace fs = std::filesystem;

RankIdentity ThisRankIdentity(const std::string& config_text, const std::string& task,
                              int task_version) {
  return {Fnv1aHex(config_text), task + " v" + std::to_string(task_version), ExecutableDigest()};
}

void RequireRanksAgree(rl::Collective& comm, const RankIdentity& mine,
                       const std::string& config_what) {
  const std::string fields[3] = {mine.config, mine.task, mine.binary};
  std::string packed;
  for (const std::string& f : fields) packed += f + "\n";
  const std::vector<std::string> all = comm.AllGather(packed);
  std::string problem;
  if (all[comm.rank()] != all[0]) {
    std::istringstream first(all[0]);
    std::string theirs[3];
    for (std::string& t : theirs) std::getline(first, t);
    const std::string what[3] = {"configuration and flags (" + config_what + ")", "task version",
                                 "skillbridge binary (digest of the executable)"};
    for (int k = 0; k < 3 && problem.empty(); ++k)
      if (fields[k] != theirs[k])
        problem = "its " + what[k] + " is " + fields[k] + ", rank 0's is " + theirs[k] +
                  ": every rank must run the same build with the same command";
  }
  rl::RequireAllRanksOk(comm, problem);
}

void RequireSharedRunDir(rl::Collective& comm, const std::string& run_dir) {
  const std::string token_path = run_dir + "/.mpi_token";
  std::string token;
  if (comm.rank() == 0) {
    token = Fnv1aHex(std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) +
                     "/" + std::to_string(::getpid()));
    fs::create_directories(run_dir);
    WriteFileAtomic(token_path, token);
  }
  token = comm.AllGather(token)[0];
  std::string problem;
  if (comm.rank() != 0) {
    std::string seen;
    if (fs::exists(token_path)) seen = ReadFile(token_path);
    if (seen != token) {
      char host[256] = "?";
      gethostname(host, sizeof(host) - 1);
      problem = "--run " + run_dir + ": on host " + host + " this rank does not see " + token_path +
                " that rank 0 wrote" + (seen.empty() ? std::string() : " (it sees another token)") +
                ": every rank needs the same run directory, shared or synced "
                "(docs/distributed.md)";
    }
  }
  // every rank has read (or failed to read) the token before rank 0 removes it
  try {
    rl::RequireAllRanksOk(comm, problem);
  } catch (...) {
    if (comm.rank() == 0) fs::remove(token_path);
    throw;
  }
  if (comm.rank() == 0) fs::remove(token_path);
}

}  // namespace sb::dist
