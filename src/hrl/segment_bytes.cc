#include "hrl/segment_bytes.h"

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "common/error.h"

namespace sb::hrl {

namespace {

class Writer {
 public:
  explicit Writer(std::string* out) : out_(out) {}
  template <class T>
  void Put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_->append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void PutVector(const Eigen::VectorXd& v) {
    Put<int64_t>(v.size());
    out_->append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }

 private:
  std::string* out_;
};

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& source) : bytes_(bytes), source_(source) {}
  template <class T>
  T Get() {
    Need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  Eigen::VectorXd GetVector() {
    const auto n = Get<int64_t>();
    SB_CHECK(n >= 0, source_ << ": a vector of " << n << " values");
    Need(static_cast<size_t>(n) * sizeof(double));
    Eigen::VectorXd v(n);
    if (n > 0) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(double));
    at_ += n * sizeof(double);
    return v;
  }
  bool AtEnd() const { return at_ == bytes_.size(); }

 private:
  void Need(size_t n) const {
    SB_CHECK(at_ + n <= bytes_.size(), source_ << ": segment bytes end early (" << bytes_.size()
                                               << " bytes, need " << at_ + n << ")");
  }
  const std::string& bytes_;
  const std::string& source_;
  size_t at_ = 0;
};

void PutEntry(const TransitionEntry& e, Writer* w) {
  w->PutVector(e.obs);
  w->PutVector(e.action);
  w->Put<int32_t>(e.terminate);
  w->Put<uint8_t>(e.action_taken);
  w->Put<uint8_t>(e.decided);
  w->Put(e.value);
  w->Put(e.proximity);
  w->Put(e.env_reward);
  w->Put(e.reward);
  w->Put<uint8_t>(e.done);
}

TransitionEntry GetEntry(Reader* r) {
  TransitionEntry e;
  e.obs = r->GetVector();
  e.action = r->GetVector();
  e.terminate = r->Get<int32_t>();
  e.action_taken = r->Get<uint8_t>() != 0;
  e.decided = r->Get<uint8_t>() != 0;
  e.value = r->Get<double>();
  e.proximity = r->Get<double>();
  e.env_reward = r->Get<double>();
  e.reward = r->Get<double>();
  e.done = r->Get<uint8_t>() != 0;
  return e;
}

}  // namespace

void AppendSegmentBytes(const CompositeSegment& s, std::string* out) {
  Writer w(out);
  w.Put<int64_t>(static_cast<int64_t>(s.transitions.size()));
  for (const TransitionRecord& t : s.transitions) {
    w.Put<int32_t>(t.primitive);
    w.Put<int32_t>(t.previous);
    w.Put<int64_t>(static_cast<int64_t>(t.entries.size()));
    for (const TransitionEntry& e : t.entries) PutEntry(e, &w);
    w.Put<uint8_t>(t.ended_by_episode);
    w.PutVector(t.final_obs);
    w.Put(t.final_proximity);
    w.Put<uint8_t>(t.resolved);
    w.Put<uint8_t>(t.success);
  }
  SB_CHECK(s.timeline.size() == s.timeline_entry.size(), "segment timeline and index differ");
  w.Put<int64_t>(static_cast<int64_t>(s.timeline.size()));
  for (size_t k = 0; k < s.timeline.size(); ++k) {
    const TimelineRow& row = s.timeline[k];
    w.Put<int32_t>(row.transition);
    w.Put(row.reward);
    w.Put(row.value);
    w.Put<uint8_t>(row.done);
    w.Put<int32_t>(s.timeline_entry[k].first);
    w.Put<int32_t>(s.timeline_entry[k].second);
  }
  w.Put<int64_t>(static_cast<int64_t>(s.episodes.size()));
  for (const rl::EpisodeRecord& e : s.episodes) {
    w.Put(e.episode_return);
    w.Put<int32_t>(e.length);
    w.Put<int32_t>(e.successes);
  }
  w.Put<int64_t>(s.env_steps);
  w.Put<int32_t>(s.physics_diverged);
}

std::vector<CompositeSegment> SegmentsFromBytes(const std::string& bytes, int count,
                                                const std::string& source) {
  Reader r(bytes, source);
  std::vector<CompositeSegment> out(count);
  for (CompositeSegment& s : out) {
    s.transitions.resize(static_cast<size_t>(r.Get<int64_t>()));
    for (TransitionRecord& t : s.transitions) {
      t.primitive = r.Get<int32_t>();
      t.previous = r.Get<int32_t>();
      t.entries.resize(static_cast<size_t>(r.Get<int64_t>()));
      for (TransitionEntry& e : t.entries) e = GetEntry(&r);
      t.ended_by_episode = r.Get<uint8_t>() != 0;
      t.final_obs = r.GetVector();
      t.final_proximity = r.Get<double>();
      t.resolved = r.Get<uint8_t>() != 0;
      t.success = r.Get<uint8_t>() != 0;
    }
    const auto rows = static_cast<size_t>(r.Get<int64_t>());
    s.timeline.resize(rows);
    s.timeline_entry.resize(rows);
    for (size_t k = 0; k < rows; ++k) {
      TimelineRow& row = s.timeline[k];
      row.transition = r.Get<int32_t>();
      row.reward = r.Get<double>();
      row.value = r.Get<double>();
      row.done = r.Get<uint8_t>() != 0;
      s.timeline_entry[k].first = r.Get<int32_t>();
      s.timeline_entry[k].second = r.Get<int32_t>();
    }
    s.episodes.resize(static_cast<size_t>(r.Get<int64_t>()));
    for (rl::EpisodeRecord& e : s.episodes) {
      e.episode_return = r.Get<double>();
      e.length = r.Get<int32_t>();
      e.successes = r.Get<int32_t>();
    }
    s.env_steps = r.Get<int64_t>();
    s.physics_diverged = r.Get<int32_t>();
  }
  SB_CHECK(r.AtEnd(), source << ": " << count << " segments leave bytes over");
  return out;
}

}  // namespace sb::hrl
