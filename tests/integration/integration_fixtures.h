#pragma once
// Shared helpers of the integration tests: a temporary directory, a command's output, ffprobe
// (tests/support/test_files.h).
#include <string>

#include "app/render_episode.h"
#include "support/test_files.h"

namespace sb::testing {

// A scratch directory kept under $SB_INTEGRATION_TEST_OUT/<name> if that is set.
class TestDir : public ScratchDir {
 public:
  explicit TestDir(const std::string& name)
      : ScratchDir(name, "SB_INTEGRATION_TEST_OUT", "sb_integration_") {}
};

// A small, quick render to `out`: width x height pixels, no supersampling, at most max_steps env
// steps per episode (the task and everything else as the caller sets them).
inline app::RenderEpisodeConfig SmallRender(const std::string& out, int width, int height,
                                            int max_steps) {
  app::RenderEpisodeConfig c;
  c.out = out;
  c.width = width;
  c.height = height;
  c.supersample = 1;
  c.max_steps = max_steps;
  return c;
}

}  // namespace sb::testing
