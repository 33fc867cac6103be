#include "hsfanim/model/document.h"

#include <cassert>
#include <cstddef>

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

std::int64_t Timeline::tick_at(std::size_t i) const {
    if (dropped_entries == 0 || i == 0) return entries[i].tick;
    assert(i > dropped_entries);
    return entries[i - dropped_entries].tick;
}

void Timeline::drop_entries() {
    if (entries.size() <= 1 + kept_tail) return;
    const std::size_t drop = entries.size() - 1 - kept_tail;
    std::vector<TimelineEntry> kept;
    kept.reserve(1 + kept_tail);
    kept.push_back(entries.front());
    kept.insert(kept.end(), entries.end() - static_cast<std::ptrdiff_t>(kept_tail), entries.end());
    for (TimelineEntry& e : kept) e.extra = TimelineEntry::no_extra;  // their modifiers go too
    entries.swap(kept);
    std::vector<Modifiers>().swap(entry_modifiers);
    dropped_entries += drop;
}

const Modifiers& Interpolator::modifiers_of(const Key& key) const {
    return key.extra < key_extras.size() ? key_extras[key.extra].modifiers : kNoModifiers;
}

std::string_view Interpolator::text_of(const Key& key) const {
    return key.has_text && key.extra < key_extras.size() ? std::string_view(key_extras[key.extra].text)
                                                         : std::string_view();
}

void Interpolator::drop_keys(Interpolator& storage) {
    dropped_keys += keys.size();
    storage.keys = std::move(keys);
    storage.numbers = std::move(numbers);
    storage.key_extras = std::move(key_extras);
    keys = {};
    numbers = {};
    key_extras = {};
    storage.keys.clear();
    storage.numbers.clear();
    storage.key_extras.clear();
}

Offset Interpolator::text_at_of(const Key& key) const {
    return key.has_text && key.extra < key_extras.size() ? key_extras[key.extra].text_at : 0;
}

}  // namespace hsfanim::model
