// The private state of a Player, shared by player.cpp, channels.cpp and
// sensors.cpp. Every vector is sized in Player::create and never resized.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/keys.h"
#include "hsfanim/rt/ticks.h"
#include "hsfanim/rt/player.h"

static_assert(FLATBUFFERS_LITTLEENDIAN, "runtime-min reads tick vectors in place (little-endian hosts)");

namespace hsfanim::rt {

struct Channel {
    std::uint32_t animation = 0;
    const fb::Interpolator* ip = nullptr;
    const fb::Modifier* mods = nullptr;  // ip->modifiers() in place, or null (hot path: no vtable lookups)
    KeyReader keys;                      // the interpolator's numeric keys (stride 0: string keys)
    std::uint32_t target = none;
    std::uint32_t slot = none;  // ColorState or TrailState index
    std::uint32_t hint = 0;     // the timeline interval of the last evaluation
    fb::CameraRole camera = fb::CameraRole::None;  // the target's camera role (None for CAMERA too)
    bool captured = false;      // key 0 '*': `start` holds the state at the first evaluation
    float start[4] = {};
};

struct Anim {
    const fb::Animation* a = nullptr;
    Ticks ticks;
    const fb::Modifier* tl_mods = nullptr;  // the timeline's entry modifiers in place, or null
    const fb::Tcb* tl_tcb = nullptr;        // the timeline's entry TCB parameters in place, or null
    double length = 0;  // the tick of its last key (a cycle runs from ticks[0] to it)
    std::uint32_t first_channel = 0, channel_count = 0;
    bool scheduled = false;
    double wait = 0;   // ticks before its clock runs
    double r = 0;      // relative tick
    bool finished = false;
    bool evaluate_once = false;  // apply the current position on the next evaluation even if not scheduled
};

struct SensorState {
    bool armed = false;
    bool waiting = false;  // listed in Player::State::waiting
    double arm_wait = -1;  // >= 0: arms after that many ticks
    bool level_prev = false;
};

/// Lists of sensor indices keyed by a small integer (compressed rows):
/// row k is items[first[k] .. first[k + 1]).
struct Rows {
    std::vector<std::uint32_t> first{0};
    std::vector<std::uint32_t> items;
    [[nodiscard]] std::span<const std::uint32_t> row(std::size_t k) const {
        if (k + 1 >= first.size()) return {};
        return std::span<const std::uint32_t>(items).subspan(first[k], first[k + 1] - first[k]);
    }
};

/// Which sensors an event can fire (built once, in Player::create): a frame
/// touches only those, never every sensor.
struct SensorIndex {
    Rows pointer[3];       // OnLClick, OnMouseEnter, OnMouseLeave: by condition target
    Rows finished;         // OnAnimFinished: by animation
    Rows activated;        // OnSensorActivated: by sensor
    Rows covering;         // by target: itself and the targets whose SPATH is a path prefix of it
    Rows animations;       // by target: the animations on it (IdleOnly)
    std::vector<std::pair<std::string_view, std::uint32_t>> action;  // OnSensorAction: (Value, sensor), sorted
    std::vector<std::uint32_t> level_only;  // sensors whose conditions are all level conditions
    std::vector<std::uint32_t> scratch;     // candidates of one event (capacity: every condition)
    std::vector<std::uint32_t> due;         // sensors whose arming delay ran out in one sub-step
};

struct Pending {
    double due = 0;
    std::uint64_t seq = 0;
    std::uint32_t sensor = 0;
    std::uint32_t action = 0;
};

struct Player::State {
    const Program* program = nullptr;
    const fb::Document* doc = nullptr;
    double now = 0;
    std::vector<TargetState> targets, previous, initial;
    std::vector<ColorState> colors, previous_colors;
    std::vector<TrailState> trails, previous_trails;
    std::vector<SubTargetState> sub_targets;
    CameraState camera, initial_camera, previous_camera;
    std::vector<Anim> anims;
    std::vector<AnimationState> out, previous_out;
    std::vector<Channel> channels;
    std::vector<SensorState> sensors;
    SensorIndex index;
    std::vector<std::uint32_t> waiting;  // sensors with arm_wait >= 0 (and stale ones, dropped lazily)
    std::size_t waiting_count = 0;
    std::vector<Pending> pending;  // a min-heap on (due, seq) of pending_count entries
    std::size_t pending_count = 0;
    std::uint64_t seq = 0;
    std::vector<HostAction> queue;
    std::size_t queue_count = 0;
    std::uint32_t dropped = 0;
    ActionCallback callback = nullptr;
    void* user = nullptr;
    std::vector<std::uint32_t> string_target;  // Document.strings -> the target with that path, or none
    int depth = 0;                             // nesting of sensor evaluations (DOACTION chains)
};

// player.cpp
void schedule_initial(Player::State& s);
void control_activate(Player::State& s, std::uint32_t anim, double delay);
void control_deactivate(Player::State& s, std::uint32_t anim);
void control_reset(Player::State& s, std::uint32_t anim);
void control_restart(Player::State& s, std::uint32_t anim, double delay);
bool anim_running(const Player::State& s, std::uint32_t anim);

// channels.cpp
/// `end`: the animation has finished forwards; every channel shows its last key.
void evaluate_channel(Player::State& s, Channel& c, double position, bool end);
Vec3 sample_position(const Player::State& s, const Channel& c, double tick);

// camera.cpp
/// Applies what channel `c` just set on its target (a camera target) to s.camera.
void camera_apply(Player::State& s, const Channel& c, const TargetState& t);

// sensors.cpp
/// Builds s.index and sizes the sensor lists (Player::create only).
void sensors_create(Player::State& s);
void sensors_initial(Player::State& s);
void fire_event(Player::State& s, fb::Event event, fb::RefKind kind, std::int32_t target, const char* value);
void run_due_actions(Player::State& s);
void check_level_sensors(Player::State& s);
void arm_sensor(Player::State& s, std::uint32_t sensor);
double next_sensor_time(const Player::State& s);
void advance_sensor_waits(Player::State& s, double h);

}  // namespace hsfanim::rt
