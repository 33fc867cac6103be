#include "targets.h"

#include <array>
#include <limits>
#include <optional>
#include <utility>

#include "hsfanim/check/limits.h"
#include "hsfanim/check/target.h"
#include "hsfanim/model/item_parser.h"
#include "vectors.h"

namespace hsfanim::lower {
namespace {

using check::TargetType;

std::string_view trim(std::string_view s) {
    const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!s.empty() && ws(s.front())) s.remove_prefix(1);
    while (!s.empty() && ws(s.back())) s.remove_suffix(1);
    return s;
}

// Camera words as the last component of an SPATH (reference §6.11, §7.2). The
// specification's CAMERAPOS and CAMERATARGET are read as the roles HOOPS
// spells POSITION and TARGET (HOOPS itself does not know them; lint --hoops
// says so).
constexpr std::array<std::pair<std::string_view, fb::CameraRole>, 8> kCameraWords = {{
    {"POSITION", fb::CameraRole::Position},
    {"TARGET", fb::CameraRole::Target},
    {"TARGETFREE", fb::CameraRole::TargetFree},
    {"POSITIONFREE", fb::CameraRole::PositionFree},
    {"POSITIONTARGET", fb::CameraRole::PositionTarget},
    {"CAMERA", fb::CameraRole::Camera},
    {"CAMERAPOS", fb::CameraRole::Position},
    {"CAMERATARGET", fb::CameraRole::Target},
}};

// An object descriptor split for the table: kind, descriptor, id, camera role,
// and the key under which equal descriptors meet.
struct Split {
    fb::TargetKind kind = fb::TargetKind::None;
    std::string descriptor;
    std::int64_t id = 0;
    fb::CameraRole camera = fb::CameraRole::None;
    std::string key;
};

std::optional<Split> split_object(std::string_view text) {
    const check::TargetRef ref = check::parse_target(trim(text));
    Split s;
    switch (ref.type) {
        case TargetType::spath:
            s.kind = fb::TargetKind::Spath;
            break;
        case TargetType::tid:
            s.kind = fb::TargetKind::Tid;
            break;
        case TargetType::hkey:
            s.kind = fb::TargetKind::Hkey;
            break;
        default:
            return std::nullopt;
    }
    const std::string_view d = trim(ref.descriptor);
    s.descriptor = std::string(d);
    if (s.kind == fb::TargetKind::Spath) {
        const std::size_t slash = d.rfind('/');
        const std::string_view last = slash == std::string_view::npos ? d : d.substr(slash + 1);
        for (const auto& [word, role] : kCameraWords) {
            if (last != word) continue;
            s.camera = role;
            s.descriptor =
                std::string(slash == std::string_view::npos ? std::string_view() : d.substr(0, slash));
        }
    } else if (const auto id = model::parse_integer(d)) {
        s.id = *id;  // TARGET_NOT_INTEGER otherwise, which the checker reported
    }
    // What the target is once resolved, so that SCENE/CAMERAPOS and
    // SCENE/POSITION are one target, as their compiled forms are equal.
    s.key =
        std::string(ref.prefix) + ":" + std::to_string(static_cast<unsigned>(s.camera)) + ":" + s.descriptor;
    return s;
}

fb::SubTargetType sub_target_type(std::string_view text) {
    if (text == "FACES") return fb::SubTargetType::Faces;
    if (text == "VERTICES") return fb::SubTargetType::Vertices;
    if (text == "EDGES") return fb::SubTargetType::Edges;
    return fb::SubTargetType::Geometry;  // GEOMETRY, and what the XSD would have refused
}

}  // namespace

