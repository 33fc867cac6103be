// The private state of a Player, shared by player.cpp, channels.cpp and
// sensors.cpp. Every vector is sized in Player::create and never resized.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/clock.h"
#include "hsfanim/rt/keys.h"
#include "hsfanim/rt/ticks.h"
#include "hsfanim/rt/player.h"
#include "event_queue.h"

static_assert(FLATBUFFERS_LITTLEENDIAN, "runtime-min reads tick vectors in place (little-endian hosts)");

namespace hsfanim::rt {

/// How a channel plays. The common channels (a linear Pos or Scale, a
/// slerped QuatRot: no modifiers of their own, none on their timeline, no
/// follow path) take a path that reads each key segment once instead of
/// every frame, and reads nothing of the channel but its HotChannel in a
/// frame that stays in the segment; it computes what the general path does,
/// with the same arithmetic.
enum class Path : std::uint8_t { general, linear_pos, linear_scale, slerp };

/// What a frame of a common path reads of a channel (channels.cpp
/// evaluate_hot, prefetch_keys): one cache line, so that a frame of thousands of channels
/// streams through memory instead of missing the cache on each.
struct alignas(64) HotChannel {
    Path path = Path::general;
    bool camera = false;  // the target has a camera role: camera_apply after each write
    std::uint32_t target = none;
    std::uint32_t key_count = 0;
    std::uint32_t keys_per_tick = 1;
    // The key segment read last: keys `segment` and segment + 1, or none
    // before the first read. Keys never change, so it stays valid across seeks.
    std::uint32_t segment = none;
    std::uint32_t turn = none;          // slerp: its Turn in Player::State::turns
    KeyReader::Records keys;            // where the keys lie (prefetch)
    float from[3] = {}, to[3] = {};     // linear paths: keys `segment` and segment + 1
};

/// What the common paths write of a target.
struct Pose {
    Vec3 translation;
    Quat rotation;
    Vec3 scale;
};

/// The slerp path's segment: keys `segment` to `next`, prepared.
struct Turn {
    Slerp slerp;
    Quat next;
};

/// A channel as the general path plays it, and what the common paths read
/// once per segment (`keys`).
struct alignas(64) Channel {
    KeyReader keys;  // the interpolator's numeric keys (stride 0: string keys); first: its line is prefetched
    fb::CameraRole camera = fb::CameraRole::None;  // the target's camera role (None for CAMERA too)
    bool captured = false;      // key 0 '*': `start` holds the state at the first evaluation
    std::uint32_t animation = 0;
    std::uint32_t key_count = 0;         // ip->key_count(), ip->keys_per_tick() (no vtable lookups)
    std::uint32_t keys_per_tick = 1;
    std::uint32_t target = none;
    const fb::Interpolator* ip = nullptr;
    const fb::Modifier* mods = nullptr;  // ip->modifiers() in place, or null (no vtable lookups)
    std::uint32_t slot = none;  // ColorState or TrailState index
    float start[4] = {};
};

/// What an animation's entry in Player::State::clock stands for: the tick
/// at which its delay runs out, it reaches its first tick, or it finishes.
enum class Due : std::uint8_t { idle, wait, start, finish };

/// An animation's playback state, ordered by use: first what the clock
/// (player.cpp sync, reschedule) reads, then pass 1 (locate_all), then pass 2.
///
/// `wait` and `r` hold their values at tick `at`; while the clock runs they
/// change with time (the delay first, then the position), and are brought
/// up to the present (sync) only when the animation is read or changed, or
/// its event is due: a call does not touch every animation per sub-step.
struct Anim {
    bool scheduled = false;
    bool finished = false;
    // Its clock runs: it is scheduled, and every ancestor is scheduled with
    // its delay over (player.cpp refresh keeps it for a subtree).
    bool ticking = false;
    bool running_seen = false;  // anim_running when last rescheduled (the level sensors watching it)
    Due due = Due::idle;        // what its entry in Player::State::clock is
    bool evaluate_once = false;  // apply the current position on the next evaluation even if not scheduled
    // Pass 1 of an evaluation (player.cpp locate_all), for pass 2.
    bool runs = false;     // its clock runs, its delay is over, not finished
    bool located = false;  // ph started, it has a timeline and tp is not before it
    bool rloop = false;
    bool has_timeline = false;
    // Fields of `a` read every frame, copied at create: reading them through
    // the buffer costs a vtable lookup and a cache miss per field.
    std::int32_t parent = -1;
    std::uint32_t loop = 0;
    double wait = 0;   // ticks before its clock runs, at `at`
    double r = 0;      // relative tick, at `at`
    double at = 0;     // the tick (Player::State::now) at which wait and r were last brought up to date
    double total = 0;  // the relative tick at which the last cycle ends (inf: loops forever)
    double first = 0;  // ticks[0] (0 without ticks)
    std::uint32_t hint = 0;  // the timeline interval of the last evaluation (clock.h locate)
    double length = 0;  // the tick of its last key (a cycle runs from ticks[0] to it)
    // Ticks hint and hint + 1, when there are both: a position in
    // (span_lo, span_hi] is in interval `hint` without reading the ticks.
    double span_lo = 0, span_hi = 0;
    double accel = 0, decel = 0;
    Ticks ticks;
    Phase ph;
    TimelinePos tp;
    const fb::Animation* a = nullptr;
    const fb::Modifier* tl_mods = nullptr;  // the timeline's entry modifiers in place, or null
    const fb::Tcb* tl_tcb = nullptr;        // the timeline's entry TCB parameters in place, or null
    std::uint32_t first_channel = 0, channel_count = 0;
    // Where it starts (a seek, RESET, RESTART): Active, its wait once its
    // parent has started (player.cpp child_wait) and CurrentTick.
    bool active = false;
    double child_wait = 0;
    double current_tick = 0;
};

struct SensorState {
    bool armed = false;
    bool waiting = false;  // arms when its delay runs out (queued in Player::State::arming until then)
    bool level_prev = false;
};

/// Lists of sensor indices keyed by a small integer (compressed rows):
/// row k is items[first[k] .. first[k + 1]).
struct Rows {
    std::vector<std::uint32_t> first{0};
    std::vector<std::uint32_t> items;
    [[nodiscard]] std::span<const std::uint32_t> row(std::size_t k) const {
        // No items (most files have no sensor of a kind): `first` is not read,
        // which in a large program is a cache miss per event.
        if (items.empty() || k + 1 >= first.size()) return {};
        return std::span<const std::uint32_t>(items).subspan(first[k], first[k + 1] - first[k]);
    }
};

/// Which sensors an event can fire (built once, in Player::create): a frame
/// touches only those, never every sensor.
struct SensorIndex {
    Rows pointer[3];       // OnLClick, OnMouseEnter, OnMouseLeave: by condition target
    Rows finished;         // OnAnimFinished: by animation
    Rows activated;        // OnSensorActivated: by sensor
    std::vector<std::pair<std::string_view, std::uint32_t>> spaths;  // (SPATH, target), sorted (sensors.cpp covers)
    Rows animations;       // by target: the animations on it (IdleOnly)
    std::vector<std::pair<std::string_view, std::uint32_t>> action;  // OnSensorAction: (Value, sensor), sorted
    std::vector<std::uint32_t> level_only;  // sensors whose conditions are all level conditions
    // The level-only sensors to judge again when an animation starts or
    // stops running (by animation) or a sensor is armed or disarmed (by sensor).
    Rows level_by_animation;
    Rows level_by_sensor;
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
    std::vector<AnimationState> out;
    std::vector<AnimationState> previous_out;  // out before a seek (player.cpp evaluate)
    std::vector<Channel> channels;
    std::vector<HotChannel> hot;  // per channel
    std::vector<Turn> turns;      // per channel on the slerp path
    std::vector<std::uint32_t> capturing;  // the channels whose key 0 is '*' (Channel::captured)
    std::vector<SensorState> sensors;
    SensorIndex index;
    // The events of a call's sub-steps (player.cpp step), each found in
    // O(log n): the animations by their next event (Anim::due), the sensors
    // by the tick they arm at; the animations whose finish is due, by index
    // (they finish in animation order), and those held for the next
    // sub-step; the level-only sensors to judge, by index.
    EventQueue clock, arming, finishing, held, level_dirty;
    std::uint64_t events_left = 0;  // events the current call may still take (player.cpp begin; spend)
    std::uint64_t conditions = 0;   // of all sensors (the bound grows with them)
    std::vector<Pending> pending;  // a min-heap on (due, seq) of pending_count entries
    std::size_t pending_count = 0;
    std::uint64_t seq = 0;
    std::vector<HostAction> queue;
    std::size_t queue_count = 0;
    std::uint32_t dropped = 0;
    ActionCallback callback = nullptr;
    void* user = nullptr;
    std::vector<std::uint32_t> string_target;  // Document.strings -> the target with that path, or none
    std::vector<Vec3> pivots;                  // each target's pivot (0 0 0 when absent)
    int depth = 0;                             // nesting of sensor evaluations (DOACTION chains)
    // What the current call wrote, so that begin and finish (player.cpp)
    // touch those targets only: written[0 .. written_count) are the targets
    // written since the call began, each once, with their state before the
    // call kept on the first write: the pose alone in previous_pose
    // (write_pose: all that the common paths write), the whole state in
    // `previous` (write_target). A seek writes every target.
    std::vector<std::uint32_t> written;  // capacity: every target
    std::size_t written_count = 0;
    struct Written {
        std::uint32_t pose = 0;  // the last call that kept the target's pose alone
        std::uint32_t all = 0;   // ... its whole state
    };
    std::vector<Written> written_in;  // per target
    std::vector<Pose> previous_pose;  // per target
    std::uint32_t call = 0;           // the current call, counting from 1
    bool rewound = false;             // the current call is a seek
};

/// Counts `n` units of work (animations of a subtree a control walks,
/// sensors an event or a change queues, conditions a judgement reads) against the call's bound,
/// as events: a chain of events that each walk much of the program stops as
/// soon as one that each walks little.
inline void spend(Player::State& s, std::uint64_t n) { s.events_left = s.events_left > n ? s.events_left - n : 0; }

/// Queues the level-only sensors of `row` to be judged again (sensors.cpp
/// check_level_sensors). Inline: it runs on every animation that starts or
/// stops running, and most rows are empty.
inline void judge_again(Player::State& s, std::span<const std::uint32_t> row) {
    spend(s, row.size());
    for (const std::uint32_t i : row) s.level_dirty.set(i, i);
}

/// Target `t` for writing its translation, rotation or scale, and nothing
/// else: its first write in a call keeps its pose before the call for finish.
inline TargetState& write_pose(Player::State& s, std::uint32_t t) {
    Player::State::Written& w = s.written_in[t];
    if (w.pose != s.call && w.all != s.call) {
        w.pose = s.call;
        const TargetState& ts = s.targets[t];
        s.previous_pose[t] = {ts.translation, ts.rotation, ts.scale};
        s.written[s.written_count++] = t;
    }
    return s.targets[t];
}

/// Target `t` for writing anything: its first write in a call keeps its
/// whole state before the call for finish (the pose as write_pose kept it,
/// when it came first: nothing else changes before the matrix is composed).
inline TargetState& write_target(Player::State& s, std::uint32_t t) {
    Player::State::Written& w = s.written_in[t];
    if (w.all != s.call) {
        w.all = s.call;
        TargetState& p = s.previous[t];
        p = s.targets[t];
        if (w.pose == s.call) {
            const Pose& q = s.previous_pose[t];
            p.translation = q.translation, p.rotation = q.rotation, p.scale = q.scale;
        } else {
            s.written[s.written_count++] = t;
        }
    }
    return s.targets[t];
}

// player.cpp
void schedule_initial(Player::State& s);
void control_activate(Player::State& s, std::uint32_t anim, double delay);
void control_deactivate(Player::State& s, std::uint32_t anim);
void control_reset(Player::State& s, std::uint32_t anim);
void control_restart(Player::State& s, std::uint32_t anim, double delay);
bool anim_running(const Player::State& s, std::uint32_t anim);

// channels.cpp
/// `end`: the animation has finished forwards; every channel shows its last key.
void evaluate_channel(Player::State& s, Channel& c, const TimelinePos& tp, double position, bool end);
/// Evaluates the channels of animation `a` at a.tp (located), in document order.
void evaluate_channels(Player::State& s, const Anim& a, bool end);
/// Asks the cache for the keys (and their readers) that a's channels on the
/// common paths will read on entering a new key segment at a.tp.
void prefetch_keys(Player::State& s, const Anim& a);
/// The path channel `c` of animation `a` plays on (Player::create).
Path channel_path(const Anim& a, const Channel& c);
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
/// The tick of the next sensor event (arming, a delayed action); inf when none.
double next_sensor_event(const Player::State& s);
/// Arms the sensors whose delay has run out by s.now, in sensor order.
void arm_due_sensors(Player::State& s);

}  // namespace hsfanim::rt
