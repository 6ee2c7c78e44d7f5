#pragma once
// One primitive's replay buffers as checkpoint records (rl/checkpoint.h container), shared by
// the HRL checkpoint (one process) and the per-rank files of a run over ranks:
//   buf.<p>.{success,failure}.{size,head,data}, buf.<p>.success.labels
// (float32 rows as raw little-endian bytes; the initiation set is not stored, it comes from
// its file).
#include <cstdint>

#include "hrl/proximity_buffers.h"
#include "rl/checkpoint.h"

namespace sb::hrl {

void PutBufferFields(int p, const ProximityBuffers& buffers, rl::CheckpointWriter* out);
// Whether `in` holds primitive p's buffers (a checkpoint saved without them has none).
bool HasBufferFields(const rl::CheckpointReader& in, int p);
// Restores p's FIFOs into *buffers (its dim and initiation set kept); InputError naming the
// field when a size is out of [0, capacity] or the data do not match it.
void GetBufferFields(const rl::CheckpointReader& in, int p, int64_t capacity,
                     ProximityBuffers* buffers);

}  // namespace sb::hrl
