#include "hsfanim/model/document.h"

namespace hsfanim::model {

const char* element_name(InterpKind kind) {
    switch (kind) {
        case InterpKind::pos: return "PosInterpolator";
        case InterpKind::quat_rot: return "QuatRotInterpolator";
        case InterpKind::axis_rot: return "AxisRotInterpolator";
        case InterpKind::scale: return "ScaleInterpolator";
        case InterpKind::color: return "ColorInterpolator";
        case InterpKind::seg_switch: return "SegSwitchInterpolator";
        case InterpKind::att_switch: return "AttSwitchInterpolator";
        case InterpKind::vertex_morph: return "VertexMorphInterpolator";
        case InterpKind::color_morph: return "ColorMorphInterpolator";
        case InterpKind::trail: return "TrailInterpolator";
        case InterpKind::matrix: return "MatrixInterpolator";
        case InterpKind::seg_move: return "SegMoveInterpolator";
        case InterpKind::instance_create: return "InstanceCreateInterpolator";
    }
    return "Interpolator";
}

namespace {
const Modifiers kNoModifiers;
}  // namespace

const Modifiers& Timeline::modifiers_of(const TimelineEntry& entry) const {
    return entry.extra < entry_modifiers.size() ? entry_modifiers[entry.extra] : kNoModifiers;
}

const Modifiers& Interpolator::modifiers_of(const Key& key) const {
    return key.extra < key_extras.size() ? key_extras[key.extra].modifiers : kNoModifiers;
}

std::string_view Interpolator::text_of(const Key& key) const {
    return key.has_text && key.extra < key_extras.size() ? std::string_view(key_extras[key.extra].text)
                                                         : std::string_view();
}

Offset Interpolator::text_at_of(const Key& key) const {
    return key.has_text && key.extra < key_extras.size() ? key_extras[key.extra].text_at : 0;
}

}  // namespace hsfanim::model
