#pragma once
// Atomic file output: write to "<path>.tmp.<pid>", flush, then rename over the target, so a
// crash or kill never leaves a half-written file under the final name.
#include <string>
#include <string_view>

namespace sb {

// Writes `contents` to `path` atomically. Throws InputError naming the path on any failure.
void WriteFileAtomic(const std::string& path, std::string_view contents);

// Reads a whole file; throws InputError naming the path if it cannot be read.
std::string ReadFile(const std::string& path);

// Removes the "<name>.tmp.<pid>" files in `dir` whose process no longer runs: what a kill -9
// inside a WriteFileAtomic leaves behind. Returns how many it removed.
int RemoveStaleTempFiles(const std::string& dir);

// Throws InputError unless `path`'s directory exists and a file can be created in it.
void CheckWritable(const std::string& path);

}  // namespace sb
