// Reference rules R1-R5 (check.h):
//   R1 every target descriptor has a known prefix and a well-formed
//      descriptor (TARGET_PREFIX, TARGET_EMPTY, TARGET_NOT_INTEGER);
//   R2 TOB:, ANIM: and SSR: references resolve (TOB_UNRESOLVED,
//      ANIM_UNRESOLVED, SSR_UNRESOLVED);
//   R3 names are unique, and each path has one alias (NAME_DUPLICATE,
//      TARGET_OBJECT_DUPLICATE);
//   R4 an Animation's Target is an object (TARGET_KIND);
//   R5 SubTarget Indices, which name parts of their TargetObject's geometry,
//      count from 0 and fit the format (NUMBER_INVALID,
//      hsfanim/check/limits.h): the first index out of range of each
//      SubTarget is reported, as the attribute is one place.
//
// Descriptors checked: an Animation's Target as written (an inherited one is
// judged where it is written), a TargetObject's Path, Condition and Action
// Targets, and the descriptors inside keys: SegSwitch, AttSwitch and SegMove
// keys, the first two '$$' fields of InstanceCreate keys, VertexMorph and
// ColorMorph ids. Whether a Condition's or Action's target is of the right
// kind for its event or type is rules_sensors.cpp's, because it depends on
// them.
//
// Decisions beyond check.h:
// - Empty texts are not descriptors: an empty Target means "inherit" (or,
//   for sensors, "none"), an empty AttSwitch key means "no style".
// - Animation names are unique by hierarchical name, not only among
//   siblings: that is what ANIM: and InstanceOf look up, so any two
//   animations with the same hierarchical name (siblings, or children of
//   unnamed parents that land in the same namespace) make a reference
//   ambiguous. Animations inside TargetObjects share the top level.
// - The Target of an Action with a user-defined type ($...) is not judged:
//   such a type gives its Target a meaning of its own.
// - TOB: in keys and in a TargetObject's Path must resolve too; a Path must
//   be an object, like an Animation's Target.
// - TID: and HKEY: take a signed integer: HOOPS keys are usually negative.
// - TargetObject paths are compared after splitting the descriptor, so
//   "SPATH: MODEL/a" and "SPATH:MODEL/a" are the same path (HOOPS skips the
//   blank, then merges the two objects).
#include <array>
#include <cctype>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/limits.h"
#include "hsfanim/check/streamed_keys.h"
#include "hsfanim/model/item_parser.h"
#include "rules.h"
#include "suggest.h"

