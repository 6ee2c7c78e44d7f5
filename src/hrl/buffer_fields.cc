#include "hrl/buffer_fields.h"

#include <bit>
#include <cstring>
#include <string>
#include <vector>

namespace sb::hrl {

namespace {

std::string FloatsToBytes(const std::vector<float>& v) {
  static_assert(std::endian::native == std::endian::little, "checkpoints are little-endian");
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
}

std::vector<float> BytesToFloats(const rl::CheckpointReader& in, const std::string& name,
                                 int64_t count) {
  const std::string bytes = in.GetString(name);
  if (static_cast<int64_t>(bytes.size()) != count * static_cast<int64_t>(sizeof(float)))
    in.Fail(name, std::to_string(bytes.size()) + " bytes, expected " +
                      std::to_string(count * sizeof(float)));
  std::vector<float> out(static_cast<size_t>(count));
  if (count > 0) std::memcpy(out.data(), bytes.data(), bytes.size());
  return out;
}

std::string Key(int p, const char* field) { return "buf." + std::to_string(p) + "." + field; }

}  // namespace

void PutBufferFields(int p, const ProximityBuffers& buffers, rl::CheckpointWriter* out) {
  const StateBuffer& s = buffers.success();
  const StateBuffer& f = buffers.failure();
  out->PutInt(Key(p, "success.size"), s.size());
  out->PutInt(Key(p, "success.head"), s.head());
  out->PutString(Key(p, "success.data"), FloatsToBytes(s.data()));
  out->PutString(Key(p, "success.labels"), FloatsToBytes(s.labels()));
  out->PutInt(Key(p, "failure.size"), f.size());
  out->PutInt(Key(p, "failure.head"), f.head());
  out->PutString(Key(p, "failure.data"), FloatsToBytes(f.data()));
}

bool HasBufferFields(const rl::CheckpointReader& in, int p) {
  return in.Has(Key(p, "success.size"));
}

void GetBufferFields(const rl::CheckpointReader& in, int p, int64_t capacity,
                     ProximityBuffers* buffers) {
  const int d = buffers->dim();
  const int64_t ns = in.GetInt(Key(p, "success.size"));
  const int64_t nf = in.GetInt(Key(p, "failure.size"));
  if (ns < 0 || ns > capacity) in.Fail(Key(p, "success.size"), "out of range");
  if (nf < 0 || nf > capacity) in.Fail(Key(p, "failure.size"), "out of range");
  buffers->mutable_success().SetState(BytesToFloats(in, Key(p, "success.data"), ns * d),
                                      BytesToFloats(in, Key(p, "success.labels"), ns), ns,
                                      in.GetInt(Key(p, "success.head")));
  buffers->mutable_failure().SetState(BytesToFloats(in, Key(p, "failure.data"), nf * d), {}, nf,
                                      in.GetInt(Key(p, "failure.head")));
}

}  // namespace sb::hrl
