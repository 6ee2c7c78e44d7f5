// An HRL run's config.toml: every field reads back as written, text fields quoted even when
// empty, and a base controller for the transition policies is refused.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>

#include "app/hrl_run.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "hrl/skill_library.h"

namespace sb::app {
namespace {

TEST_CASE("hrl run config: written and read back field for field; empty text is quoted") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sb_hrl_config_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  HrlRunConfig config{.task = "walker-patrol", .skills_dir = "robots/walker2d/skills", .hrl = {}};
  config.hrl.transition_exclude_groups = "";
  const std::string text = FormatHrlRunConfig(config);
  CHECK(text.find("transition.network.base_controller = \"\"\n") != std::string::npos);
  CHECK(text.find("transition_exclude_groups = \"\"\n") != std::string::npos);
  WriteFileAtomic((dir / hrl::kRunConfigFile).string(), text);
  const HrlRunConfig back = ReadHrlRunConfig(dir.string());
  CHECK(back.task == config.task);
  CHECK(hrl::HrlConfigToStrings(back.hrl) == hrl::HrlConfigToStrings(config.hrl));
  std::filesystem::remove_all(dir);

  hrl::HrlConfig with_base;
  with_base.transition.network.base_controller = "stateless-pick";
  CHECK_THROWS_WITH_AS(with_base.Validate(),
                       doctest::Contains("field 'transition.network.base_controller'"), InputError);
}

}  // namespace
}  // namespace sb::app
