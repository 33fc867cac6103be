#include "hsfanim/model/vocabulary.h"

#include <array>

namespace hsfanim::model {
namespace {

constexpr std::array<std::string_view, 22> kElements = {
    "Animdef", "BehaviorManager", "TargetObject", "SubTarget", "Animation", "Timeline",
    "PosInterpolator", "QuatRotInterpolator", "AxisRotInterpolator", "ScaleInterpolator",
    "ColorInterpolator", "SegSwitchInterpolator", "AttSwitchInterpolator", "VertexMorphInterpolator",
    "ColorMorphInterpolator", "TrailInterpolator", "MatrixInterpolator", "SegMoveInterpolator",
    "InstanceCreateInterpolator", "Sensor", "Condition", "Action",
};

constexpr std::array<std::string_view, 6> kAnimdef = {"Name", "Version", "Vendor", "TicksPerSecond", "Delay", "File"};
constexpr std::array<std::string_view, 6> kTargetObject = {"Name", "Path", "Pivot", "Collision", "Rotation", "Scale"};
constexpr std::array<std::string_view, 3> kSubTarget = {"Name", "Type", "Indices"};
constexpr std::array<std::string_view, 10> kAnimation = {"Name", "Target", "Loop", "RLoop", "Delay",
                                                         "Active", "InstanceOf", "CurrentTick", "AccelTime",
                                                         "DecelTime"};
constexpr std::array<std::string_view, 1> kTimeline = {"Modifiers"};
constexpr std::array<std::string_view, 2> kInterpolator = {"Name", "Modifiers"};
constexpr std::array<std::string_view, 4> kPos = {"Name", "Modifiers", "FollowPath", "Direction"};
constexpr std::array<std::string_view, 4> kColor = {"Name", "Modifiers", "Type", "GeomType"};
constexpr std::array<std::string_view, 6> kTrail = {"Name", "Modifiers", "Type", "Color", "Weight", "Style"};
constexpr std::array<std::string_view, 3> kColorMorph = {"Name", "Modifiers", "UseFIndex"};
constexpr std::array<std::string_view, 3> kSensor = {"Name", "Active", "Delay"};
constexpr std::array<std::string_view, 5> kCondition = {"Target", "Event", "Value", "Invert", "IdleOnly"};
constexpr std::array<std::string_view, 4> kAction = {"Target", "Type", "Value", "Delay"};

}  // namespace

std::span<const std::string_view> element_names() { return kElements; }

std::span<const std::string_view> attribute_names(std::string_view e) {
    if (e == "Animdef" || e == "BehaviorManager") return kAnimdef;
    if (e == "TargetObject") return kTargetObject;
    if (e == "SubTarget") return kSubTarget;
    if (e == "Animation") return kAnimation;
    if (e == "Timeline") return kTimeline;
    if (e == "PosInterpolator") return kPos;
    if (e == "ColorInterpolator") return kColor;
    if (e == "TrailInterpolator") return kTrail;
    if (e == "ColorMorphInterpolator") return kColorMorph;
    if (e == "Sensor") return kSensor;
    if (e == "Condition") return kCondition;
    if (e == "Action") return kAction;
    if (e.size() > 12 && e.substr(e.size() - 12) == "Interpolator") {
        for (std::string_view k : kElements) {
            if (k == e) return kInterpolator;
        }
    }
    return {};
}

std::string_view placement_hint(std::string_view e) {
    if (e == "Animdef" || e == "BehaviorManager") return "it is the root element";
    if (e == "TargetObject" || e == "Sensor") return "it belongs directly inside Animdef";
    if (e == "SubTarget") return "it belongs directly inside a TargetObject";
    if (e == "Animation") return "it belongs inside Animdef, a TargetObject or an Animation";
    if (e == "Condition" || e == "Action") return "it belongs directly inside a Sensor";
    if (e == "Timeline" || !attribute_names(e).empty()) return "it belongs directly inside an Animation";
    return "";
}

std::vector<std::string> to_strings(std::span<const std::string_view> names) {
    return {names.begin(), names.end()};
}

}  // namespace hsfanim::model
