#pragma once
// The files a training run keeps in its directory (Trainer and HrlTrainer): progress.csv, one
// line per iteration, and checkpoint_NNNNN.sbck next to latest.sbck.
#include <fstream>
#include <string>

namespace sb::rl {

// Creates dir if needed and opens dir/progress.csv for appending, writing header first when the
// file is new or empty. Throws InputError naming the file when the directory cannot be made,
// the file cannot be opened, or its first line is not header (a run of another kind or of an
// older column layout: appending would mix columns).
std::ofstream OpenProgressCsv(const std::string& dir, const std::string& header);

// Rewrites the progress.csv at `path` (if it exists) to its header and the lines of iterations
// <= `iterations` (those a checkpoint holds), so a resumed run does not log lost iterations twice;
// empty lines are dropped. Throws InputError naming the file and line when a line's first field
// is not an iteration number (a corrupt or hand-edited file), leaving the file unchanged.
void TrimProgressCsv(const std::string& path, int iterations);

// dir/checkpoint_NNNNN.sbck, the checkpoint of `iteration` completed iterations.
std::string NumberedCheckpointPath(const std::string& dir, int iteration);

}  // namespace sb::rl
