// runtime-min: one playing instance of a Program.
//
// Contract:
//   - Player::create sizes every piece of state from the Program (targets,
//     animations, channels, sensors, the action queue) and is the only
//     function that allocates. advance, seek, post, the animation controls and
//     every read-back allocate nothing, throw nothing and cost O(1) per
//     channel per frame in forward playback (O(log keys) after a seek), and
//     O(log n) per event in the call (an animation's delay running out, its
//     start or end, a sensor arming, a delayed action).
//   - A call takes at most 400 000 + 4 x (animations + sensors +
//     conditions) events (each a delay over, a start, an end, an arming, an
//     action run; a control counts the animations of the subtree it walks,
//     an event or a change the sensors it queues, a level sensor judged the
//     conditions it reads). Only chains of events that set each other off
//     (an animation of length 0 restarted by its own end) reach the bound;
//     past it, the rest of the call's time is dropped (tick() then shows
//     less than the call asked for) and the events still due wait for the
//     next call.
//   - The Program must outlive the Player. A Player is not thread-safe; use
//     one per thread (they may share the Program).
//   - Time is in ticks of the Program (ticks_per_second). The clock starts at
//     tick 0 with every Active animation and sensor scheduled (the Document's
//     Delay, then each one's own Delay); create evaluates tick 0.
//   - Read-back is per target (the Program's target index): the state after
//     the last advance/seek/post/control call, with `changed` bits telling
//     what that call changed. Strings (segment paths, morph ids, action text)
//     point into the Program's buffer. Read during a call (from an action
//     callback), targets show the state so far and their `changed` bits are
//     not set yet (0).
//   - Actions for the host (INFOTEXT, LOADFILE, LOADURL, DOACTION, '$' user
//     types) are queued in order (a fixed capacity; overflow drops the newest
//     and counts it) and, when a callback is set, handed to it as they run.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "hsfanim/rt/maths.h"
#include "hsfanim/rt/program.h"

namespace hsfanim::rt {

inline constexpr std::uint32_t none = 0xffffffffU;

/// Bits of TargetState::changed.
enum Changed : std::uint32_t {
    changed_translation = 1U << 0,
    changed_rotation = 1U << 1,
    changed_scale = 1U << 2,
    changed_matrix = 1U << 3,
    changed_visible = 1U << 4,
    changed_color = 1U << 5,
    changed_attribute = 1U << 6,
    changed_segment = 1U << 7,
    changed_vertex_morph = 1U << 8,
    changed_color_morph = 1U << 9,
    changed_trail = 1U << 10,  // a trail's shown ticks (TrailState first, last)
};

/// A morph between two morph data ids (strings of the Program), weight 0
/// showing `from` and 1 showing `to` (§6.13). from == none: no morph.
struct MorphState {
    std::uint32_t from = none;
    std::uint32_t to = none;
    float weight = 0;
};

/// One ColorInterpolator's current colour on its target (§6.15).
struct ColorState {
    std::uint32_t interpolator = 0;  // Document.interpolators: component, geom_types
    std::uint8_t component = 0;      // fb::ColorComponent
    Vec3 rgb;
    bool set = false;                // applied at least once
    bool changed = false;
};

/// One TrailInterpolator's trail (§6.14): the points of ticks [first, last)
/// are shown; trail_point gives each one. `changed`: first or last changed.
struct TrailState {
    std::uint32_t channel = 0;
    std::uint32_t first = 0;
    std::uint32_t last = 0;
    bool changed = false;
};

/// The camera of the scene (reference §6.11), which the interpolators of
/// camera targets (SPATH:.../POSITION, /TARGET, /POSITIONFREE, /TARGETFREE,
/// /POSITIONTARGET; Target.camera) drive. All roles drive this one camera.
///   - Pos: POSITION, POSITIONTARGET set the position and move the target by
///     the same amount (the view direction is kept), POSITIONFREE moves the
///     position alone; TARGET likewise with the roles exchanged, TARGETFREE
///     moves the target alone.
///   - Rotation (QuatRot, AxisRot, follow path) q: the image of local z under
///     q is the viewing direction, of local y the up vector; the position-
///     driven roles place the target at the current distance along it, the
///     target-driven ones the position.
///   - Scale s: POSITION and TARGET set the distance to s.x (moving the target,
///     resp. the position) and, when s.y > 0.001, the field to (s.x, s.y); the
///     free roles set a square field of s.x times the distance.
/// Applied in the order the channels apply (DECISIONS: animation order, then
/// document order). Starts as Player::set_camera left it (default: HOOPS's
/// default camera).
struct CameraState {
    Vec3 position{0, 0, -5};
    Vec3 target{0, 0, 0};
    Vec3 up{0, 1, 0};
    float field[2] = {2, 2};  // width, height
    bool changed = false;     // the last call changed it
};

/// A SubTarget of a target's TargetObject (schema SubTarget): the part of the
/// target that its values apply to, for the host; the runtime plays the
/// target as a whole. Static: it never changes.
struct SubTargetState {
    const char* name = "";                // "" when unnamed
    std::uint8_t type = 0;                // fb::SubTargetType: Geometry, Faces, Vertices, Edges
    std::span<const std::uint32_t> indices;  // the selected items, in the Program's buffer
};

struct TargetState {
    Vec3 translation;
    Quat rotation;       // absolute; starts at the target's Rotation
    Vec3 scale{1, 1, 1}; // starts at the target's Scale
    Mat4 matrix;         // compose(translation, rotation, scale, pivot), or a Matrix key
    bool matrix_key = false;  // `matrix` comes from a MatrixInterpolator
    bool visible = true;      // false while a SegSwitch shows another of its segments
    std::uint32_t attribute = none;  // AttSwitch: the style segment applied (string), none: untouched
    std::uint32_t segment = none;    // SegMove: the path the segment lives at (string)
    MorphState vertex_morph;
    MorphState color_morph;
    std::uint32_t changed = 0;  // Changed bits of the last call
    std::uint32_t first_color = 0, color_count = 0;  // into Player::colors()
    std::uint32_t first_trail = 0, trail_count = 0;  // into Player::trails()
    std::uint32_t first_sub_target = 0, sub_target_count = 0;  // into Player::sub_targets()
};

/// What the last call did to an animation, and step outputs that have no target.
struct AnimationState {
    bool scheduled = false;  // its clock runs (Active, activated, not deactivated or finished)
    bool running = false;    // applied at least once since scheduled, not finished (ONANIMRUNNING)
    bool finished = false;
    double tick = 0;         // relative tick (Delay excluded)
    double position = 0;     // tick within the timeline (after loops, ping-pong, accel/decel)
    std::uint32_t seg_switch = none;  // SegSwitch: the segment shown (string), none before any
    std::uint32_t instance[3] = {none, none, none};  // InstanceCreate: the current key's 3 strings
    bool changed = false;
};

enum class InputEvent : std::uint8_t { click, mouse_enter, mouse_leave };

/// An action for the host. Strings are NUL-terminated, "" when absent.
struct HostAction {
    std::uint8_t type = 0;        // fb::ActionType: InfoText, LoadFile, LoadUrl, DoAction, User
    const char* type_name = "";   // as written: "INFOTEXT", "$play_sound"
    std::uint32_t target = none;  // Document.targets, or none
    const char* target_text = ""; // User: the Target as written
    const char* value = "";
    std::uint32_t sensor = 0;     // the sensor that ran it
    double tick = 0;              // the global tick it ran at
};

using ActionCallback = void (*)(const HostAction& action, void* user);

class Player {
public:
    /// A player for `program`, at tick 0. nullopt only when memory runs out.
    [[nodiscard]] static std::optional<Player> create(const Program& program);

