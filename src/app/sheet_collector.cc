#include "app/sheet_collector.h"

#include <algorithm>

#include "common/error.h"

namespace sb::app {
namespace {

// count indices spread evenly over [0, n), first and last included when count >= 2.
std::vector<int> EvenPicks(int n, int count) {
  std::vector<int> picks;
  if (count <= 0 || n <= 0) return picks;
  if (count >= n) {
    for (int i = 0; i < n; ++i) picks.push_back(i);
    return picks;
  }
  for (int i = 0; i < count; ++i)
    picks.push_back(count == 1 ? 0
                               : static_cast<int>((static_cast<long>(i) * (n - 1)) / (count - 1)));
  return picks;
}

}  // namespace

SheetCollector::SheetCollector(const SheetCollectorOptions& options) : options_(options) {
  if (options_.slots < 1)
    throw InputError("contact sheet: slots " + std::to_string(options_.slots) + ": must be >= 1");
  if (options_.columns < 1)
    throw InputError("contact sheet: columns " + std::to_string(options_.columns) +
                     ": must be >= 1");
}

render::Image SheetCollector::Thumb(const render::Image& frame) const {
  const int width = options_.thumb_width > 0 ? options_.thumb_width : std::max(1, frame.width / 2);
  const int height = std::max(
      1, static_cast<int>(static_cast<long>(frame.height) * width / std::max(1, frame.width)));
  return render::Resize(frame, width, height);
}

void SheetCollector::Add(const render::Image& frame, std::string label, bool marked) {
  const int order = offered_++;
  if (marked) {
    marked_.push_back({order, Thumb(frame), std::move(label), true});
    return;
  }
  last_ = {order, Thumb(frame), std::move(label), false};
  if (order % stride_ != 0) return;
  sampled_.push_back(last_);
  if (static_cast<int>(sampled_.size()) >= 2 * options_.slots) {
    // keep every other one: the survivors are the multiples of the doubled stride
    stride_ *= 2;
    std::erase_if(sampled_, [&](const Entry& e) { return e.order % stride_ != 0; });
  }
}

render::Image SheetCollector::Build() const {
  if (offered_ == 0) throw InputError("contact sheet: no frames were rendered");
  std::vector<const Entry*> chosen;
  const int marked = static_cast<int>(marked_.size());
  for (int i : EvenPicks(marked, options_.slots)) chosen.push_back(&marked_[i]);
  const int free_slots = options_.slots - static_cast<int>(chosen.size());
  std::vector<const Entry*> pool;
  for (const Entry& e : sampled_) pool.push_back(&e);
  if (!last_.thumb.empty() && (pool.empty() || pool.back()->order < last_.order))
    pool.push_back(&last_);
  for (int i : EvenPicks(static_cast<int>(pool.size()), free_slots)) chosen.push_back(pool[i]);
  std::sort(chosen.begin(), chosen.end(),
            [](const Entry* a, const Entry* b) { return a->order < b->order; });

  std::vector<render::Image> thumbs;
  std::vector<std::string> labels;
  for (const Entry* e : chosen) {
    render::Image t = e->thumb;
    if (e->marked) {
      const int b = std::min({options_.mark_px, t.width / 2, t.height / 2});
      render::FillRect(&t, 0, 0, t.width, b, options_.mark_color);
      render::FillRect(&t, 0, t.height - b, t.width, t.height, options_.mark_color);
      render::FillRect(&t, 0, 0, b, t.height, options_.mark_color);
      render::FillRect(&t, t.width - b, 0, t.width, t.height, options_.mark_color);
    }
    thumbs.push_back(std::move(t));
    labels.push_back(e->label);
  }
  render::ContactSheetOptions sheet;
  sheet.columns = std::min(options_.columns, static_cast<int>(thumbs.size()));
  sheet.thumb_width = thumbs.front().width;
  return render::MakeContactSheet(thumbs, labels, sheet);
}

}  // namespace sb::app
