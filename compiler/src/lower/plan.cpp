// Making the plan: the document's root, animations and sensors. Targets are
// targets.cpp's, timelines and interpolators keys.cpp's.
//
// Order of work, which fixes the order of every table and so the bytes:
//   1. targets of the TargetObjects (document order);
//   2. timelines and interpolators of every non-instance animation, in the
//      resolver's pre-order (an instance may come before its source); equal
//      timelines are stored once;
//   3. the animations, in pre-order, adding the targets they name;
//   4. the sensors, adding the targets their conditions and actions name.
#include "plan.h"

#include "hsfanim/check/labels.h"
#include "hsfanim/check/limits.h"
#include "hsfanim/check/player_counts.h"
#include "hsfanim/check/sensor_vocabulary.h"

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "hsfanim/check/target.h"
#include "hsfanim/model/item_parser.h"
#include "keys.h"
#include "targets.h"

namespace hsfanim::lower {
namespace {

using check::TargetType;
using diag::Code;


std::string_view trim(std::string_view s) {
    const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!s.empty() && ws(s.front())) s.remove_prefix(1);
    while (!s.empty() && ws(s.back())) s.remove_suffix(1);
    return s;
}

// A time in ticks (Delay, CurrentTick, AccelTime, DecelTime): 0..2^31-1.
std::optional<std::uint32_t> time_value(std::int64_t v, model::Offset at, const char* what,
                                        const std::string& path, Refusal& refusal) {
    if (v < 0) {
        refusal.refuse(Code::TIME_NEGATIVE, at, {what, std::to_string(v)}, path);
        return std::nullopt;
    }
    if (v > check::kMaxTime) {
        refusal.refuse(Code::TICK_RANGE, at, {std::to_string(v), std::to_string(check::kMaxTime)}, path);
        return std::nullopt;
    }
    return static_cast<std::uint32_t>(v);
}

// A count: 0..max, check::kMaxLoop for Loop, check::kMaxCount for TicksPerSecond.
std::optional<std::uint32_t> count_value(std::int64_t v, std::int64_t max, model::Offset at, const char* what,
                                         const std::string& path, Refusal& refusal) {
    if (v < 0) {
        refusal.refuse(Code::TIME_NEGATIVE, at, {what, std::to_string(v)}, path);
        return std::nullopt;
    }
    if (v > max) {
        refusal.refuse(Code::NUMBER_INVALID, at,
                       {std::to_string(v), std::string("; ") + what + " must be below " + check::below_bound(max)},
                       path);
        return std::nullopt;
    }
    return static_cast<std::uint32_t>(v);
}

// ---- sensors ----------------------------------------------------------------------------------

// check::events() and check::actions() list events and action types in the
// order of the schema's enums; these map their positions.
constexpr std::array<fb::Event, 8> kEventOf = {
    fb::Event::OnLClick,       fb::Event::OnMouseEnter,      fb::Event::OnMouseLeave,   fb::Event::OnAnimFinished,
    fb::Event::OnAnimRunning,  fb::Event::OnSensorActivated, fb::Event::OnSensorActive, fb::Event::OnSensorAction,
};
constexpr std::array<fb::ActionType, 9> kActionOf = {
    fb::ActionType::Activate, fb::ActionType::Deactivate, fb::ActionType::Reset,
    fb::ActionType::Restart,  fb::ActionType::Continue,   fb::ActionType::InfoText,
    fb::ActionType::LoadFile, fb::ActionType::LoadUrl,    fb::ActionType::DoAction,
};

class Planner {
public:
    Planner(const model::Document& doc, const check::Resolved& resolved, Refusal& refusal)
        : doc_(doc), resolved_(resolved), refusal_(refusal), targets_(doc, resolved, refusal) {}

    Plan run() {
        root();
        keys();
        animations();
        sensors();
        plan_.targets = targets_.take();
        plan_.strings = strings_.take();
        counts();
        return std::move(plan_);
    }

private:
    const model::Animdef& root_node() const { return doc_.animdef; }

    // What a player holds (check::kMaxPlayerCount and kMaxFrameCount, rt::max_count and max_frame_count): the
    // checker's LIMIT_COUNT, refused here when that error was ignored.
    void counts() {
        for (const check::CountExcess& e : check::player_count_excesses(doc_, resolved_)) {
            refusal_.refuse(Code::LIMIT_COUNT, e.at, e.args(), e.path);
        }
    }

