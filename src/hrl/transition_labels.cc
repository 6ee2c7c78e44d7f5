#include "hrl/transition_labels.h"

#include "common/error.h"

namespace sb::hrl {

std::vector<LabelledState> LabelTransition(const TransitionRecord& record,
                                           const ProximityLabelConfig& config) {
  SB_CHECK(record.resolved, "labelling a transition whose outcome is not known");
  SB_CHECK(!(record.success && record.ended_by_episode),
           "a transition cut by the episode end cannot be a success");
  std::vector<LabelledState> out;
  const int T = record.env_steps();
  for (size_t i = 0; i < record.entries.size(); ++i) {
    LabelledState s{&record.entries[i].obs, record.success, 0.0};
    if (record.success) s.label = ProximityLabel(config, T - static_cast<int>(i));
    out.push_back(s);
  }
  if (record.ended_by_episode) out.push_back({&record.final_obs, false, 0.0});
  return out;
}

void AddTransitionToBuffers(const TransitionRecord& record, const ProximityLabelConfig& config,
                            ProximityBuffers* buffers) {
  for (const LabelledState& s : LabelTransition(record, config)) {
    if (s.success)
      buffers->AddSuccess(*s.state, s.label);
    else
      buffers->AddFailure(*s.state);
  }
}

}  // namespace sb::hrl
