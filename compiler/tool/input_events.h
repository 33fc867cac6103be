// Input events for playback (play --events, plot --events): a JSON list
// [{"tick": T, "event": "ONLCLICK", "target": PATH}], and the names by which
// the command line refers to targets.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"

namespace hsfanim::tool {

struct InputEventAt {
    double tick = 0;
    rt::InputEvent event = rt::InputEvent::click;
    std::uint32_t target = 0;
    std::string name;         // as written: "ONLCLICK"
    std::string target_name;  // as written: "TOB:button"
};

/// A target's resolved path (Program::target_path), e.g. "SPATH:MODEL/door".
[[nodiscard]] std::string target_path(const rt::Program& p, std::uint32_t target);

/// The target that `name` names: its resolved path, or "TOB:" and its
/// TargetObject's Name. nullopt when none does.
[[nodiscard]] std::optional<std::uint32_t> find_target(const rt::Program& p, const std::string& name);

/// A colour component's name in output: "diffuse", "specular",
/// "transmission", "all" ("?" for a value the schema does not define).
[[nodiscard]] const char* component_name(std::uint8_t component);

/// Every name find_target accepts, in target order (for "did you mean").
[[nodiscard]] std::vector<std::string> target_names(const rt::Program& p);

/// Reads the events of `file` into `out`, sorted by tick (stably); returns
/// why not (a message naming the file) when it cannot.
[[nodiscard]] std::optional<std::string> read_events(const std::string& file, const rt::Program& p,
                                                     std::vector<InputEventAt>& out);

}  // namespace hsfanim::tool
