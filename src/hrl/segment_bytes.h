#pragma once
// A worker's composite segment as bytes, so that ranks can exchange their workers' segments
// (HrlTrainer over ranks, docs/distributed.md) and every rank processes the whole iteration in
// worker order. Every field is kept bit for bit (doubles as their IEEE-754 patterns); the bytes
// are for another rank of the same build, not a file format.
#include <string>
#include <vector>

#include "hrl/composite_rollout.h"

namespace sb::hrl {

// Appends segment to *out.
void AppendSegmentBytes(const CompositeSegment& segment, std::string* out);
// The segments AppendSegmentBytes wrote into bytes, in order; `count` of them. LogicError when
// the bytes do not hold exactly that (another build, a truncated message).
std::vector<CompositeSegment> SegmentsFromBytes(const std::string& bytes, int count,
                                                const std::string& source);

}  // namespace sb::hrl