    void root() {
        const model::Animdef& r = root_node();
        plan_.name = r.name.text;
        plan_.version = r.version.text;
        plan_.vendor = r.vendor.text;
        plan_.file = r.file.text;
        const std::int64_t tps = r.ticks_per_second.value_or(10);
        if (tps <= 0) {
            refusal_.refuse(Code::TICKS_PER_SECOND, r.ticks_per_second.value_at, {std::to_string(tps)},
                            r.path + "/@TicksPerSecond");
        } else if (auto v = count_value(tps, check::kMaxCount, r.ticks_per_second.value_at, "TicksPerSecond",
                                        r.path + "/@TicksPerSecond", refusal_)) {
            plan_.ticks_per_second = *v;
        }
        if (auto v =
                time_value(r.delay.value_or(0), r.delay.value_at, "Delay", r.path + "/@Delay", refusal_)) {
            plan_.delay = *v;
        }
    }

    // Where an animation's own keys went (instances: unused).
    struct Keys {
        std::int32_t timeline = -1;
        std::uint32_t first = 0, count = 0;
    };

    void keys() {
        keys_.resize(resolved_.animations.size());
        for (std::size_t i = 0; i < resolved_.animations.size(); ++i) {
            const check::ResolvedAnimation& a = resolved_.animations[i];
            if (a.is_instance())
                continue;  // its own Timeline and interpolators are unused (INSTANCE_NO_EFFECT)
            const model::Animation& node = *a.node;
            Keys& k = keys_[i];
            k.first = static_cast<std::uint32_t>(plan_.interpolators.size());
            if (node.timelines.empty()) {
                if (!node.interpolators.empty()) {
                    refusal_.refuse(Code::TIMELINE_MISSING, node.at, {check::animation_ref(doc_, a)}, node.path);
                }
                continue;  // a grouping animation
            }
            // TIMELINE_DUPLICATE: the first one counts, as the checker counts keys against it.
            std::optional<PlanTimeline> t = lower_timeline(node.timelines.front(), refusal_);
            if (!t) continue;
            const std::size_t ticks = t->ticks.size();
            // Equal timelines are stored once, like an instance's.
            const auto [it, fresh] =
                timeline_index_.emplace(timeline_key(*t), static_cast<std::int32_t>(plan_.timelines.size()));
            if (fresh) plan_.timelines.push_back(std::move(*t));
            k.timeline = it->second;
            for (const model::Interpolator& ip : node.interpolators) {
                if (auto p = lower_interpolator(ip, ticks, strings_, refusal_)) {
                    plan_.interpolators.push_back(std::move(*p));
                }
            }
            k.count = static_cast<std::uint32_t>(plan_.interpolators.size()) - k.first;
        }
    }

    // The bytes of a timeline, for finding equal ones.
    static std::string timeline_key(const PlanTimeline& t) {
        std::string key;
        const auto append = [&](const void* p, std::size_t n) { key.append(static_cast<const char*>(p), n); };
        const std::size_t n = t.ticks.size();
        append(&n, sizeof n);
        append(t.ticks.data(), n * sizeof(std::uint32_t));
        append(t.mods.modifiers.data(), t.mods.modifiers.size() * sizeof(fb::Modifier));
        key += '|';
        append(t.mods.tcb.data(), t.mods.tcb.size() * sizeof(fb::Tcb));
        return key;
    }

    // The source whose keys an instance uses: a resolved InstanceOf that is
    // neither an instance itself, nor the animation, nor one of its ancestors
    // (INSTANCE_CHAIN, INSTANCE_CYCLE; otherwise the instance has no keys).
    std::int32_t source_of(std::size_t i) const {
        const check::ResolvedAnimation& a = resolved_.animations[i];
        const int src = a.instance_of;
        if (src < 0 || static_cast<std::size_t>(src) == i) return -1;
        if (resolved_.animations[static_cast<std::size_t>(src)].is_instance()) return -1;
        for (int p = a.parent; p >= 0; p = resolved_.animations[static_cast<std::size_t>(p)].parent) {
            if (p == src) return -1;
        }
        return src;
    }

    void animations() {
        const std::size_t n = resolved_.animations.size();
        std::vector<std::uint32_t> descendants(n, 0);
        // Pre-order: every child comes after its parent, so one backward pass sums subtrees.
        for (std::size_t i = n; i-- > 0;) {
            const int p = resolved_.animations[i].parent;
            if (p >= 0) descendants[static_cast<std::size_t>(p)] += descendants[i] + 1;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const check::ResolvedAnimation& a = resolved_.animations[i];
            const std::string& path = a.node->path;
            PlanAnimation p;
            p.name = a.name;
            p.parent = a.parent;
            p.child_count = static_cast<std::uint32_t>(a.children.size());
            p.descendant_count = descendants[i];
            if (!a.target.value.empty()) p.target = targets_.resolve(a.target.value);
            const Keys* k = &keys_[i];
            if (a.is_instance()) {
                p.instance_of = source_of(i);
                k = p.instance_of >= 0 ? &keys_[static_cast<std::size_t>(p.instance_of)] : nullptr;
            }
            if (k != nullptr) {
                p.timeline = k->timeline;
                p.first_interpolator = k->first;
                p.interpolator_count = k->count;
            }
            const auto set_time = [&](const check::Inherited<std::int64_t>& v, const char* what,
                                      std::uint32_t& out) {
                if (auto t = time_value(v.value, v.at, what, path, refusal_)) out = *t;
            };
            if (auto loop = count_value(a.loop.value, check::kMaxLoop, a.loop.at, "Loop", path, refusal_)) {
                p.loop = *loop;
            }
            p.rloop = a.rloop.value != 0;
            set_time(a.delay, "Delay", p.delay);
            p.active = a.active.value != 0;
            set_time(a.current_tick, "CurrentTick", p.current_tick);
            set_time(a.accel_time, "AccelTime", p.accel_time);
            set_time(a.decel_time, "DecelTime", p.decel_time);
            plan_.animations.push_back(std::move(p));
        }
    }

