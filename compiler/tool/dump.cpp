// hsfanim dump: a compiled .hsfa file as canonical JSON (the golden form of
// the corpus tests), after checking that it is one.
//
// The input is trusted in nothing. In order: a size cap, an aligned copy, the
// file identifier, flatbuffers::Verifier with limits taken from the buffer's
// own size, then the format's semantic invariants (schema/hsfanim.fbs, the
// "Invariants" block) — indices in range, ticks increasing, vector lengths,
// enum values, finite floats — so that printing never reads out of bounds and
// a bad file is refused with its reason (exit 1) rather than printed.
//
// The JSON has every field of the schema, in schema order, defaults included;
// absent vectors print as [], absent strings as "", absent structs as their
// documented defaults (null where the interpolator's kind has no such field).
// Floats are printed in their shortest round-trip form; string-table indices
// are printed, and next to them the strings they name. An .xml input is
// compiled in memory first (lint's checks with default options).
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "front_end.h"
#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/render.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "options.h"
#include "read_bytes.h"
#include "report.h"

namespace hsfanim::tool {
namespace {

using json = nlohmann::ordered_json;
namespace fbs = flatbuffers;

constexpr const char* kUsage =
    "Usage: hsfanim dump [OPTIONS] FILE.hsfa|FILE.xml|-\n"
    "\n"
    "Prints a compiled animation file as JSON: every field of schema/hsfanim.fbs\n"
    "in schema order, defaults included, floats in their shortest exact form.\n"
    "The file is verified first (identifier, FlatBuffers verifier, the format's\n"
    "invariants) and refused with the reason if it is not a valid .hsfa file.\n"
    "An .xml file is checked and compiled in memory and its result printed.\n"
    "\n"
    "Options:\n";

constexpr const char* kExit =
    "\n"
    "Exit status: 0 printed, 1 not a valid .hsfa file (or the .xml has errors),\n"
    "2 usage error, 3 the file could not be read, 4 internal error.\n";

std::vector<OptionSpec> specs() {
    return {
        {"help", 'h', false, "", "show this help and exit"},
        {"max-file-size", 0, true, "BYTES", "refuse inputs larger than BYTES (default 268435456)"},
    };
}

// ---- reading ---------------------------------------------------------------------------------

bool has_identifier(const std::vector<std::uint8_t>& b) {
    return b.size() >= 8 && std::memcmp(b.data() + 4, fb::DocumentIdentifier(), 4) == 0;
}

// ---- verification ------------------------------------------------------------------------------

template <class V>
std::size_t len(const V* v) {
    return v == nullptr ? 0 : v->size();
}

bool finite(float f) {
    return std::isfinite(f);
}
bool finite(const fb::Vec3* v) {
    return v == nullptr || (finite(v->x()) && finite(v->y()) && finite(v->z()));
}

std::uint32_t stride(fb::InterpolatorKind k) {
    switch (k) {
        case fb::InterpolatorKind::Pos:
        case fb::InterpolatorKind::Trail:
        case fb::InterpolatorKind::Scale:
        case fb::InterpolatorKind::Color:
            return 3;
        case fb::InterpolatorKind::QuatRot:
            return 4;
        case fb::InterpolatorKind::AxisRot:
            return 1;
        case fb::InterpolatorKind::Matrix:
            return 16;
        case fb::InterpolatorKind::InstanceCreate:
            return 3;
        case fb::InterpolatorKind::SegSwitch:
        case fb::InterpolatorKind::AttSwitch:
        case fb::InterpolatorKind::SegMove:
        case fb::InterpolatorKind::VertexMorph:
        case fb::InterpolatorKind::ColorMorph:
            return 1;
    }
    return 0;
}

bool string_keys(fb::InterpolatorKind k) {
    switch (k) {
        case fb::InterpolatorKind::SegSwitch:
        case fb::InterpolatorKind::AttSwitch:
        case fb::InterpolatorKind::SegMove:
        case fb::InterpolatorKind::VertexMorph:
        case fb::InterpolatorKind::ColorMorph:
        case fb::InterpolatorKind::InstanceCreate:
            return true;
        default:
            return false;
    }
}

bool unit(float x, float y, float z, float w) {
    const double l = std::sqrt(double{x} * x + double{y} * y + double{z} * z + double{w} * w);
    return std::fabs(l - 1) <= 1e-5;
}

template <class E>
bool in_enum(E e, E max) {
    return static_cast<unsigned>(e) <= static_cast<unsigned>(max);
}

// The semantic invariants of the format (the schema's "Invariants" block).
// Returns the first one broken.
class Semantics {
public:
    explicit Semantics(const fb::Document& d) : d_(d) {}

