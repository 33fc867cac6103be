// hsfanim dump: a compiled .hsfa file as canonical JSON (the golden form of
// the corpus tests), after checking that it is one.
//
// The input is trusted in nothing: after a size cap it is opened exactly as a
// player opens it (rt::Program::open: identifier, integrity trailer,
// FlatBuffers verifier, the format's invariants), so that printing never
// reads out of bounds and a bad file is refused with the runtime's reason
// (exit 1) rather than printed.
//
// The JSON has every field of the schema, in schema order, defaults included;
// absent vectors print as [], absent strings as "", absent structs as their
// documented defaults (null where the interpolator's kind has no such field).
// Floats are printed in their shortest round-trip form; string-table indices
// are printed, and next to them the strings they name; decimal and quantized
// keys are printed as stored (dec_keys, quant_keys: the packed bytes), and
// next to them the floats they decode to (decoded_values); packed ticks
// likewise (tick_keys, and decoded_ticks). An .xml input is
// compiled in memory first (lint's checks with default options).
#include <array>
#include <charconv>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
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
#include "hsfanim/rt/integrity.h"
#include "hsfanim/rt/keys.h"
#include "hsfanim/rt/program.h"
#include "hsfanim/rt/ticks.h"
#include "options.h"
#include "report.h"
#include "read_bytes.h"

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

// ---- verification: rt::Program::open, the runtime's own -------------------------------------

template <class V>
std::size_t len(const V* v) {
    return v == nullptr ? 0 : v->size();
}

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

// A decimal or quantized interpolator's keys as they decode (rt::key_value,
// what plays), beside the stored integers as string_values is beside
// strings; empty when the keys are floats (`values` shows them).
json decoded(const rt::Program& program, std::uint32_t interpolator) {
    json out = json::array();
    const fb::Interpolator* ip = program.document().interpolators()->Get(interpolator);
    const std::uint32_t stride = rt::key_stride(program, interpolator);
    if ((ip->quant_bits() == 0 && ip->dec_base() == nullptr) || stride == 0) return out;
    float key[rt::max_key_floats];
    for (std::uint32_t k = 0; k < ip->key_count(); ++k) {
        if (!rt::key_value(program, interpolator, k, key)) break;
        for (std::uint32_t c = 0; c < stride; ++c) out.push_back(number(key[c]));
    }
    return out;
}

json to_json(const rt::Program& program) {
    const fb::Document& d = program.document();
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
        json decoded_ticks = json::array();
        if (t->tick_count() != 0) {
            const rt::Ticks ticks(*t);
            for (std::uint32_t k = 0; k < ticks.size(); ++k) decoded_ticks.push_back(ticks[k]);
        }
        j["timelines"].push_back(json{{"ticks", scalars(t->ticks())},
                                      {"modifiers", modifiers(t->modifiers())},
                                      {"tcb", tcb(t->tcb())},
                                      {"tick_count", t->tick_count()},
                                      {"tick_base", t->tick_base()},
                                      {"tick_bits", t->tick_bits()},
                                      {"tick_keys", scalars(t->tick_keys())},
                                      {"decoded_ticks", decoded_ticks}});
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
        x["quant_bits"] = ip->quant_bits();
        x["quant_min"] = floats(ip->quant_min());
        x["quant_step"] = floats(ip->quant_step());
        x["quant_keys"] = scalars(ip->quant_keys());
        x["dec_digits"] = ip->dec_digits();
        x["dec_base"] = scalars(ip->dec_base());
        x["dec_bits"] = scalars(ip->dec_bits());
        x["dec_keys"] = scalars(ip->dec_keys());
        x["decoded_values"] = decoded(program, static_cast<std::uint32_t>(i));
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
        // Sensor.name is deprecated (not written since format 1.2's writers), so not printed.
        j["sensors"].push_back(json{{"active", s->active()},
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
    const auto cap = binary_size_cap(o);
    if (!cap) return usage_error("dump", "--max-file-size needs a number of bytes");
    const std::size_t max = *cap;
    const std::string file = o.positional().front();
    int status = exit_input;
    const auto bytes = program_bytes("dump", file, max, status);
    if (!bytes) return status;
    if (!has_identifier(*bytes)) {  // neither a .hsfa nor XML
        std::string id;
        for (std::size_t i = 4; i < 8 && i < bytes->size(); ++i) id += static_cast<char>((*bytes)[i]);
        return refuse(file, bytes->size() < 8 ? "not an .hsfa file (" + std::to_string(bytes->size()) + " bytes)"
                                              : "not an .hsfa file (its identifier is '" + diag::printable(id) +
                                                    "', not 'HSFA')");
    }
    rt::Error error;
    const auto program = rt::Program::open(bytes->data(), bytes->size(), &error);
    if (!program) return refuse(file, error.message);
    json j = to_json(*program);
    // The trailer (rt/integrity.h) is not part of the FlatBuffer; its
    // checksum is printed so that a golden pins the exact bytes.
    const std::size_t payload = bytes->size() - rt::trailer_size;
    json trailer = {{"payload_bytes", payload}, {"crc32c", rt::crc32c(bytes->data(), payload)}};
    j.push_back({"trailer", std::move(trailer)});
    render(std::cout, j, 0);
    std::cout << '\n';
    return exit_ok;
}

}  // namespace hsfanim::tool