    // A Condition's or Action's Target: an animation (ANIM:, hierarchical),
    // a sensor (SSR:) or an object; none when empty or unresolved.
    PlanRef reference(std::string_view text) {
        const check::TargetRef ref = check::parse_target(trim(text));
        const std::string name(trim(ref.descriptor));
        switch (ref.type) {
            case TargetType::anim: {
                const int i = resolved_.find_animation(name);
                return i < 0 ? PlanRef{} : PlanRef{fb::RefKind::Animation, i};
            }
            case TargetType::ssr: {
                const auto it = resolved_.sensors.find(name);
                if (it == resolved_.sensors.end()) return {};
                const std::vector<model::Sensor>& all = root_node().sensors;
                for (std::size_t i = 0; i < all.size(); ++i) {
                    if (&all[i] == it->second) return {fb::RefKind::Sensor, static_cast<std::int32_t>(i)};
                }
                return {};
            }
            case TargetType::spath:
            case TargetType::tob:
            case TargetType::tid:
            case TargetType::hkey: {
                const std::int32_t i = targets_.resolve(text);
                return i < 0 ? PlanRef{} : PlanRef{fb::RefKind::Target, i};
            }
            default:
                return {};
        }
    }

    void sensors() {
        for (const model::Sensor& s : root_node().sensors) {
            PlanSensor p;
            p.active = s.active.value_or(1) != 0;
            if (auto d = time_value(s.delay.value_or(0), s.delay.value_at, "Delay", s.path + "/@Delay",
                                    refusal_)) {
                p.delay = *d;
            }
            for (const model::Condition& c : s.conditions) {
                const check::EventInfo* event = check::find_event(c.event.text);
                if (event == nullptr) continue;  // EVENT_UNKNOWN: players drop the condition
                PlanCondition pc;
                pc.event = kEventOf[static_cast<std::size_t>(event - check::events().data())];
                pc.target = reference(c.target.text);
                pc.value = c.value.text;
                pc.invert = c.invert.value_or(0) != 0;
                pc.idle_only = c.idle_only.value_or(0) != 0;
                p.conditions.push_back(std::move(pc));
            }
            for (const model::Action& a : s.actions) {
                PlanAction pa;
                const std::string& type = a.type.text;
                if (type.starts_with('$')) {
                    pa.type = fb::ActionType::User;
                    pa.type_name = type;
                    pa.target_text = a.target.text;
                } else {
                    const check::ActionInfo* known = check::find_action(type);
                    if (known == nullptr) continue;  // unknown types are disregarded (DECISIONS §5.7)
                    pa.type = kActionOf[static_cast<std::size_t>(known - check::actions().data())];
                }
                pa.target = reference(a.target.text);
                pa.value = a.value.text;
                if (pa.type == fb::ActionType::Activate || pa.type == fb::ActionType::Continue) {
                    // VALUE_NOT_NUMBER otherwise, which the checker reported: no delay then.
                    const auto ticks = model::parse_integer(trim(a.value.text));
                    if (ticks && *ticks >= 0) {
                        if (auto v =
                                time_value(*ticks, a.value.value_at, "Value", a.path + "/@Value", refusal_)) {
                            pa.value_delay = *v;
                        }
                    }
                }
                if (auto d = time_value(a.delay.value_or(0), a.delay.value_at, "Delay", a.path + "/@Delay",
                                        refusal_)) {
                    pa.delay = *d;
                }
                p.actions.push_back(std::move(pa));
            }
            plan_.sensors.push_back(std::move(p));
        }
    }

    const model::Document& doc_;
    const check::Resolved& resolved_;
    Refusal& refusal_;
    TargetTable targets_;
    StringTable strings_;
    std::vector<Keys> keys_;
    std::map<std::string, std::int32_t> timeline_index_;
    Plan plan_;
};

}  // namespace

Plan make_plan(const model::Document& doc, const check::Resolved& resolved, Refusal& refusal) {
    return Planner(doc, resolved, refusal).run();
}

}  // namespace hsfanim::lower