    std::optional<std::string> check() {
        if (!document() || !targets() || !timelines() || !interpolators() || !animations() || !sensors()) {
            return error_;
        }
        return std::nullopt;
    }

private:
    bool fail(std::string what) {
        error_ = std::move(what);
        return false;
    }

    bool document() {
        const fb::FormatVersion* v = d_.format_version();
        if (v->major() != lower::format_major) {
            return fail("format version " + std::to_string(v->major()) + "." + std::to_string(v->minor()) +
                        " is not one this hsfanim reads (" + std::to_string(lower::format_major) + ".x)");
        }
        if (d_.ticks_per_second() == 0) return fail("ticks_per_second is 0");
        return true;
    }

    bool targets() {
        for (std::size_t i = 0; i < len(d_.targets()); ++i) {
            const fb::Target* t = d_.targets()->Get(static_cast<fbs::uoffset_t>(i));
            const std::string at = "target " + std::to_string(i);
            if (!in_enum(t->kind(), fb::TargetKind::MAX) || !in_enum(t->camera(), fb::CameraRole::MAX)) {
                return fail(at + " has an unknown kind or camera role");
            }
            if (!finite(t->pivot()) || !finite(t->scale()))
                return fail(at + " has a value that is not finite");
            if (const fb::Quat* q = t->rotation(); q != nullptr && !unit(q->x(), q->y(), q->z(), q->w())) {
                return fail(at + " has a rotation that is not a unit quaternion");
            }
            for (std::size_t s = 0; s < len(t->sub_targets()); ++s) {
                if (!in_enum(t->sub_targets()->Get(static_cast<fbs::uoffset_t>(s))->type(),
                             fb::SubTargetType::MAX)) {
                    return fail(at + " has a sub-target of unknown type");
                }
            }
        }
        return true;
    }

    bool modifiers(const fbs::Vector<const fb::Modifier*>* m, const fbs::Vector<const fb::Tcb*>* tcb,
                   std::size_t n, const std::string& at) {
        if (m != nullptr && m->size() != n)
            return fail(at + " has " + std::to_string(m->size()) + " modifiers for " + std::to_string(n) +
                        " items");
        if (tcb != nullptr && tcb->size() != n)
            return fail(at + " has " + std::to_string(tcb->size()) + " TCB parameters for " +
                        std::to_string(n) + " items");
        for (std::size_t i = 0; i < len(m); ++i) {
            const fb::Modifier* x = m->Get(static_cast<fbs::uoffset_t>(i));
            if (!in_enum(x->curve(), fb::Curve::MAX) ||
                (x->flags() & ~fb::KeyFlags::ANY) != fb::KeyFlags::NONE) {
                return fail(at + " has an unknown modifier");
            }
        }
        for (std::size_t i = 0; i < len(tcb); ++i) {
            const fb::Tcb* x = tcb->Get(static_cast<fbs::uoffset_t>(i));
            if (!finite(x->tension()) || !finite(x->continuity()) || !finite(x->bias())) {
                return fail(at + " has a TCB parameter that is not finite");
            }
        }
        return true;
    }