    Player(Player&&) noexcept;
    Player& operator=(Player&&) noexcept;
    Player(const Player&) = delete;
    Player& operator=(const Player&) = delete;
    ~Player();

    /// Plays `seconds` (>= 0; negative and non-finite values are ignored).
    void advance(double seconds);
    /// Plays `ticks` ticks (>= 0).
    void advance_ticks(double ticks);
    /// Restarts from tick 0 (every state as at create) and plays to `tick`:
    /// what a viewer would show at `tick` with no input in between. Delayed
    /// actions and ONANIMFINISHED chains in between run, host actions queue.
    void seek(double tick);
    /// The global tick (Document Delay included).
    [[nodiscard]] double tick() const;

    /// A pointer event on a target (Document.targets); ignored out of range.
    void post(InputEvent event, std::uint32_t target);

    /// Animation controls (DECISIONS §5.7): activate continues from the
    /// current position (after `delay` ticks), deactivate stops there, reset
    /// stops and rewinds (applying the state at position 0), restart starts
    /// over. Ignored for an index out of range. Children follow their parent.
    void activate(std::uint32_t animation, std::uint32_t delay = 0);
    void deactivate(std::uint32_t animation);
    void reset(std::uint32_t animation);
    void restart(std::uint32_t animation);

    /// Out of range (target or animation): a default, unchanging state.
    [[nodiscard]] const TargetState& target(std::uint32_t target) const;
    [[nodiscard]] std::uint32_t target_count() const;
    [[nodiscard]] const AnimationState& animation(std::uint32_t animation) const;
    [[nodiscard]] std::span<const ColorState> colors(const TargetState& target) const;
    [[nodiscard]] std::span<const TrailState> trails(const TargetState& target) const;
    [[nodiscard]] std::span<const SubTargetState> sub_targets(const TargetState& target) const;
    /// The scene's camera as the camera targets left it (CameraState).
    [[nodiscard]] const CameraState& camera() const;
    /// The camera before any camera target acts (the host's current camera);
    /// takes effect at once and from every later seek.
    void set_camera(const CameraState& camera);
    /// Point `i` of a trail: the position curve at tick first + i, minus the
    /// target's pivot (the path of the rotation centre, §6.14).
    [[nodiscard]] Vec3 trail_point(const TrailState& trail, std::uint32_t i) const;
    /// Whether a sensor is armed.
    [[nodiscard]] bool sensor_armed(std::uint32_t sensor) const;

    /// Host actions queued since the last clear, oldest first.
    [[nodiscard]] std::span<const HostAction> actions() const;
    void clear_actions();
    /// Actions dropped because the queue was full.
    [[nodiscard]] std::uint32_t dropped_actions() const;
    void set_action_callback(ActionCallback callback, void* user);

    struct State;  // private; public only for the implementation files

private:
    explicit Player(std::unique_ptr<State> state);
    std::unique_ptr<State> s_;
};

}  // namespace hsfanim::rt