TargetTable::TargetTable(const model::Document& doc, const check::Resolved& resolved, Refusal& refusal)
    : resolved_(resolved) {
    const std::vector<model::TargetObject>& objects = doc.animdef.target_objects;
    for (const model::TargetObject& t : objects) {
        PlanTarget p;
        // A Path that is itself a TOB: stands for that alias's path; follow the
        // chain (a cycle, which the checker cannot see, ends as no path).
        const model::TargetObject* at = &t;
        std::optional<Split> split;
        for (std::size_t hops = 0; at != nullptr && hops <= objects.size(); ++hops) {
            const check::TargetRef ref = check::parse_target(trim(at->path_attr.text));
            if (ref.type != TargetType::tob) {
                split = split_object(at->path_attr.text);
                break;
            }
            at = alias(trim(ref.descriptor));
        }
        if (split) {
            p.kind = split->kind;
            p.descriptor = split->descriptor;
            p.id = split->id;
            p.camera = split->camera;
        }
        p.name = t.name.text;
        // check::kMaxKeyValue (the checker's rule, rules_keys.cpp): pivot and scale enter the
        // composed matrix, whose finiteness runtime-min's verifier argues from this bound.
        const auto fits = [&](const model::Attr<model::Vec3>& attr, const char* what) {
            for (const double v : *attr.value) {
                if (check::key_value_in_range(v)) continue;
                refusal.refuse(diag::Code::NUMBER_INVALID, attr.value_at,
                               {check::number_text(v), check::kKeyValueRange}, t.path + "/@" + what);
                return false;
            }
            return true;
        };
        if (t.pivot.value && fits(t.pivot, "Pivot")) p.pivot = to_vec3(*t.pivot.value);
        if (t.rotation.value) {
            if (check::zero_length(t.rotation.value->data(), 4)) {
                refusal.refuse(diag::Code::KEY_QUAT_ZERO, t.rotation.value_at, {}, t.path + "/@Rotation");
            } else {
                p.rotation = unit_quat(t.rotation.value->data());
            }
        }
        if (t.scale.value && fits(t.scale, "Scale")) p.scale = to_vec3(*t.scale.value);
        p.collision = t.collision.value_or(0) != 0;
        for (const model::SubTarget& s : t.sub_targets) {
            PlanSubTarget ps;
            ps.name = s.name.text;
            ps.type = sub_target_type(s.type.text);
            for (const std::int64_t i : s.indices.value.value_or(std::vector<std::int64_t>{})) {
                if (i < 0 || i > check::kMaxCount) {
                    refusal.refuse(diag::Code::NUMBER_INVALID, s.indices.value_at,
                                   {std::to_string(i), "; SubTarget indices count from 0 and are below 2^32"},
                                   s.path + "/@Indices");
                    break;
                }
                ps.indices.push_back(static_cast<std::uint32_t>(i));
            }
            p.sub_targets.push_back(std::move(ps));
        }
        const auto index = static_cast<std::int32_t>(targets_.size());
        // The first TargetObject with a path owns it (TARGET_OBJECT_DUPLICATE
        // forbids a second); later ones keep their own entry.
        if (split) by_key_.emplace(split->key, index);
        targets_.push_back(std::move(p));
        objects_.push_back(&t);
    }
}

const model::TargetObject* TargetTable::alias(std::string_view name) const {
    const auto it = resolved_.target_objects.find(name);
    return it == resolved_.target_objects.end() ? nullptr : it->second;
}

std::int32_t TargetTable::of_object(const model::TargetObject* t) const {
    for (std::size_t i = 0; i < objects_.size(); ++i) {
        if (objects_[i] == t) return static_cast<std::int32_t>(i);
    }
    return -1;
}

std::int32_t TargetTable::resolve(std::string_view text) {
    const check::TargetRef ref = check::parse_target(trim(text));
    if (ref.type == TargetType::tob) {
        const model::TargetObject* t = alias(trim(ref.descriptor));
        return t == nullptr ? -1 : of_object(t);
    }
    std::optional<Split> split = split_object(text);
    if (!split) return -1;
    const auto [it, fresh] = by_key_.emplace(split->key, static_cast<std::int32_t>(targets_.size()));
    if (fresh) {
        PlanTarget p;
        p.kind = split->kind;
        p.descriptor = std::move(split->descriptor);
        p.id = split->id;
        p.camera = split->camera;
        targets_.push_back(std::move(p));
    }
    return it->second;
}

}  // namespace hsfanim::lower