    bool timelines() {
        for (std::size_t i = 0; i < len(d_.timelines()); ++i) {
            const fb::Timeline* t = d_.timelines()->Get(static_cast<fbs::uoffset_t>(i));
            const std::string at = "timeline " + std::to_string(i);
            const auto* ticks = t->ticks();
            if (ticks->size() == 0) return fail(at + " has no ticks");
            for (fbs::uoffset_t k = 0; k < ticks->size(); ++k) {
                if (ticks->Get(k) > 2147483647U) return fail(at + " has a tick above 2^31");
                if (k > 0 && ticks->Get(k) <= ticks->Get(k - 1))
                    return fail(at + " has ticks that do not increase");
            }
            if (!modifiers(t->modifiers(), t->tcb(), ticks->size(), at)) return false;
        }
        return true;
    }

    bool interpolators() {
        const std::size_t strings = len(d_.strings());
        for (std::size_t i = 0; i < len(d_.interpolators()); ++i) {
            const fb::Interpolator* ip = d_.interpolators()->Get(static_cast<fbs::uoffset_t>(i));
            const std::string at = "interpolator " + std::to_string(i);
            const fb::InterpolatorKind kind = ip->kind();
            if (!in_enum(kind, fb::InterpolatorKind::MAX)) return fail(at + " has an unknown kind");
            if (ip->key_count() == 0 || ip->keys_per_tick() == 0) return fail(at + " has no keys");
            const std::uint64_t items = std::uint64_t{ip->key_count()} * stride(kind);
            if (string_keys(kind)) {
                if (len(ip->strings()) != items || ip->values() != nullptr) {
                    return fail(at + " does not have " + std::to_string(items) + " string keys");
                }
                for (fbs::uoffset_t s = 0; s < ip->strings()->size(); ++s) {
                    if (ip->strings()->Get(s) >= strings)
                        return fail(at + " names a string that does not exist");
                }
            } else {
                if (len(ip->values()) != items || ip->strings() != nullptr) {
                    return fail(at + " does not have " + std::to_string(items) + " values");
                }
                for (fbs::uoffset_t v = 0; v < ip->values()->size(); ++v) {
                    if (!finite(ip->values()->Get(v))) return fail(at + " has a value that is not finite");
                }
                if (kind == fb::InterpolatorKind::QuatRot) {
                    for (fbs::uoffset_t q = 0; q + 3 < ip->values()->size(); q += 4) {
                        const auto* v = ip->values();
                        if (!unit(v->Get(q), v->Get(q + 1), v->Get(q + 2), v->Get(q + 3))) {
                            return fail(at + " has a quaternion that is not a unit one");
                        }
                    }
                }
            }
            if (!modifiers(ip->modifiers(), ip->tcb(), ip->key_count(), at)) return false;
            if (ip->spins() != nullptr && ip->spins()->size() != ip->key_count()) {
                return fail(at + " has spins for a different number of keys");
            }
            if ((ip->axis() != nullptr && kind != fb::InterpolatorKind::AxisRot) ||
                (ip->direction() != nullptr && kind != fb::InterpolatorKind::Pos)) {
                return fail(at + " has an axis or direction that its kind does not have");
            }
            for (const fb::Vec3* v : {ip->axis(), ip->direction()}) {
                if (v != nullptr && !unit(v->x(), v->y(), v->z(), 0))
                    return fail(at + " has an axis that is not a unit one");
            }
            if (!finite(ip->axis()) || !finite(ip->direction()))
                return fail(at + " has a vector that is not finite");
            if (!in_enum(ip->color_component(), fb::ColorComponent::MAX) ||
                !in_enum(ip->trail_type(), fb::TrailType::MAX)) {
                return fail(at + " has an unknown colour component or trail type");
            }
        }
        return true;
    }

