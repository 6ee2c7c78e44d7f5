#include "rl/widen_inputs.h"

#include <vector>

namespace sb::rl {

namespace {

struct InputSlot {
  int offset = 0, size = 0;
};

// Where each of the normaliser's groups sits in the network input (groups in feeding order).
std::vector<InputSlot> Slots(const ObsNormalizer& norm) {
  std::vector<InputSlot> slots;
  int offset = 0;
  for (const auto& g : norm.groups()) {
    slots.push_back({offset, g.size});
    offset += g.size;
  }
  return slots;
}

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  for (size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<int>(k);
  return -1;
}

void CheckShape(const Mlp& donor, const Mlp& fresh, const std::string& field,
                const WidenFailure& fail) {
  std::vector<int> d = donor.layer_sizes(), f = fresh.layer_sizes();
  d.front() = f.front() = 0;  // the input sizes differ by design
  if (d != f) fail(field + ".layer_sizes", "other hidden or output layers than this run's");
  if (donor.activations() != fresh.activations())
    fail(field + ".activations", "not this run's activations");
}

// Every layer of donor, but W_0's columns moved to the fresh network's input layout; the
// columns of groups the donor lacks stay zero.
void CopyWidened(const Mlp& donor, const std::vector<InputSlot>& donor_slots,
                 const std::vector<int>& donor_group_of, const std::vector<InputSlot>& slots,
                 Mlp* out) {
  for (int l = 0; l < out->num_layers(); ++l) {
    out->mutable_b(l) = donor.b(l);
    if (l > 0) out->mutable_W(l) = donor.W(l);
  }
  auto w0 = out->mutable_W(0);
  w0.setZero();
  const auto donor_w0 = donor.W(0);
  for (size_t g = 0; g < slots.size(); ++g) {
    const int k = donor_group_of[g];
    if (k < 0) continue;
    w0.middleCols(slots[g].offset, slots[g].size) =
        donor_w0.middleCols(donor_slots[k].offset, donor_slots[k].size);
  }
}

}  // namespace

ActorCritic WidenInputs(const ActorCritic& donor, const ActorCritic& fresh,
                        const WidenFailure& fail) {
  if (donor.act_dim() != fresh.act_dim()) fail("act_dim", "another action size than this run's");
  if (donor.base_controller() != fresh.base_controller())
    fail("config network.base_controller",
         "'" + donor.base_controller() + "', not this run's '" + fresh.base_controller() + "'");
  CheckShape(donor.pi(), fresh.pi(), "policy.pi", fail);
  CheckShape(donor.vf(), fresh.vf(), "policy.vf", fail);

  const auto& names = fresh.input_groups();
  const auto& donor_names = donor.input_groups();
  const auto& groups = fresh.normalizer().groups();
  const auto& donor_groups = donor.normalizer().groups();
  for (size_t k = 0; k < donor_names.size(); ++k) {
    const int g = IndexOf(names, donor_names[k]);
    if (g < 0)
      fail("policy.input_groups", "the donor reads group '" + donor_names[k] +
                                      "', which this run's policy does not (a warm start may "
                                      "add input groups, not drop them)");
    if (groups[g].size != donor_groups[k].size)
      fail("obs_groups.sizes", "group '" + donor_names[k] + "' has " +
                                   std::to_string(donor_groups[k].size) + " entries, this run's " +
                                   std::to_string(groups[g].size));
  }
  std::vector<int> donor_group_of;
  for (const auto& name : names) donor_group_of.push_back(IndexOf(donor_names, name));

  ActorCritic out = fresh;
  const std::vector<InputSlot> slots = Slots(fresh.normalizer());
  const std::vector<InputSlot> donor_slots = Slots(donor.normalizer());
  CopyWidened(donor.pi(), donor_slots, donor_group_of, slots, &out.mutable_pi());
  CopyWidened(donor.vf(), donor_slots, donor_group_of, slots, &out.mutable_vf());
  out.mutable_logstd() = donor.logstd();
  for (size_t g = 0; g < names.size(); ++g)
    if (donor_group_of[g] >= 0)
      out.mutable_normalizer().mutable_stats()[g] = donor.normalizer().stats()[donor_group_of[g]];
  return out;
}

}  // namespace sb::rl
