// The document model: an animation file as the user wrote it.
//
// This is the editable ("raw") form of the format (DECISIONS.md §2): every
// element and attribute of the vocabulary, typed, with the byte offset of
// every element, attribute and keyframe item in the source. The reader
// (load.h) builds it; the checker (check.h) judges it; the compiler lowers
// it. Nothing here is resolved or inherited yet: an Animation's Target is
// what its element says, not what it inherits.
//
// Validity rules are not enforced by these types; they are the checker's,
// listed with their codes in hsfanim/check/check.h.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/diag/source.h"

namespace hsfanim::model {

using diag::Offset;

/// An attribute as written: present or not, its decoded text, where its name
/// and its value start, and its value when the text parses as T.
/// `value` is empty when the attribute is absent or its text is not a T (the
/// schema reports the latter).
template <class T>
struct Attr {
    bool present = false;
    std::string text;
    Offset name_at = 0;
    Offset value_at = 0;
    std::optional<T> value;

    [[nodiscard]] T value_or(T fallback) const { return value ? *value : fallback; }
};

/// A string attribute's value is its text: no second copy of it. (Most
/// attributes are strings, and a large document has hundreds of thousands
/// of elements: the copy was a tenth of lint's memory on markup.)
template <>
struct Attr<std::string> {
    bool present = false;
    std::string text;
    Offset name_at = 0;
    Offset value_at = 0;
};

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // x y z w, w last

/// What every element node has: where its start tag begins (the '<'), and its
/// structural path (/Animdef/Animation[2]/Timeline).
struct Node {
    Offset at = 0;
    std::string path;
};

// ---- modifiers ---------------------------------------------------------------

/// One modifier token as written, for diagnostics that point at it.
enum class ModKind : std::uint8_t {
    linear,        // l
    tcb,           // t or [t T C B]
    hermite,       // b
    discrete,      // d
    follow,        // f
    follow_linear, // fl
    ease,          // ea or [ea]
    hold,          // *
    spins,         // [es N]
    relative,      // r (HOOPS, quaternions; accepted, no effect)
    axis,          // v x y z or [v x y z] (AxisRotInterpolator Modifiers)
    constant,      // c (HOOPS tolerates it on scale and colour keys; no effect)
};

/// The interpolation a set of modifiers asks for (at most one per item).
enum class Curve : std::uint8_t { unset, linear, tcb, hermite, discrete, follow, follow_linear };

/// Modifiers of one item, of an interpolator's Modifiers attribute, or of a
/// timeline entry / the Timeline's Modifiers attribute.
struct Modifiers {
    struct Token {
        ModKind kind;
        Offset at;
    };
    static constexpr std::size_t max_tokens = 6;

    Curve curve = Curve::unset;
    bool ease = false;
    bool hold = false;
    bool relative = false;
    std::optional<std::int32_t> spins;  // [es N]
    double tension = 0, continuity = 0, bias = 0;  // [t T C B]
    std::optional<Vec3> axis;           // [v x y z]

    std::array<Token, max_tokens> tokens{};
    std::uint8_t token_count = 0;

    [[nodiscard]] bool empty() const { return token_count == 0; }
};

// ---- timeline and keys -----------------------------------------------------------

/// One timeline entry; small, like a Key: the modifiers of the few entries
/// that have any are `Timeline::entry_modifiers[extra]`, read through
/// Timeline::modifiers_of.
struct TimelineEntry {
    static constexpr std::uint32_t no_extra = 0xFFFFFFFFU;

    Offset at = 0;          // first byte of the entry (its '[' or first digit)
    std::uint32_t extra = no_extra;
    std::int64_t tick = 0;  // as written; range and sign are checked later
};

struct Timeline : Node {
    Attr<std::string> modifiers_attr;  // the Modifiers attribute's text
    Modifiers modifiers;               // ... parsed
    std::vector<TimelineEntry> entries;
    std::vector<Modifiers> entry_modifiers;
    Offset content_at = 0;             // first byte after the start tag
    bool malformed = false;            // the item parser reported an error in the content
    // How many entries drop_entries() freed (a KeyConsumer judged them while
    // the document was read, load.h); 0 otherwise.
    std::size_t dropped_entries = 0;

    /// Entries drop_entries() keeps at the end: what the timing rules name
    /// of a Timeline's last ticks (T3 lists at most this many).
    static constexpr std::size_t kept_tail = 4;

    /// The entry's own modifiers (empty ones when it has none).
    [[nodiscard]] const Modifiers& modifiers_of(const TimelineEntry& entry) const;
    /// How many entries the element holds, kept or dropped.
    [[nodiscard]] std::size_t entry_count() const { return entries.size() + dropped_entries; }
    /// The tick of entry `i` < entry_count(). After drop_entries(), only the
    /// first entry and the last kept_tail ones remain to ask for.
    [[nodiscard]] std::int64_t tick_at(std::size_t i) const;
    /// Frees every entry but the first and the last kept_tail, and every
    /// entry's modifiers, counting what it freed in dropped_entries.
    void drop_entries();
};

/// What few keyframe items have: modifiers of their own, or a string payload
/// ("SPATH:MODEL/a", quotes removed). Kept beside the keys, not in them.
struct KeyExtra {
    Modifiers modifiers;
    Offset text_at = 0;  // the string's first byte
    std::string text;
};

/// One keyframe item. There may be tens of millions, so it is small and holds
/// no heap object: its numbers are `Interpolator::numbers[first, first+count)`,
/// its modifiers and string (if any) `Interpolator::key_extras[extra]`, read
/// through Interpolator::modifiers_of / text_of / text_at_of.
struct Key {
    static constexpr std::uint32_t no_extra = 0xFFFFFFFFU;