    bool animations() {
        const std::size_t n = len(d_.animations());
        std::vector<std::uint32_t> children(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            const fb::Animation* a = d_.animations()->Get(static_cast<fbs::uoffset_t>(i));
            const std::string at = "animation " + std::to_string(i);
            if (std::uint64_t{i} + a->descendant_count() >= n)
                return fail(at + " has a subtree past the end");
            if (a->parent() >= 0) {
                const auto p = static_cast<std::size_t>(a->parent());
                if (p >= i) return fail(at + " does not come after its parent");
                const fb::Animation* pa = d_.animations()->Get(static_cast<fbs::uoffset_t>(p));
                if (std::uint64_t{i} + a->descendant_count() > std::uint64_t{p} + pa->descendant_count()) {
                    return fail(at + " lies outside its parent's subtree");
                }
                ++children[p];
            } else if (a->parent() != -1) {
                return fail(at + " has a negative parent");
            }
            if (a->target() < -1 ||
                (a->target() >= 0 && static_cast<std::size_t>(a->target()) >= len(d_.targets()))) {
                return fail(at + " names a target that does not exist");
            }
            if (a->timeline() < -1 ||
                (a->timeline() >= 0 && static_cast<std::size_t>(a->timeline()) >= len(d_.timelines()))) {
                return fail(at + " names a timeline that does not exist");
            }
            if (std::uint64_t{a->first_interpolator()} + a->interpolator_count() > len(d_.interpolators())) {
                return fail(at + " names interpolators that do not exist");
            }
            if (a->interpolator_count() > 0 && a->timeline() < 0)
                return fail(at + " has interpolators but no timeline");
            if (a->timeline() >= 0) {
                const std::uint64_t ticks =
                    d_.timelines()->Get(static_cast<fbs::uoffset_t>(a->timeline()))->ticks()->size();
                for (std::uint32_t k = 0; k < a->interpolator_count(); ++k) {
                    const fb::Interpolator* ip = d_.interpolators()->Get(a->first_interpolator() + k);
                    const bool ok = ip->keys_per_tick() == 1 ? ip->key_count() <= ticks
                                                             : ip->key_count() == ticks * ip->keys_per_tick();
                    if (!ok) return fail(at + " has an interpolator whose keys do not fit its timeline");
                }
            }
            if (a->instance_of() >= 0) {
                const auto src = static_cast<std::size_t>(a->instance_of());
                if (src >= n || src == i)
                    return fail(at + " is an instance of an animation that does not exist");
                const fb::Animation* s = d_.animations()->Get(static_cast<fbs::uoffset_t>(src));
                if (s->instance_of() != -1) return fail(at + " is an instance of an instance");
                if (s->timeline() != a->timeline() || s->first_interpolator() != a->first_interpolator() ||
                    s->interpolator_count() != a->interpolator_count()) {
                    return fail(at + " is an instance that does not share its source's keys");
                }
            } else if (a->instance_of() < -1) {
                return fail(at + " has a negative instance_of");
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (d_.animations()->Get(static_cast<fbs::uoffset_t>(i))->child_count() != children[i]) {
                return fail("animation " + std::to_string(i) + " has a wrong child count");
            }
        }
        return true;
    }

    bool reference(fb::RefKind kind, std::int32_t target, const std::string& at) {
        std::size_t size = 0;
        switch (kind) {
            case fb::RefKind::None:
                return target == -1 || fail(at + " has a target index but no target kind");
            case fb::RefKind::Animation:
                size = len(d_.animations());
                break;
            case fb::RefKind::Sensor:
                size = len(d_.sensors());
                break;
            case fb::RefKind::Target:
                size = len(d_.targets());
                break;
            default:
                return fail(at + " has an unknown target kind");
        }
        if (target < 0 || static_cast<std::size_t>(target) >= size)
            return fail(at + " names a target that does not exist");
        return true;
    }

    bool sensors() {
        for (std::size_t i = 0; i < len(d_.sensors()); ++i) {
            const fb::Sensor* s = d_.sensors()->Get(static_cast<fbs::uoffset_t>(i));
            const std::string at = "sensor " + std::to_string(i);
            for (std::size_t c = 0; c < len(s->conditions()); ++c) {
                const fb::Condition* x = s->conditions()->Get(static_cast<fbs::uoffset_t>(c));
                const std::string cat = at + " condition " + std::to_string(c);
                if (!in_enum(x->event(), fb::Event::MAX)) return fail(cat + " has an unknown event");
                if (!reference(x->target_kind(), x->target(), cat)) return false;
            }
            for (std::size_t a = 0; a < len(s->actions()); ++a) {
                const fb::Action* x = s->actions()->Get(static_cast<fbs::uoffset_t>(a));
                // An unknown action type is allowed: players ignore it (schema, E1).
                if (!reference(x->target_kind(), x->target(), at + " action " + std::to_string(a)))
                    return false;
            }
        }
        return true;
    }

    const fb::Document& d_;
    std::string error_;
};

// ---- JSON -----------------------------------------------------------------------------------------

// The shortest decimal that reads back as `f`, as a JSON number: the double
// nearest to that decimal prints as the same digits.
json number(float f) {
    std::array<char, 32> buf{};
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), f);
    double d = 0;
    std::from_chars(buf.data(), r.ptr, d);
    return d;
}

json text(const fbs::String* s) {
    return s == nullptr ? std::string() : s->str();
}

template <class E>
json enum_name(E e, const char* name) {
    if (name != nullptr && *name != '\0') return name;
    return static_cast<unsigned>(e);  // out of the enum (only ActionType gets here after verification)
}

// A struct field, or the schema's documented default when it is absent.
json vec3(const fb::Vec3* v, const fb::Vec3& absent) {
    if (v == nullptr) v = &absent;
    return json{{"x", number(v->x())}, {"y", number(v->y())}, {"z", number(v->z())}};
}

json quat(const fb::Quat* q) {
    const fb::Quat identity(0, 0, 0, 1);
    if (q == nullptr) q = &identity;
    return json{{"x", number(q->x())}, {"y", number(q->y())}, {"z", number(q->z())}, {"w", number(q->w())}};
}

json flags(fb::KeyFlags f) {
    json out = json::array();
    for (const fb::KeyFlags bit : fb::EnumValuesKeyFlags()) {
        if ((f & bit) != fb::KeyFlags::NONE) out.push_back(fb::EnumNameKeyFlags(bit));
    }
    return out;
}

json modifiers(const fbs::Vector<const fb::Modifier*>* m) {
    json out = json::array();
    for (std::size_t i = 0; i < len(m); ++i) {
        const fb::Modifier* x = m->Get(static_cast<fbs::uoffset_t>(i));
        out.push_back(json{{"curve", enum_name(x->curve(), fb::EnumNameCurve(x->curve()))},
                           {"flags", flags(x->flags())}});
    }
    return out;
}

json tcb(const fbs::Vector<const fb::Tcb*>* t) {
    json out = json::array();
    for (std::size_t i = 0; i < len(t); ++i) {
        const fb::Tcb* x = t->Get(static_cast<fbs::uoffset_t>(i));
        out.push_back(json{{"tension", number(x->tension())},
                           {"continuity", number(x->continuity())},
                           {"bias", number(x->bias())}});
    }
    return out;
}

template <class T>
json scalars(const fbs::Vector<T>* v) {
    json out = json::array();
    for (std::size_t i = 0; i < len(v); ++i) out.push_back(v->Get(static_cast<fbs::uoffset_t>(i)));
    return out;
}

json floats(const fbs::Vector<float>* v) {
    json out = json::array();
    for (std::size_t i = 0; i < len(v); ++i) out.push_back(number(v->Get(static_cast<fbs::uoffset_t>(i))));
    return out;
}

json string_list(const fbs::Vector<fbs::Offset<fbs::String>>* v) {
    json out = json::array();
    for (std::size_t i = 0; i < len(v); ++i) out.push_back(v->Get(static_cast<fbs::uoffset_t>(i))->str());
    return out;
}

json to_json(const fb::Document& d) {
    json j;
    j["file_identifier"] = fb::DocumentIdentifier();
    j["format_version"] =
        json{{"major", d.format_version()->major()}, {"minor", d.format_version()->minor()}};
    j["name"] = text(d.name());
    j["version"] = text(d.version());
    j["vendor"] = text(d.vendor());
    j["ticks_per_second"] = d.ticks_per_second();
    j["delay"] = d.delay();
    j["file"] = text(d.file());
    j["strings"] = string_list(d.strings());

    j["targets"] = json::array();
    for (std::size_t i = 0; i < len(d.targets()); ++i) {
        const fb::Target* t = d.targets()->Get(static_cast<fbs::uoffset_t>(i));
        json subs = json::array();
        for (std::size_t s = 0; s < len(t->sub_targets()); ++s) {
            const fb::SubTarget* st = t->sub_targets()->Get(static_cast<fbs::uoffset_t>(s));
            subs.push_back(json{{"name", text(st->name())},
                                {"type", enum_name(st->type(), fb::EnumNameSubTargetType(st->type()))},
                                {"indices", scalars(st->indices())}});
        }
        j["targets"].push_back(json{{"kind", enum_name(t->kind(), fb::EnumNameTargetKind(t->kind()))},
                                    {"descriptor", text(t->descriptor())},
                                    {"id", t->id()},
                                    {"camera", enum_name(t->camera(), fb::EnumNameCameraRole(t->camera()))},
                                    {"name", text(t->name())},
                                    {"pivot", vec3(t->pivot(), fb::Vec3(0, 0, 0))},
                                    {"rotation", quat(t->rotation())},
                                    {"scale", vec3(t->scale(), fb::Vec3(1, 1, 1))},
                                    {"collision", t->collision()},
                                    {"sub_targets", subs}});
    }

    j["timelines"] = json::array();
    for (std::size_t i = 0; i < len(d.timelines()); ++i) {
        const fb::Timeline* t = d.timelines()->Get(static_cast<fbs::uoffset_t>(i));
        j["timelines"].push_back(json{{"ticks", scalars(t->ticks())},
                                      {"modifiers", modifiers(t->modifiers())},
                                      {"tcb", tcb(t->tcb())}});
    }

    j["interpolators"] = json::array();
    for (std::size_t i = 0; i < len(d.interpolators()); ++i) {
        const fb::Interpolator* ip = d.interpolators()->Get(static_cast<fbs::uoffset_t>(i));
        json resolved = json::array();
        for (std::size_t s = 0; s < len(ip->strings()); ++s) {
            resolved.push_back(d.strings()->Get(ip->strings()->Get(static_cast<fbs::uoffset_t>(s)))->str());
        }
        json x;
        x["kind"] = enum_name(ip->kind(), fb::EnumNameInterpolatorKind(ip->kind()));
        x["name"] = text(ip->name());
        x["key_count"] = ip->key_count();
        x["keys_per_tick"] = ip->keys_per_tick();
        x["values"] = floats(ip->values());
        x["strings"] = scalars(ip->strings());
        x["string_values"] = resolved;
        x["modifiers"] = modifiers(ip->modifiers());
        x["tcb"] = tcb(ip->tcb());
        x["spins"] = scalars(ip->spins());
        // Defaults where the kind has the field, null where it has none.
        x["axis"] =
            ip->kind() == fb::InterpolatorKind::AxisRot ? vec3(ip->axis(), fb::Vec3(0, 0, 1)) : json();
        x["follow_path"] = ip->follow_path();
        x["direction"] =
            ip->kind() == fb::InterpolatorKind::Pos ? vec3(ip->direction(), fb::Vec3(0, 1, 0)) : json();
        x["color_component"] =
            enum_name(ip->color_component(), fb::EnumNameColorComponent(ip->color_component()));
        x["geom_types"] = string_list(ip->geom_types());
        x["trail_type"] = enum_name(ip->trail_type(), fb::EnumNameTrailType(ip->trail_type()));
        x["trail_color"] = text(ip->trail_color());
        x["trail_weight"] = ip->trail_weight();
        x["trail_style"] = text(ip->trail_style());
        x["use_findex"] = ip->use_findex();
        j["interpolators"].push_back(std::move(x));
    }

    j["animations"] = json::array();
    for (std::size_t i = 0; i < len(d.animations()); ++i) {
        const fb::Animation* a = d.animations()->Get(static_cast<fbs::uoffset_t>(i));
        json x;
        x["name"] = text(a->name());
        x["parent"] = a->parent();
        x["child_count"] = a->child_count();
        x["descendant_count"] = a->descendant_count();
        x["target"] = a->target();
        x["timeline"] = a->timeline();
        x["first_interpolator"] = a->first_interpolator();
        x["interpolator_count"] = a->interpolator_count();
        x["instance_of"] = a->instance_of();
        x["loop"] = a->loop();
        x["rloop"] = a->rloop();
        x["delay"] = a->delay();
        x["active"] = a->active();
        x["current_tick"] = a->current_tick();
        x["accel_time"] = a->accel_time();
        x["decel_time"] = a->decel_time();
        j["animations"].push_back(std::move(x));
    }

    j["sensors"] = json::array();
    for (std::size_t i = 0; i < len(d.sensors()); ++i) {
        const fb::Sensor* s = d.sensors()->Get(static_cast<fbs::uoffset_t>(i));
        json conditions = json::array();
        for (std::size_t c = 0; c < len(s->conditions()); ++c) {
            const fb::Condition* x = s->conditions()->Get(static_cast<fbs::uoffset_t>(c));
            conditions.push_back(
                json{{"event", enum_name(x->event(), fb::EnumNameEvent(x->event()))},
                     {"target_kind", enum_name(x->target_kind(), fb::EnumNameRefKind(x->target_kind()))},
                     {"target", x->target()},
                     {"value", text(x->value())},
                     {"invert", x->invert()},
                     {"idle_only", x->idle_only()}});
        }
        json actions = json::array();
        for (std::size_t a = 0; a < len(s->actions()); ++a) {
            const fb::Action* x = s->actions()->Get(static_cast<fbs::uoffset_t>(a));
            actions.push_back(
                json{{"type", enum_name(x->type(), fb::EnumNameActionType(x->type()))},
                     {"type_name", text(x->type_name())},
                     {"target_kind", enum_name(x->target_kind(), fb::EnumNameRefKind(x->target_kind()))},
                     {"target", x->target()},
                     {"target_text", text(x->target_text())},
                     {"value", text(x->value())},
                     {"value_delay", x->value_delay()},
                     {"delay", x->delay()}});
        }
        j["sensors"].push_back(json{{"name", text(s->name())},
                                    {"active", s->active()},
                                    {"delay", s->delay()},
                                    {"conditions", conditions},
                                    {"actions", actions}});
    }
    return j;
}

// Pretty-printing for goldens: objects one member per line, but arrays of
// scalars, and objects of at most four scalars or scalar arrays (vectors,
// modifiers), on one line, so that keys and ticks stay readable and diffs
// stay small.
bool scalar_array(const json& j) {
    if (!j.is_array()) return false;
    for (const auto& v : j) {
        if (v.is_structured()) return false;
    }
    return true;
}

bool flat(const json& j) {
    if (!j.is_structured()) return true;
    if (j.is_array()) return scalar_array(j);
    if (j.size() > 4) return false;
    for (const auto& v : j) {
        if (v.is_structured() && !scalar_array(v)) return false;
    }
    return true;
}

// "\u0085" for the C1 control U+0085.
std::string unicode_escape(unsigned c) {
    constexpr const char* hex = "0123456789abcdef";
    return std::string("\\u00") + hex[(c >> 4) & 0xF] + hex[c & 0xF];
}

// A scalar as JSON text. Strings come from an untrusted buffer: invalid
// UTF-8 is replaced (U+FFFD) rather than thrown on, and DEL and the C1
// controls, which JSON allows raw but terminals act on, are escaped like the
// C0 ones.
std::string scalar_text(const json& j) {
    const std::string raw = j.dump(-1, ' ', false, json::error_handler_t::replace);
    if (!j.is_string()) return raw;
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        const auto c = static_cast<unsigned char>(raw[i]);
        const auto next = i + 1 < raw.size() ? static_cast<unsigned char>(raw[i + 1]) : 0U;
        if (c == 0x7F) {
            out += "\\u007f";
        } else if (c == 0xC2 && next >= 0x80 && next <= 0x9F) {
            out += unicode_escape(next);
            ++i;
        } else {
            out += raw[i];
        }
    }
    return out;
}

