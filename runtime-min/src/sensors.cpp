// Sensors (DECISIONS §5.7, §5.8; reference §8).
//
// Semantics decisions taken here:
//   - A sensor is armed at the Document's Delay plus its own Delay when
//     Active, else when an ACTIVATE (or RESTART) names it; arming raises
//     ONSENSORACTIVATED. DEACTIVATE and RESET disarm it.
//   - An edge event evaluates every armed sensor having a condition on it,
//     all against the state at the event (so a click that stops an animation
//     does not also satisfy another sensor's "not running"); then the
//     actions of those that fired run. For each sensor:
//     that condition is true, the sensor's other edge conditions false; level
//     conditions (ONANIMRUNNING, ONSENSORACTIVE) report their state, negated by
//     Invert (Invert is ignored on edges). IdleOnly makes a pointer condition
//     count only while no running animation has its target. All true: the
//     actions run.
//   - A click (enter, leave) on a target also counts for a condition on a
//     target whose SPATH is a prefix of it ("or of any segment below it").
//   - A sensor with only level conditions fires when their conjunction
//     becomes true (checked after every sub-step).
//   - Actions run in order, each after its own Delay from the firing (ties in
//     document order). ACTIVATE and CONTINUE continue (Value as a delay),
//     DEACTIVATE stops, RESET rewinds, RESTART starts over; INFOTEXT,
//     LOADFILE, LOADURL, DOACTION and '$' types go to the host; DOACTION also
//     raises ONSENSORACTION with its Value. Unknown types do nothing.
//   - DOACTION chains nest at most 16 deep (a sensor triggering itself
//     forever stops there).
#include <algorithm>
#include <cstring>
#include <limits>
#include <string_view>

#include "state.h"