    Offset at = 0;   // the item's first byte
    Offset end = 0;  // one past its last byte
    std::uint32_t first = 0;
    std::uint32_t extra = no_extra;
    std::uint16_t count = 0;
    bool has_text = false;
    bool refused = false;  // the item parser reported an error inside it; its values are partial
};

enum class InterpKind : std::uint8_t {
    pos, quat_rot, axis_rot, scale, color, seg_switch, att_switch, vertex_morph,
    color_morph, trail, matrix, seg_move, instance_create,
};

/// Element name of an interpolator kind ("PosInterpolator").
[[nodiscard]] const char* element_name(InterpKind kind);

struct Interpolator : Node {
    InterpKind kind = InterpKind::pos;
    Attr<std::string> name;
    Attr<std::string> modifiers_attr;
    Modifiers modifiers;  // defaults for all keys (and, for AxisRot, the axis)

    // PosInterpolator
    Attr<std::int64_t> follow_path;  // 0/1
    Attr<Vec3> direction;
    // ColorInterpolator: Type = component, GeomType = geometry list
    // TrailInterpolator: Type = forward | backward | full
    Attr<std::string> type;
    Attr<std::string> geom_type;
    // TrailInterpolator
    Attr<std::string> color;
    Attr<std::int64_t> weight;
    Attr<std::string> style;
    // ColorMorphInterpolator
    Attr<std::int64_t> use_findex;

    std::vector<Key> keys;
    std::vector<double> numbers;
    std::vector<KeyExtra> key_extras;
    // How many keys drop_keys() took away: those of an interpolator whose keys a
    // KeyConsumer judged while the document was read (load.h). 0 otherwise.
    std::size_t dropped_keys = 0;
    Offset content_at = 0;
    bool malformed = false;  // the item parser reported an error in the content

    /// How many keys the element holds, kept or dropped.
    [[nodiscard]] std::size_t key_count() const { return keys.size() + dropped_keys; }
    /// Counts the keys in dropped_keys and moves keys, numbers and key_extras
    /// into `storage`, cleared (their capacity kept for the next element),
    /// leaving these empty and holding no memory.
    void drop_keys(Interpolator& storage);

    /// The key's own modifiers (empty ones when it has none).
    [[nodiscard]] const Modifiers& modifiers_of(const Key& key) const;
    /// The key's string payload and where it starts ("" and 0 without one).
    [[nodiscard]] std::string_view text_of(const Key& key) const;
    [[nodiscard]] Offset text_at_of(const Key& key) const;
};

// ---- animations ---------------------------------------------------------------------

struct Animation : Node {
    Attr<std::string> name;
    Attr<std::string> target;
    Attr<std::int64_t> loop;
    Attr<std::int64_t> rloop;
    Attr<std::int64_t> delay;
    Attr<std::int64_t> active;
    Attr<std::string> instance_of;
    Attr<std::int64_t> current_tick;
    Attr<std::int64_t> accel_time;
    Attr<std::int64_t> decel_time;

    std::vector<Timeline> timelines;  // exactly one is valid
    std::vector<Interpolator> interpolators;
    std::vector<Animation> children;
};

struct SubTarget : Node {
    Attr<std::string> name;
    Attr<std::string> type;  // GEOMETRY | FACES | VERTICES | EDGES
    Attr<std::vector<std::int64_t>> indices;
};

struct TargetObject : Node {
    Attr<std::string> name;
    Attr<std::string> path_attr;  // the Path attribute (Node::path is the structural path)
    Attr<Vec3> pivot;
    Attr<std::int64_t> collision;
    Attr<Quat> rotation;
    Attr<Vec3> scale;
    std::vector<SubTarget> sub_targets;
    std::vector<Animation> animations;  // enclosed: they target this alias
};

// ---- sensors -----------------------------------------------------------------------

struct Condition : Node {
    Attr<std::string> target;
    Attr<std::string> event;
    Attr<std::string> value;
    Attr<std::int64_t> invert;
    Attr<std::int64_t> idle_only;
};

struct Action : Node {
    Attr<std::string> target;
    Attr<std::string> type;
    Attr<std::string> value;
    Attr<std::int64_t> delay;
};

struct Sensor : Node {
    Attr<std::string> name;
    Attr<std::int64_t> active;
    Attr<std::int64_t> delay;
    std::vector<Condition> conditions;
    std::vector<Action> actions;
};

// ---- the document ---------------------------------------------------------------------

struct Animdef : Node {
    bool is_behavior_manager = false;  // written as the synonym BehaviorManager
    Attr<std::string> name;
    Attr<std::string> version;
    Attr<std::string> vendor;
    Attr<std::int64_t> ticks_per_second;  // default 10
    Attr<std::int64_t> delay;             // applied once, before everything
    Attr<std::string> file;               // the stage; carried, never opened

    std::vector<TargetObject> target_objects;
    std::vector<Animation> animations;
    std::vector<Sensor> sensors;
};

/// Something the reader met that is not where the vocabulary puts it.
struct Stray {
    enum class What : std::uint8_t {
        unknown_element,    // not in the vocabulary
        unknown_attribute,  // not an attribute of its element
        foreign_element,    // SView dialect (hoops reference §11)
        misplaced_element,  // known, but not allowed inside its parent
    };
    What what;
    Offset at = 0;
    std::string name;    // element or attribute name
    std::string parent;  // the enclosing element's name
    std::string path;
};

struct Document {
    diag::SourcePtr source;
    std::string root_name;  // as written, for ROOT_ELEMENT
    Offset root_at = 0;
    Animdef animdef;        // empty when the root is not Animdef/BehaviorManager
    std::vector<Stray> strays;
};

}  // namespace hsfanim::model
