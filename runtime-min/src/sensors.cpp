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
    for (std::uint32_t i = 0; i < s.anims.size(); ++i) {
        if (s.anims[i].a->target() == target && anim_running(s, i)) return true;
    }
    return false;
}

// Whether a pointer event on `hit` counts for a condition on `want`.
bool covers(const Player::State& s, std::int32_t want, std::int32_t hit) {
    if (want == hit) return true;
    const fb::Target* w = s.doc->targets()->Get(static_cast<uoffset_t>(want));
    const fb::Target* h = s.doc->targets()->Get(static_cast<uoffset_t>(hit));
    if (w->kind() != fb::TargetKind::Spath || h->kind() != fb::TargetKind::Spath || w->descriptor() == nullptr ||
        h->descriptor() == nullptr) {
        return false;
    }
    const std::string_view a = w->descriptor()->string_view(), b = h->descriptor()->string_view();
    return b.size() > a.size() && b.starts_with(a) && b[a.size()] == '/';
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
                    s.sensors[t].arm_wait = a->value_delay();
                }
            }
            break;
        case fb::ActionType::Deactivate:
            if (anim) control_deactivate(s, t);
            if (sens) s.sensors[t].armed = false, s.sensors[t].arm_wait = -1;
            break;
        case fb::ActionType::Reset:
            if (anim) control_reset(s, t);
            if (sens) s.sensors[t].armed = false, s.sensors[t].arm_wait = -1;
            break;
        case fb::ActionType::Restart:
            if (anim) control_restart(s, t, 0);
            if (sens) s.sensors[t].armed = false, arm_sensor(s, t);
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
    }
}

}  // namespace

void arm_sensor(Player::State& s, std::uint32_t sensor) {
    SensorState& st = s.sensors[sensor];
    st.arm_wait = -1;
    if (st.armed) return;
    st.armed = true;
    fire_event(s, fb::Event::OnSensorActivated, fb::RefKind::Sensor, static_cast<std::int32_t>(sensor), nullptr);
}

void sensors_initial(Player::State& s) {
    for (std::uint32_t i = 0; i < s.sensors.size(); ++i) {
        const fb::Sensor* sn = s.doc->sensors()->Get(i);
        s.sensors[i] = SensorState{};
        if (sn->active()) s.sensors[i].arm_wait = static_cast<double>(s.doc->delay()) + sn->delay();
    }
    for (std::uint32_t i = 0; i < s.sensors.size(); ++i) {
        if (s.sensors[i].arm_wait == 0) arm_sensor(s, i);
    }
}

double next_sensor_time(const Player::State& s) {
    double next = std::numeric_limits<double>::infinity();
    for (const SensorState& st : s.sensors) {
        if (st.arm_wait >= 0) next = std::min(next, st.arm_wait);
    }
    for (std::size_t p = 0; p < s.pending_count; ++p) next = std::min(next, std::max(0.0, s.pending[p].due - s.now));
    return next;
}

void advance_sensor_waits(Player::State& s, double h) {
    for (std::uint32_t i = 0; i < s.sensors.size(); ++i) {
        SensorState& st = s.sensors[i];
        if (st.arm_wait < 0) continue;
        st.arm_wait = std::max(0.0, st.arm_wait - h);
        if (st.arm_wait == 0) arm_sensor(s, i);
    }
}

void fire_event(Player::State& s, fb::Event event, fb::RefKind kind, std::int32_t target, const char* value) {
    if (s.depth >= 16) return;
    ++s.depth;
    for (std::uint32_t i = 0; i < s.sensors.size(); ++i) {
        if (!s.sensors[i].armed) continue;
        const auto* conds = s.doc->sensors()->Get(i)->conditions();
        if (conds == nullptr || conds->size() == 0) continue;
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
        if (matched && all) fire_sensor(s, i);
    }
    // Every sensor has judged the state as it was at the event; only now do actions run.
    run_due_actions(s);
    --s.depth;
}

void run_due_actions(Player::State& s) {
    // The earliest due action first; equal times in the order they were queued.
    for (;;) {
        std::size_t best = s.pending_count;
        for (std::size_t p = 0; p < s.pending_count; ++p) {
            if (s.pending[p].due > s.now) continue;
            if (best == s.pending_count || s.pending[p].due < s.pending[best].due ||
                (s.pending[p].due == s.pending[best].due && s.pending[p].seq < s.pending[best].seq)) {
                best = p;
            }
        }
        if (best == s.pending_count) return;
        const Pending p = s.pending[best];
        s.pending[best] = s.pending[--s.pending_count];
        const fb::Action* a = s.doc->sensors()->Get(p.sensor)->actions()->Get(p.action);
        execute(s, p.sensor, a);
    }
}

void check_level_sensors(Player::State& s) {
    for (std::uint32_t i = 0; i < s.sensors.size(); ++i) {
        const auto* conds = s.doc->sensors()->Get(i)->conditions();
        if (conds == nullptr || conds->size() == 0) continue;
        bool only_levels = true;
        bool all = s.sensors[i].armed;
        for (uoffset_t k = 0; k < conds->size(); ++k) {
            const fb::Condition* c = conds->Get(k);
            if (edge(c->event())) {
                only_levels = false;
                break;
            }
            all = all && level(s, c);
        }
        if (!only_levels) continue;
        if (all && !s.sensors[i].level_prev) fire_sensor(s, i);
        s.sensors[i].level_prev = all;
    }
    run_due_actions(s);
}

}  // namespace hsfanim::rt
