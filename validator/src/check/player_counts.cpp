// The counts of rule C1 (hsfanim/check/player_counts.h).
//
// Decisions. runtime-min refuses a compiled file above any of these counts
// (rt::max_count), so a document above one must not lint clean. The counts
// here bound the compiled ones from above, so that what lints also opens:
// - animations: every Animation element (an instance is an animation);
// - channels: every animation's interpolators, an instance counting its
//   source's (it plays them on its own target), an unresolved instance none
//   (it is an INSTANCE_UNRESOLVED error already);
// - segment-switch keys: the keys of those channels that are
//   SegSwitchInterpolators (each frame, such a channel sets the visibility
//   of every segment its keys name);
// - targets: every TargetObject, plus every SPATH:, TID: or HKEY: descriptor
//   an Animation (after inheritance), a Condition or an Action names, each
//   distinct text once. The compiler merges descriptors by their meaning
//   (spacing, camera words), which only ever gives fewer; TOB: names a
//   TargetObject, never a new target. The distinct texts are only collected
//   when the plain count of descriptors is already above the limit.
// - conditions, actions: every element, also those of unknown events or
//   types, which the compiler drops.
// Each is reported once, at the element that goes past the limit (targets:
// at the root, since the count is of distinct texts).
#include "hsfanim/check/player_counts.h"

#include <string_view>
#include <unordered_set>

#include "hsfanim/check/limits.h"
#include "hsfanim/check/target.h"

namespace hsfanim::check {
namespace {

constexpr std::uint64_t kLimit = static_cast<std::uint64_t>(kMaxPlayerCount);
constexpr std::uint64_t kFrameLimit = static_cast<std::uint64_t>(kMaxFrameCount);

// Counts items one at a time and remembers the node that went past the limit.
struct Counter {
    const char* what;
    std::uint64_t limit = kLimit;
    std::uint64_t n = 0;
    const model::Node* past = nullptr;
    void add(std::uint64_t k, const model::Node& node) {
        if (n <= limit && n + k > limit) past = &node;
        n += k;
    }
    void excess_to(std::vector<CountExcess>& out) const {
        if (past != nullptr) out.push_back({n, what, limit, past->at, past->path});
    }
};

bool adds_target(std::string_view text) {
    const TargetType t = parse_target(text).type;
    return t == TargetType::spath || t == TargetType::tid || t == TargetType::hkey;
}

// Every object descriptor that could add a target, in document order.
template <class F>
void for_each_descriptor(const model::Document& doc, const Resolved& resolved, F&& f) {
    for (const ResolvedAnimation& a : resolved.animations) {
        if (adds_target(a.target.value)) f(std::string_view(a.target.value));
    }
    for (const model::Sensor& s : doc.animdef.sensors) {
        for (const model::Condition& c : s.conditions) {
            if (adds_target(c.target.text)) f(std::string_view(c.target.text));
        }
        for (const model::Action& x : s.actions) {
            if (adds_target(x.target.text)) f(std::string_view(x.target.text));
        }
    }
}

void count_targets(const model::Document& doc, const Resolved& resolved, std::vector<CountExcess>& out) {
    const model::Animdef& root = doc.animdef;
    std::uint64_t named = 0;
    for_each_descriptor(doc, resolved, [&](std::string_view) { ++named; });
    if (root.target_objects.size() + named <= kLimit) return;
    std::unordered_set<std::string_view> distinct;
    for_each_descriptor(doc, resolved, [&](std::string_view text) { distinct.insert(text); });
    const std::uint64_t n = root.target_objects.size() + distinct.size();
    if (n > kLimit) out.push_back({n, "targets", kLimit, root.at, root.path});
}

}  // namespace

std::vector<std::string> CountExcess::args() const {
    return {std::to_string(count), what, std::to_string(limit)};
}

std::vector<CountExcess> player_count_excesses(const model::Document& doc, const Resolved& resolved) {
    const model::Animdef& root = doc.animdef;
    Counter animations{"animations", kFrameLimit}, channels{"channels", kFrameLimit},
        switch_keys{"segment-switch keys", kFrameLimit},
        sub_targets{"sub-targets"}, sensors{"sensors"}, conditions{"conditions"}, actions{"actions"};
    for (const ResolvedAnimation& a : resolved.animations) {
        animations.add(1, *a.node);
        const ResolvedAnimation* keys = &a;
        if (a.is_instance()) {
            keys = a.instance_of >= 0 ? &resolved.animations[static_cast<std::size_t>(a.instance_of)] : nullptr;
        }
        if (keys == nullptr) continue;
        channels.add(keys->node->interpolators.size(), *a.node);
        for (const model::Interpolator& ip : keys->node->interpolators) {
            if (ip.kind == model::InterpKind::seg_switch) switch_keys.add(ip.key_count(), *a.node);
        }
    }
    for (const model::TargetObject& t : root.target_objects) {
        for (const model::SubTarget& s : t.sub_targets) sub_targets.add(1, s);
    }
    for (const model::Sensor& s : root.sensors) {
        sensors.add(1, s);
        for (const model::Condition& c : s.conditions) conditions.add(1, c);
        for (const model::Action& x : s.actions) actions.add(1, x);
    }
    std::vector<CountExcess> out;
    animations.excess_to(out);
    channels.excess_to(out);
    switch_keys.excess_to(out);
    count_targets(doc, resolved, out);
    sub_targets.excess_to(out);
    sensors.excess_to(out);
    conditions.excess_to(out);
    actions.excess_to(out);
    return out;
}

}  // namespace hsfanim::check