namespace hsfanim::check {
namespace {

using diag::Code;
using model::Offset;

constexpr std::array<std::string_view, 6> kPrefixes = {
    "SPATH", "TOB", "ANIM", "SSR", "TID", "HKEY",
};

constexpr std::string_view kObjectKinds = "an object (SPATH:, TOB:, TID: or HKEY:)";

std::string_view trim(std::string_view s) {
    const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!s.empty() && ws(s.front())) s.remove_prefix(1);
    while (!s.empty() && ws(s.back())) s.remove_suffix(1);
    return s;
}

std::string upper(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

// Where a descriptor is written: it decides what a bare name most likely meant.
enum class Use : std::uint8_t { object, sensor };

std::vector<std::string> target_object_names(const Context& ctx) {
    std::vector<std::string> out;
    for (const auto& [name, t] : ctx.resolved.target_objects) out.push_back(name);
    return out;
}

std::vector<std::string> sensor_names(const Context& ctx) {
    std::vector<std::string> out;
    for (const auto& [name, s] : ctx.resolved.sensors) out.push_back(name);
    return out;
}

// The hint TARGET_PREFIX appends: a near-miss prefix corrected, a bare name
// that is the name of something given its prefix, or SPATH: for a path.
std::string prefix_hint(const Context& ctx, std::string_view text, Use use) {
    const std::size_t colon = text.find(':');
    const std::string_view head = trim(text.substr(0, colon));
    if (colon != std::string_view::npos && head.find('/') == std::string_view::npos) {
        const std::string rest(trim(text.substr(colon + 1)));
        const std::string up = upper(head);
        for (std::string_view p : kPrefixes) {
            if (p == up) return "; did you mean '" + std::string(p) + ":" + rest + "'?";
        }
        const std::string near = nearest(head, {kPrefixes.begin(), kPrefixes.end()});
        if (!near.empty()) return "; did you mean '" + near + ":" + rest + "'?";
        return {};
    }
    // No prefix at all. A bare name of a TargetObject, animation or sensor
    // most likely lacks TOB:, ANIM: or SSR:; anything else is taken for a path.
    const std::string name(text);
    const auto named = [&](std::string_view prefix) {
        return "; did you mean '" + std::string(prefix) + name + "'?";
    };
    if (use == Use::sensor) {
        if (ctx.resolved.find_animation(name) >= 0) return named("ANIM:");
        if (ctx.resolved.sensors.count(name) != 0) return named("SSR:");
    }
    if (ctx.resolved.target_objects.count(name) != 0) return named("TOB:");
    return "; write SPATH:" + name + " for a segment";
}

// R1. Returns the split descriptor when it is well-formed; otherwise reports
// why and returns nothing, so that later rules do not pile up on it.
std::optional<TargetRef> check_syntax(const Context& ctx, std::string_view text, Offset at,
                                      const std::string& path, Use use) {
    const TargetRef ref = parse_target(text);
    if (ref.type == TargetType::unknown) {
        ctx.report(Code::TARGET_PREFIX, at, {std::string(text), prefix_hint(ctx, text, use)}, path);
        return std::nullopt;
    }
    const std::string_view d = trim(ref.descriptor);
    if (d.empty()) {
        ctx.report(Code::TARGET_EMPTY, at, {std::string(text)}, path);
        return std::nullopt;
    }
    if ((ref.type == TargetType::tid || ref.type == TargetType::hkey) && !model::parse_integer(d)) {
        ctx.report(Code::TARGET_NOT_INTEGER, at, {std::string(text), std::string(ref.prefix) + ":"},
                   path);
        return std::nullopt;
    }
    return ref;
}

// The nearest animation name; failing that, a nested animation of that own
// name, since sensors address nested ones by their full path ("hinge" ->
// "door/hinge"), which the edit distance alone finds too far.
std::string anim_hint(const Context& ctx, const std::string& name) {
    const std::vector<std::string> all = ctx.resolved.animation_names();
    std::string hint = did_you_mean(name, all);
    if (!hint.empty() || name.empty()) return hint;
    for (const std::string& n : all) {
        if (n.size() > name.size() && n.ends_with(name) && n[n.size() - name.size() - 1] == '/') {
            return "; did you mean '" + n + "'?";
        }
    }
    return {};
}

// R2 for one well-formed descriptor.
void check_resolves(const Context& ctx, const TargetRef& ref, Offset at, const std::string& path) {
    const std::string name(trim(ref.descriptor));
    switch (ref.type) {
        case TargetType::tob:
            if (ctx.resolved.target_objects.count(name) == 0) {
                ctx.report(Code::TOB_UNRESOLVED, at,
                           {name, did_you_mean(name, target_object_names(ctx))}, path);
            }
            break;
        case TargetType::anim:
            if (ctx.resolved.find_animation(name) < 0) {
                ctx.report(Code::ANIM_UNRESOLVED, at, {name, anim_hint(ctx, name)}, path);
            }
            break;
        case TargetType::ssr:
            if (ctx.resolved.sensors.count(name) == 0) {
                ctx.report(Code::SSR_UNRESOLVED, at, {name, did_you_mean(name, sensor_names(ctx))},
                           path);
            }
            break;
        default: break;
    }
}

// A descriptor that names what is animated: R1, then object kind (R4), then R2.
void check_object_target(const Context& ctx, std::string_view text, Offset at,
                         const std::string& path, std::string_view what) {
    const auto ref = check_syntax(ctx, text, at, path, Use::object);
    if (!ref) return;
    if (!is_object(ref->type)) {
        ctx.report(
            Code::TARGET_KIND, at,
            {std::string(what), std::string(kObjectKinds), ", not '" + std::string(text) + "'"},
            path);
        return;
    }
    check_resolves(ctx, *ref, at, path);
}

// A descriptor inside a key: R1 and, for TOB:, R2. What kind a key may name
// is the keys rules' concern.
void check_key_target(const Context& ctx, std::string_view text, Offset at,
                      const std::string& path) {
    if (trim(text).empty()) return;
    if (const auto ref = check_syntax(ctx, text, at, path, Use::object)) {
        check_resolves(ctx, *ref, at, path);
    }
}

// `f(text, at)` for each key of `ip` that has a string, in order: from the
// model, or from StreamedKeys when the keys were judged as they were read.
template <class F>
void for_each_key_text(const Context& ctx, const model::Interpolator& ip, F&& f) {
    if (ip.dropped_keys == 0) {
        for (const model::Key& k : ip.keys) {
            if (k.has_text) f(ip.text_of(k), ip.text_at_of(k));
        }
    } else if (const StreamedKeys::Judged* judged = ctx.options.streamed->find(ip)) {
        for (const StreamedKeys::KeyText& k : judged->texts) f(std::string_view(k.text), k.at);
    }
}

void check_keys(const Context& ctx, const model::Interpolator& ip) {
    using model::InterpKind;
    switch (ip.kind) {
        case InterpKind::seg_switch:
        case InterpKind::att_switch:
        case InterpKind::seg_move:
        case InterpKind::vertex_morph:
        case InterpKind::color_morph:
            for_each_key_text(ctx, ip,
                              [&](std::string_view t, Offset at) { check_key_target(ctx, t, at, ip.path); });
            break;
        case InterpKind::instance_create:
            for_each_key_text(ctx, ip, [&](std::string_view t, Offset at) {
                // "<create>$$<include>$$<colour>": the first two are targets. A key
                // without both separators is KEY_INSTANCE_FIELDS, not ours.
                const std::size_t a = t.find("$$");
                const std::size_t b = a == std::string_view::npos ? a : t.find("$$", a + 2);
                if (b == std::string_view::npos) return;
                check_key_target(ctx, t.substr(0, a), at, ip.path);
                check_key_target(ctx, t.substr(a + 2, b - a - 2), static_cast<Offset>(at + a + 2), ip.path);
            });
            break;
        default: break;
    }
}

void check_sensor_targets(const Context& ctx) {
    for (const model::Sensor& s : ctx.doc.animdef.sensors) {
        for (const model::Condition& c : s.conditions) {
            if (c.target.text.empty()) continue;
            const std::string path = c.path + "/@Target";
            if (const auto ref =
                    check_syntax(ctx, c.target.text, c.target.value_at, path, Use::sensor)) {
                check_resolves(ctx, *ref, c.target.value_at, path);
            }
        }
        for (const model::Action& a : s.actions) {
            // A user-defined type ($...) gives its Target a meaning of its own.
            if (a.target.text.empty() || a.type.text.starts_with('$')) continue;
            const std::string path = a.path + "/@Target";
            if (const auto ref =
                    check_syntax(ctx, a.target.text, a.target.value_at, path, Use::sensor)) {
                check_resolves(ctx, *ref, a.target.value_at, path);
            }
        }
    }
}

// R3. `first` remembers, per name, where it was first defined.
class Names {
public:
    Names(const Context& ctx, std::string kind) : ctx_(ctx), kind_(std::move(kind)) {}

    void add(const std::string& name, const model::Attr<std::string>& attr,
             const std::string& node_path) {
        if (name.empty()) return;
        const auto [it, fresh] = first_.emplace(name, attr.value_at);
        if (fresh) return;
        ctx_.report(Code::NAME_DUPLICATE, attr.value_at, {kind_, name}, node_path + "/@Name")
            .note(ctx_.at(it->second), "first defined here");
    }

private:
    const Context& ctx_;
    std::string kind_;
    std::map<std::string, Offset, std::less<>> first_;
};

// A TargetObject's Path in a form where equal paths compare equal.
std::string path_key(std::string_view text) {
    const TargetRef ref = parse_target(trim(text));
    if (ref.type == TargetType::none || ref.type == TargetType::unknown) {
        return std::string(trim(text));
    }
    return std::string(ref.prefix) + ":" + std::string(trim(ref.descriptor));
}

std::string target_object_label(const Context& ctx, const model::TargetObject& t) {
    if (!t.name.text.empty()) return t.name.text;
    return "at line " + std::to_string(ctx.doc.source->line_col(t.at).line);
}

void check_names(const Context& ctx) {
    Names animations(ctx, "animation");
    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        animations.add(a.name, a.node->name, a.node->path);
    }
    Names sensors(ctx, "sensor");
    for (const model::Sensor& s : ctx.doc.animdef.sensors) sensors.add(s.name.text, s.name, s.path);
    Names target_objects(ctx, "TargetObject");
    std::map<std::string, const model::TargetObject*, std::less<>> by_path;
    for (const model::TargetObject& t : ctx.doc.animdef.target_objects) {
        target_objects.add(t.name.text, t.name, t.path);
        const std::string key = path_key(t.path_attr.text);
        if (key.empty()) continue;
        const auto [it, fresh] = by_path.emplace(key, &t);
        if (fresh) continue;
        ctx.report(Code::TARGET_OBJECT_DUPLICATE, t.path_attr.value_at,
                   {target_object_label(ctx, t), std::string(trim(t.path_attr.text))},
                   t.path + "/@Path")
            .note(ctx.at(it->second->path_attr.value_at),
                  "'" + target_object_label(ctx, *it->second) + "' has it here");
    }
}

// R5
void check_indices(const Context& ctx, const model::SubTarget& s) {
    if (!s.indices.value) return;
    for (const std::int64_t i : *s.indices.value) {
        if (i >= 0 && i <= kMaxCount) continue;
        ctx.report(Code::NUMBER_INVALID, s.indices.value_at,
                   {std::to_string(i), "; SubTarget indices count from 0 and are below 2^32"},
                   s.path + "/@Indices");
        return;
    }
}

}  // namespace

void check_references(const Context& ctx) {
    for (const model::TargetObject& t : ctx.doc.animdef.target_objects) {
        if (!t.path_attr.text.empty()) {
            check_object_target(ctx, t.path_attr.text, t.path_attr.value_at, t.path + "/@Path",
                                "a TargetObject's Path");
        }
        for (const model::SubTarget& s : t.sub_targets) check_indices(ctx, s);
    }
    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        const model::Animation& node = *a.node;
        // Only where written: an inherited Target is judged at its source.
        if (!node.target.text.empty()) {
            check_object_target(ctx, node.target.text, node.target.value_at, node.path + "/@Target",
                                "an Animation's Target");
        }
        for (const model::Interpolator& ip : node.interpolators) check_keys(ctx, ip);
    }
    check_sensor_targets(ctx);
    check_names(ctx);
}

}  // namespace hsfanim::check