void render_flat(std::ostream& out, const json& j) {
    if (!j.is_structured()) {
        out << scalar_text(j);
        return;
    }
    const bool object = j.is_object();
    out << (object ? '{' : '[');
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first) out << ", ";
        first = false;
        if (object) out << scalar_text(json(it.key())) << ": ";
        render_flat(out, it.value());
    }
    out << (object ? '}' : ']');
}

void render(std::ostream& out, const json& j, int indent) {
    if (flat(j)) {
        render_flat(out, j);
        return;
    }
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    const bool object = j.is_object();
    out << (object ? "{\n" : "[\n");
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first) out << ",\n";
        first = false;
        out << pad;
        if (object) out << scalar_text(json(it.key())) << ": ";
        render(out, it.value(), indent + 2);
    }
    out << '\n' << std::string(static_cast<std::size_t>(indent), ' ') << (object ? '}' : ']');
}

int refuse(const std::string& file, const std::string& why) {
    std::cerr << "hsfanim dump: " << diag::printable(file) << ": " << why << '\n';
    return exit_input;
}


}  // namespace

int run_dump(int argc, char** argv) {
    Options o(specs(), argc, argv, 2);
    if (!o.error().empty()) return usage_error("dump", o.error());
    if (o.has("help")) {
        std::cout << kUsage << o.help() << kExit;
        return exit_ok;
    }
    if (o.positional().size() != 1) return usage_error("dump", "needs exactly one input file");
    std::size_t max = std::size_t{256} << 20;
    if (auto m = o.value("max-file-size")) {
        const auto n = parse_count(*m);
        if (!n) return usage_error("dump", "--max-file-size needs a number of bytes");
        // The verifier cannot take buffers of 2 GiB and more.
        max = std::min<std::size_t>(*n, FLATBUFFERS_MAX_BUFFER_SIZE - 1);
    }
    const std::string file = o.positional().front();
    std::string err;
    auto bytes = read_bytes(file, max, err);
    if (!bytes) {
        std::cerr << "hsfanim dump: cannot read '" << diag::printable(file) << "': " << err << '\n';
        return exit_io;
    }
    if (!has_identifier(*bytes)) {
        std::size_t first = 0;
        while (first < bytes->size() && std::isspace((*bytes)[first]) != 0) ++first;
        const bool xml = file.ends_with(".xml") || (first < bytes->size() && (*bytes)[first] == '<');
        if (!xml) {
            std::string id;
            for (std::size_t i = 4; i < 8 && i < bytes->size(); ++i) id += static_cast<char>((*bytes)[i]);
            return refuse(file, bytes->size() < 8
                                    ? "not an .hsfa file (" + std::to_string(bytes->size()) + " bytes)"
                                    : "not an .hsfa file (its identifier is '" + diag::printable(id) +
                                          "', not 'HSFA')");
        }
        int status = exit_ok;
        auto compiled = compile_xml(file, std::move(*bytes), status);
        if (!compiled) return status;
        bytes = std::move(compiled);
    }
    // Limits from the buffer itself: in a tree every table takes at least 4
    // bytes of its own, so more visits than size/4 mean shared (DAG) offsets,
    // which the compiler never writes; the schema nests 6 deep.
    fbs::Verifier::Options limits;
    limits.max_depth = 16;
    limits.max_tables = static_cast<fbs::uoffset_t>(bytes->size() / 4 + 1);
    fbs::Verifier verifier(bytes->data(), bytes->size(), limits);
    if (!fb::VerifyDocumentBuffer(verifier)) {
        return refuse(file, "not a valid .hsfa file (the FlatBuffers verifier rejects it)");
    }
    const fb::Document* doc = fb::GetDocument(bytes->data());
    if (auto broken = Semantics(*doc).check()) return refuse(file, "not a valid .hsfa file: " + *broken);
    render(std::cout, to_json(*doc), 0);
    std::cout << '\n';
    return exit_ok;
}

}  // namespace hsfanim::tool
