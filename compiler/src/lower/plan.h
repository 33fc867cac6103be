// The plan: the compiled document as plain C++ values, in the order and shape
// of schema/hsfanim.fbs, before any byte is written. Making the plan (plan.cpp,
// targets.cpp, keys.cpp) decides every value and refuses what the format
// cannot hold; emitting it (emit.cpp) only serialises. Internal to
// hsfanim::lower.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hsfanim/check/resolve.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/lower/lower.h"
#include "refusal.h"

namespace hsfanim::lower {

struct PlanSubTarget {
    std::string name;
    fb::SubTargetType type = fb::SubTargetType::Geometry;
    std::vector<std::uint32_t> indices;
};

struct PlanTarget {
    fb::TargetKind kind = fb::TargetKind::None;
    std::string descriptor;
    std::int64_t id = 0;
    fb::CameraRole camera = fb::CameraRole::None;
    std::string name;
    std::optional<fb::Vec3> pivot;
    std::optional<fb::Quat> rotation;
    std::optional<fb::Vec3> scale;
    bool collision = false;
    std::vector<PlanSubTarget> sub_targets;
};

/// Per-item modifier vectors, each empty when every item has the default
/// (so that emit writes it only where used).
struct PlanModifiers {
    std::vector<fb::Modifier> modifiers;
    std::vector<fb::Tcb> tcb;
    std::vector<std::int32_t> spins;
};

struct PlanTimeline {
    std::vector<std::uint32_t> ticks;
    PlanModifiers mods;  // spins always empty
    // Packed ticks (packing.cpp): tick_keys empty, `ticks` are written;
    // otherwise tick_base .. tick_keys are, and `ticks` stay as the reference.
    std::uint32_t tick_base = 0;
    std::uint8_t tick_bits = 0;
    std::vector<std::uint8_t> tick_keys;

    [[nodiscard]] bool packed() const { return !tick_keys.empty(); }
};

struct PlanInterpolator {
    fb::InterpolatorKind kind = fb::InterpolatorKind::Pos;
    std::string name;
    std::uint32_t key_count = 0;
    std::uint32_t keys_per_tick = 1;
    std::vector<float> values;
    std::vector<std::uint32_t> strings;
    PlanModifiers mods;
    std::optional<fb::Vec3> axis;
    bool follow_path = false;
    std::optional<fb::Vec3> direction;
    fb::ColorComponent color_component = fb::ColorComponent::Diffuse;
    std::vector<std::string> geom_types;
    fb::TrailType trail_type = fb::TrailType::Forward;
    std::string trail_color;
    std::int32_t trail_weight = 1;
    std::string trail_style;
    bool use_findex = false;
    // Quantized keys (quantize.cpp). quant_bits 0: the keys are `values`;
    // otherwise they are quant_*, and `values` (kept as the exact fallback)
    // is not written.
    std::uint8_t quant_bits = 0;
    std::vector<float> quant_min, quant_step;
    std::vector<std::uint8_t> quant_keys;
    // Decimal keys (decimal.cpp), the exact default: dec_base empty, the keys
    // are `values`; otherwise, unless quantized, they are dec_*, and `values`
    // (kept for quantization and as the reference) is not written.
    std::uint8_t dec_digits = 0;
    std::vector<std::int32_t> dec_base;
    std::vector<std::uint8_t> dec_bits;
    std::vector<std::uint8_t> dec_keys;

    [[nodiscard]] bool quantized() const { return quant_bits != 0; }
    [[nodiscard]] bool decimal() const { return quant_bits == 0 && !dec_base.empty(); }
};

struct PlanAnimation {
    std::string name;
    std::int32_t parent = -1;
    std::uint32_t child_count = 0;
    std::uint32_t descendant_count = 0;
    std::int32_t target = -1;
    std::int32_t timeline = -1;
    std::uint32_t first_interpolator = 0;
    std::uint32_t interpolator_count = 0;
    std::int32_t instance_of = -1;
    std::uint32_t loop = 0;
    bool rloop = false;
    std::uint32_t delay = 0;
    bool active = true;
    std::uint32_t current_tick = 0;
    std::uint32_t accel_time = 0;
    std::uint32_t decel_time = 0;
};

/// A Condition's or Action's resolved Target.
struct PlanRef {
    fb::RefKind kind = fb::RefKind::None;
    std::int32_t index = -1;
};

struct PlanCondition {
    fb::Event event = fb::Event::OnLClick;
    PlanRef target;
    std::string value;
    bool invert = false;
    bool idle_only = false;
};

struct PlanAction {
    fb::ActionType type = fb::ActionType::Activate;
    std::string type_name;
    PlanRef target;
    std::string target_text;
    std::string value;
    std::uint32_t value_delay = 0;
    std::uint32_t delay = 0;
};

// A Sensor's Name is not stored: its only use, SSR: references, is resolved
// into `PlanRef` indices (schema: Sensor.name is deprecated).
struct PlanSensor {
    bool active = true;
    std::uint32_t delay = 0;
    std::vector<PlanCondition> conditions;
    std::vector<PlanAction> actions;
};

struct Plan {
    std::string name, version, vendor, file;
    std::uint32_t ticks_per_second = 10;
    std::uint32_t delay = 0;
    std::vector<std::string> strings;
    std::vector<PlanTarget> targets;
    std::vector<PlanTimeline> timelines;
    std::vector<PlanInterpolator> interpolators;
    std::vector<PlanAnimation> animations;
    std::vector<PlanSensor> sensors;
};

/// Decides every value of the compiled document (see lower.h). Refusals go
/// to `refusal`; the plan is meaningless once refusal.refused().
[[nodiscard]] Plan make_plan(const model::Document& doc, const check::Resolved& resolved, Refusal& refusal);

/// The format minor a plan needs: the lowest whose features it uses.
[[nodiscard]] inline std::uint16_t format_minor_of(const Plan& plan) {
    std::uint16_t minor = format_minor;
    for (const PlanTimeline& t : plan.timelines) {
        if (t.packed()) return format_minor_decimal;
    }
    for (const PlanInterpolator& i : plan.interpolators) {
        if (i.decimal()) return format_minor_decimal;
        if (i.quantized()) minor = format_minor_quantized;
    }
    return minor;
}

/// Serialises a plan into a finished "HSFA" FlatBuffer followed by its
/// integrity trailer (emit.cpp); with `sizes`, records the bytes of each
/// section.
[[nodiscard]] std::vector<std::uint8_t> emit(const Plan& plan, SectionSizes* sizes = nullptr);

}  // namespace hsfanim::lower