namespace hsfanim::rt {
namespace {

using flatbuffers::uoffset_t;

bool edge(fb::Event e) {
    return e != fb::Event::OnAnimRunning && e != fb::Event::OnSensorActive;
}

const char* text(const flatbuffers::String* s) { return s == nullptr ? "" : s->c_str(); }

bool target_running(const Player::State& s, std::int32_t target) {
    for (const std::uint32_t i : s.index.animations.row(static_cast<std::size_t>(target))) {
        if (anim_running(s, i)) return true;
    }
    return false;
}

// Rows from (key, sensor) pairs: sorted, duplicates dropped.
Rows rows(std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs, std::size_t keys) {
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    Rows out;
    out.first.assign(keys + 1, 0);
    for (const auto& [k, v] : pairs) ++out.first[k + 1];
    for (std::size_t k = 0; k < keys; ++k) out.first[k + 1] += out.first[k];
    out.items.reserve(pairs.size());
    for (const auto& [k, v] : pairs) out.items.push_back(v);
    return out;
}

std::string_view spath(const fb::Target* t) {
    if (t->kind() != fb::TargetKind::Spath || t->descriptor() == nullptr) return {};
    return t->descriptor()->string_view();
}

// A pointer event on a target counts for a condition on that target and on
// any target whose SPATH is a path prefix of it ("or of any segment below
// it"): one that ends where the hit target's SPATH has a '/'. Both are
// answered per event from the SPATHs (sorted once), never from stored
// (target, covering target) pairs: targets may share one SPATH (a compiled
// file has one per camera role, a hostile one any number), and the pairs of
// n such targets and their n children would be n squared.
std::vector<std::pair<std::string_view, std::uint32_t>> sorted_spaths(const fb::Document& d) {
    const std::uint32_t nt = d.targets() == nullptr ? 0 : d.targets()->size();
    std::vector<std::pair<std::string_view, std::uint32_t>> paths;
    for (std::uint32_t t = 0; t < nt; ++t) {
        if (const std::string_view p = spath(d.targets()->Get(t)); !p.empty()) paths.emplace_back(p, t);
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

// Calls f(w) for the hit target and each target w that covers it.
template <class F>
void for_each_covering(const Player::State& s, std::uint32_t hit, F f) {
    f(hit);
    const auto& paths = s.index.spaths;
    const std::string_view p = spath(s.doc->targets()->Get(hit));
    for (std::size_t cut = p.find('/'); cut != std::string_view::npos; cut = p.find('/', cut + 1)) {
        const std::string_view prefix = p.substr(0, cut);
        auto it = std::lower_bound(paths.begin(), paths.end(), std::pair{prefix, std::uint32_t{0}});
        for (; it != paths.end() && it->first == prefix; ++it) f(it->second);
    }
}

// Whether a pointer event on `hit` counts for a condition on `want`.
bool covers(const Player::State& s, std::int32_t want, std::int32_t hit) {
    if (want == hit) return true;
    if (want < 0 || hit < 0) return false;
    const std::string_view w = spath(s.doc->targets()->Get(static_cast<uoffset_t>(want)));
    const std::string_view h = spath(s.doc->targets()->Get(static_cast<uoffset_t>(hit)));
    return !w.empty() && h.size() > w.size() && h.starts_with(w) && h[w.size()] == '/';
}

bool level(const Player::State& s, const fb::Condition* c) {
    bool v = false;
    if (c->event() == fb::Event::OnAnimRunning && c->target_kind() == fb::RefKind::Animation) {
        v = anim_running(s, static_cast<std::uint32_t>(c->target()));
    } else if (c->event() == fb::Event::OnSensorActive && c->target_kind() == fb::RefKind::Sensor) {
        v = s.sensors[static_cast<std::size_t>(c->target())].armed;
    }
    return c->invert() ? !v : v;
}

void push_host(Player::State& s, std::uint32_t sensor, const fb::Action* a) {
    HostAction h;
    h.type = static_cast<std::uint8_t>(a->type());
    switch (a->type()) {
        case fb::ActionType::InfoText: h.type_name = "INFOTEXT"; break;
        case fb::ActionType::LoadFile: h.type_name = "LOADFILE"; break;
        case fb::ActionType::LoadUrl: h.type_name = "LOADURL"; break;
        case fb::ActionType::DoAction: h.type_name = "DOACTION"; break;
        default: h.type_name = text(a->type_name()); break;
    }
    h.target = a->target_kind() == fb::RefKind::Target ? static_cast<std::uint32_t>(a->target()) : none;
    h.target_text = text(a->target_text());
    h.value = text(a->value());
    h.sensor = sensor;
    h.tick = s.now;
    if (s.queue_count < s.queue.size()) {
        s.queue[s.queue_count++] = h;
    } else {
        ++s.dropped;
    }
    if (s.callback != nullptr) s.callback(h, s.user);
}

// The sensor arms after `ticks` (replacing a wait it had).
void set_arm_wait(Player::State& s, std::uint32_t sensor, double ticks) {
    SensorState& st = s.sensors[sensor];
    st.waiting = true;
    s.arming.set(sensor, s.now + ticks);
}

void cancel_arm_wait(Player::State& s, std::uint32_t sensor) {
    s.sensors[sensor].waiting = false;
    s.arming.erase(sensor);
}

void set_armed(Player::State& s, std::uint32_t sensor, bool armed) {
    SensorState& st = s.sensors[sensor];
    if (st.armed == armed) return;
    st.armed = armed;
    judge_again(s, s.index.level_by_sensor.row(sensor));
}

void disarm(Player::State& s, std::uint32_t sensor) {
    set_armed(s, sensor, false);
    cancel_arm_wait(s, sensor);
}

void execute(Player::State& s, std::uint32_t sensor, const fb::Action* a) {
    const bool anim = a->target_kind() == fb::RefKind::Animation;
    const bool sens = a->target_kind() == fb::RefKind::Sensor;
    const auto t = static_cast<std::uint32_t>(a->target());
    switch (a->type()) {
        case fb::ActionType::Activate:
        case fb::ActionType::Continue:
            if (anim) control_activate(s, t, a->value_delay());
            if (sens) {
                if (a->value_delay() == 0) {
                    arm_sensor(s, t);
                } else if (!s.sensors[t].armed) {
                    set_arm_wait(s, t, a->value_delay());
                }
            }
            break;
        case fb::ActionType::Deactivate:
            if (anim) control_deactivate(s, t);
            if (sens) disarm(s, t);
            break;
        case fb::ActionType::Reset:
            if (anim) control_reset(s, t);
            if (sens) disarm(s, t);
            break;
        case fb::ActionType::Restart:
            if (anim) control_restart(s, t, 0);
            if (sens) set_armed(s, t, false), arm_sensor(s, t);
            break;
        case fb::ActionType::InfoText:
        case fb::ActionType::LoadFile:
        case fb::ActionType::LoadUrl:
        case fb::ActionType::User: push_host(s, sensor, a); break;
        case fb::ActionType::DoAction:
            push_host(s, sensor, a);
            fire_event(s, fb::Event::OnSensorAction, fb::RefKind::None, -1, text(a->value()));
            break;
        default: break;  // unknown types are disregarded (E1)
    }
}

// Heap order of pending actions: the earliest due first, equal times in the order they were queued.
bool later(const Pending& a, const Pending& b) { return a.due > b.due || (a.due == b.due && a.seq > b.seq); }

void fire_sensor(Player::State& s, std::uint32_t i) {
    const fb::Sensor* sn = s.doc->sensors()->Get(i);
    const auto* acts = sn->actions();
    if (acts == nullptr) return;
    for (uoffset_t k = 0; k < acts->size(); ++k) {
        if (s.pending_count == s.pending.size()) {
            ++s.dropped;
            continue;
        }
        s.pending[s.pending_count++] = Pending{s.now + acts->Get(k)->delay(), s.seq++, i, k};
        std::push_heap(s.pending.begin(), s.pending.begin() + static_cast<std::ptrdiff_t>(s.pending_count), later);
    }
}

// Whether sensor i fires on an edge event, judged on the state at the event.
bool fires(const Player::State& s, std::uint32_t i, fb::Event event, fb::RefKind kind, std::int32_t target,
           const char* value) {
    const auto* conds = s.doc->sensors()->Get(i)->conditions();
    if (conds == nullptr || conds->size() == 0) return false;
    bool matched = false;
    bool all = true;
    for (uoffset_t k = 0; k < conds->size(); ++k) {
        const fb::Condition* c = conds->Get(k);
        if (!edge(c->event())) {
            all = all && level(s, c);
            continue;
        }
        bool hit = c->event() == event;
        if (hit && event == fb::Event::OnSensorAction) {
            hit = value != nullptr && std::strcmp(text(c->value()), value) == 0;
        } else if (hit && kind == fb::RefKind::Target) {
            hit = c->target_kind() == fb::RefKind::Target && covers(s, c->target(), target);
            if (hit && c->idle_only() && target_running(s, c->target())) hit = false;
        } else if (hit) {
            hit = c->target_kind() == kind && c->target() == target;
        }
        matched = matched || hit;
        all = all && hit;
    }
    return matched && all;
}

}  // namespace

void arm_sensor(Player::State& s, std::uint32_t sensor) {
    cancel_arm_wait(s, sensor);
    if (s.sensors[sensor].armed) return;
    set_armed(s, sensor, true);
    fire_event(s, fb::Event::OnSensorActivated, fb::RefKind::Sensor, static_cast<std::int32_t>(sensor), nullptr);
}

void sensors_create(Player::State& s) {
    const fb::Document& d = *s.doc;
    const std::uint32_t ns = d.sensors() == nullptr ? 0 : d.sensors()->size();
    const std::uint32_t nt = d.targets() == nullptr ? 0 : d.targets()->size();
    const std::uint32_t na = d.animations() == nullptr ? 0 : d.animations()->size();
    SensorIndex& x = s.index;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pointer[3], finished, activated, level_animation, level_sensor;
    std::size_t conditions = 0;
    for (std::uint32_t i = 0; i < ns; ++i) {
        const auto* conds = d.sensors()->Get(i)->conditions();
        if (conds == nullptr || conds->size() == 0) continue;
        bool only_levels = true;
        for (uoffset_t k = 0; k < conds->size(); ++k) {
            const fb::Condition* c = conds->Get(k);
            ++conditions;
            only_levels = only_levels && !edge(c->event());
            const auto t = static_cast<std::uint32_t>(c->target());
            switch (c->event()) {
                case fb::Event::OnLClick:
                case fb::Event::OnMouseEnter:
                case fb::Event::OnMouseLeave:
                    if (c->target_kind() == fb::RefKind::Target) pointer[static_cast<int>(c->event())].emplace_back(t, i);
                    break;
                case fb::Event::OnAnimFinished:
                    if (c->target_kind() == fb::RefKind::Animation) finished.emplace_back(t, i);
                    break;
                case fb::Event::OnSensorActivated:
                    if (c->target_kind() == fb::RefKind::Sensor) activated.emplace_back(t, i);
                    break;
                case fb::Event::OnSensorAction: x.action.emplace_back(text(c->value()), i); break;
                default: break;  // level conditions
            }
        }
        if (!only_levels) continue;
        x.level_only.push_back(i);
        // What a level-only sensor's verdict depends on: whether it is armed, and its conditions' targets.
        level_sensor.emplace_back(i, i);
        for (uoffset_t k = 0; k < conds->size(); ++k) {
            const fb::Condition* c = conds->Get(k);
            const auto t = static_cast<std::uint32_t>(c->target());
            if (c->event() == fb::Event::OnAnimRunning && c->target_kind() == fb::RefKind::Animation) {
                level_animation.emplace_back(t, i);
            } else if (c->event() == fb::Event::OnSensorActive && c->target_kind() == fb::RefKind::Sensor) {
                level_sensor.emplace_back(t, i);
            }
        }
    }
    for (int e = 0; e < 3; ++e) x.pointer[e] = rows(std::move(pointer[e]), nt);
    x.finished = rows(std::move(finished), na);
    x.activated = rows(std::move(activated), ns);
    x.level_by_animation = rows(std::move(level_animation), na);
    x.level_by_sensor = rows(std::move(level_sensor), ns);
    std::sort(x.action.begin(), x.action.end());
    x.action.erase(std::unique(x.action.begin(), x.action.end()), x.action.end());
    x.spaths = sorted_spaths(d);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> on_target;
    for (std::uint32_t i = 0; i < na; ++i) {
        const std::int32_t t = d.animations()->Get(i)->target();
        if (t >= 0) on_target.emplace_back(static_cast<std::uint32_t>(t), i);
    }
    x.animations = rows(std::move(on_target), nt);
    // One event gathers each of its candidates once per condition at most.
    x.scratch.resize(std::max<std::size_t>(conditions, 1));
    s.conditions = conditions;
    x.due.resize(std::max<std::uint32_t>(ns, 1));
    s.sensors.resize(ns);
    s.arming.reset(ns);
    s.level_dirty.reset(ns);
}

void sensors_initial(Player::State& s) {
    s.arming.clear();
    for (std::uint32_t i = 0; i < s.sensors.size(); ++i) {
        const fb::Sensor* sn = s.doc->sensors()->Get(i);
        s.sensors[i] = SensorState{};
        if (sn->active()) set_arm_wait(s, i, static_cast<double>(s.doc->delay()) + sn->delay());
    }
    for (const std::uint32_t i : s.index.level_only) s.level_dirty.set(i, i);
    arm_due_sensors(s);
}

double next_sensor_event(const Player::State& s) {
    double next = s.arming.empty() ? std::numeric_limits<double>::infinity() : s.arming.top_time();
    if (s.pending_count > 0) next = std::min(next, std::max(s.now, s.pending[0].due));
    return next;
}

void arm_due_sensors(Player::State& s) {
    // Arming runs actions, which may start or cancel other waits: those
    // cancelled or moved later in the meantime do not arm.
    std::size_t due = 0;
    while (s.events_left > 0 && !s.arming.empty() && s.arming.top_time() <= s.now) {
        --s.events_left;
        s.index.due[due++] = s.arming.pop();
    }
    std::sort(s.index.due.begin(), s.index.due.begin() + static_cast<std::ptrdiff_t>(due));
    for (std::size_t j = 0; j < due; ++j) {
        const std::uint32_t i = s.index.due[j];
        if (s.sensors[i].waiting && !s.arming.contains(i)) arm_sensor(s, i);
    }
}


void fire_event(Player::State& s, fb::Event event, fb::RefKind kind, std::int32_t target, const char* value) {
    if (s.depth >= 16) return;
    ++s.depth;
    // The sensors with a condition on this event (and target); each judged once, in sensor order.
    std::uint32_t* const c = s.index.scratch.data();
    std::size_t n = 0;
    const auto gather = [&](std::span<const std::uint32_t> row) {
        for (const std::uint32_t i : row) {
            if (n < s.index.scratch.size()) c[n++] = i;
        }
    };
    const auto t = static_cast<std::size_t>(target);
    switch (event) {
        case fb::Event::OnLClick:
        case fb::Event::OnMouseEnter:
        case fb::Event::OnMouseLeave:
            if (kind != fb::RefKind::Target) break;
            for_each_covering(s, static_cast<std::uint32_t>(t),
                              [&](std::uint32_t w) { gather(s.index.pointer[static_cast<int>(event)].row(w)); });
            break;
        case fb::Event::OnAnimFinished:
            if (kind == fb::RefKind::Animation) gather(s.index.finished.row(t));
            break;
        case fb::Event::OnSensorActivated:
            if (kind == fb::RefKind::Sensor) gather(s.index.activated.row(t));
            break;
        case fb::Event::OnSensorAction: {
            if (value == nullptr) break;
            const std::string_view v(value);
            auto it = std::lower_bound(s.index.action.begin(), s.index.action.end(), std::pair{v, std::uint32_t{0}});
            for (; it != s.index.action.end() && it->first == v; ++it) {
                if (n < s.index.scratch.size()) c[n++] = it->second;
            }
            break;
        }
        default: break;
    }
    spend(s, n);
    std::sort(c, c + n);
    n = static_cast<std::size_t>(std::unique(c, c + n) - c);
    for (std::size_t j = 0; j < n; ++j) {
        if (s.sensors[c[j]].armed && fires(s, c[j], event, kind, target, value)) fire_sensor(s, c[j]);
    }
    // Every sensor has judged the state as it was at the event; only now do actions run.
    run_due_actions(s);
    --s.depth;
}

void run_due_actions(Player::State& s) {
    // The earliest due action first; equal times in the order they were queued.
    while (s.events_left > 0 && s.pending_count > 0 && s.pending[0].due <= s.now) {
        --s.events_left;
        std::pop_heap(s.pending.begin(), s.pending.begin() + static_cast<std::ptrdiff_t>(s.pending_count), later);
        const Pending p = s.pending[--s.pending_count];
        const fb::Action* a = s.doc->sensors()->Get(p.sensor)->actions()->Get(p.action);
        execute(s, p.sensor, a);
    }
}

void check_level_sensors(Player::State& s) {
    // Only the sensors whose armed state or whose conditions' targets changed
    // since they were judged (judge_again): the others would judge as before.
    // Firing only queues actions, so judging one changes no other's verdict.
    while (s.events_left > 0 && !s.level_dirty.empty()) {
        --s.events_left;
        const std::uint32_t i = s.level_dirty.pop();
        const auto* conds = s.doc->sensors()->Get(i)->conditions();
        bool all = s.sensors[i].armed;
        uoffset_t k = 0;
        for (; k < conds->size() && all; ++k) all = level(s, conds->Get(k));
        spend(s, k);
        if (all && !s.sensors[i].level_prev) fire_sensor(s, i);
        s.sensors[i].level_prev = all;
    }
    run_due_actions(s);
}

}  // namespace hsfanim::rt
