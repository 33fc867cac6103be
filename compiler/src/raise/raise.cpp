// Raising a program: the root, TargetObjects, the animation tree and the
// sensors. Targets are targets.cpp's, timelines and interpolators keys.cpp's,
// names names.cpp's; the order of work follows lowering's
// (compiler/src/lower/plan.cpp), whose choices each part undoes:
//   - lowering resolves every parameter of a nested animation by
//     inheritance, so a parameter is written where it differs from what the
//     animation would inherit (its parent's resolved value, or the default
//     at the top level) and the tree resolves back to the same values. A
//     nested animation without a target under a parent with one has no
//     spelling: an empty or absent Target inherits;
//   - an instance's Timeline and interpolators are its source's, so they are
//     written once, with the source; the instance gets InstanceOf;
//   - a reference (Target, InstanceOf) is chosen so that the checker's own
//     resolution takes it back to the same index, or raising fails;
//   - Activate and Continue store their Value also as a delay: it must be
//     the one that Value lowers to.
#include "hsfanim/raise/raise.h"

#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "hsfanim/check/limits.h"
#include "hsfanim/check/sensor_vocabulary.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/item_parser.h"
#include "hsfanim/model/load.h"
#include "keys.h"
#include "names.h"
#include "numbers.h"
#include "sharing.h"
#include "targets.h"
#include "text.h"
#include "vectors.h"
#include "why.h"
#include "writer.h"

namespace hsfanim::raise {
namespace {

namespace fbs = flatbuffers;

std::string floats(std::initializer_list<float> values) {
    std::string out;
    for (const float f : values) {
        if (!out.empty()) out += ' ';
        append_float(out, f);
    }
    return out;
}

std::string flag(bool b) {
    return b ? "1" : "0";
}

class Raiser {
public:
    Raiser(const fb::Document& doc, Why& why) : doc_(doc), why_(why), names_(doc) {}

    std::optional<Raised> run() {
        if (!version() || !check_sharing(doc_, why_) || !depth() ||
            !plan_targets(doc_, uses(), targets_, why_)) {
            return std::nullopt;
        }
        referenced_sensors_ = referenced_sensors();
        if (!root()) return std::nullopt;
        return Raised{out_.take(), decoded_};
    }

private:
    const fb::Animation& animation_at(std::size_t i) const { return *at(doc_.animations(), i); }

    bool fail(std::string message) { return why_.fail(std::move(message)); }

    // Writes an optional string attribute; fails when it cannot be written.
    bool text_attribute(const char* name, const fbs::String* s, const std::string& what) {
        std::optional<std::string> text;
        if (!optional_text(s, what, text, why_)) return false;
        if (text) out_.attribute(name, *text);
        return true;
    }

    // Fields of a newer minor than the runtime that opened the file knows
    // would be lost (readers ignore what they do not know); within it, every
    // field is raised (a quantized track as its decoded values: keys.cpp) or
    // refused.
    bool version() {
        const fb::FormatVersion& v = *doc_.format_version();
        if (v.major() == lower::format_major && v.minor() <= rt::known_minor) return true;
        return fail("the file has format version " + std::to_string(v.major()) + "." +
                    std::to_string(v.minor()) + ", newer than the " + std::to_string(lower::format_major) +
                    "." + std::to_string(rt::known_minor) +
                    " this decompiler knows; what is new in it would be lost");
    }

    // The document's element nesting must stay within what the reader accepts.
    bool depth() {
        const std::size_t n = len(doc_.animations());
        const unsigned limit = model::LoadOptions{}.max_depth;
        std::vector<unsigned> depth(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            const fb::Animation& a = animation_at(i);
            // Animdef is 1, a top-level Animation 2, its Timeline 3.
            depth[i] = a.parent() < 0 ? 2 : depth[static_cast<std::size_t>(a.parent())] + 1;
            const bool body = a.instance_of() < 0 && (a.timeline() >= 0 || a.interpolator_count() > 0);
            if (depth[i] + (body ? 1 : 0) > limit) {
                return fail("animation " + std::to_string(i) + " is nested deeper than the " +
                            std::to_string(limit) + " levels of elements an XML document may have here");
            }
        }
        return true;
    }

    // The targets in the order lowering resolves references to them.
    std::vector<std::int32_t> uses() const {
        std::vector<std::int32_t> out;
        for (std::size_t i = 0; i < len(doc_.animations()); ++i) {
            if (animation_at(i).target() >= 0) out.push_back(animation_at(i).target());
        }
        for (std::size_t s = 0; s < len(doc_.sensors()); ++s) {
            const fb::Sensor& sensor = *at(doc_.sensors(), s);
            for (std::size_t c = 0; c < len(sensor.conditions()); ++c) {
                const fb::Condition& x = *at(sensor.conditions(), c);
                if (x.target_kind() == fb::RefKind::Target) out.push_back(x.target());
            }
            for (std::size_t a = 0; a < len(sensor.actions()); ++a) {
                const fb::Action& x = *at(sensor.actions(), a);
                if (x.target_kind() == fb::RefKind::Target) out.push_back(x.target());
            }
        }
        return out;
    }

    bool root() {
        out_.start("Animdef");
        if (!text_attribute("Name", doc_.name(), "the document's name") ||
            !text_attribute("Version", doc_.version(), "the document's version") ||
            !text_attribute("Vendor", doc_.vendor(), "the document's vendor")) {
            return false;
        }
        out_.attribute("TicksPerSecond", integer_text(doc_.ticks_per_second()));
        if (doc_.delay() != 0) out_.attribute("Delay", integer_text(doc_.delay()));
        if (!text_attribute("File", doc_.file(), "the document's file")) return false;
        const std::size_t animations = len(doc_.animations());
        if (targets_.objects == 0 && animations == 0 && len(doc_.sensors()) == 0) {
            out_.end_empty();
            return true;
        }
        out_.end_open();
        for (std::size_t t = 0; t < targets_.objects; ++t) {
            if (!target_object(t)) return false;
        }
        for (std::size_t i = 0; i < animations; i += 1 + animation_at(i).descendant_count()) {
            if (!animation(i)) return false;
        }
        for (std::size_t s = 0; s < len(doc_.sensors()); ++s) {
            if (!sensor(s)) return false;
        }
        out_.close();
        return true;
    }

    bool target_object(std::size_t i) {
        const fb::Target& t = *at(doc_.targets(), i);
        const std::string what = "target " + std::to_string(i);
        out_.start("TargetObject");
        if (!text_attribute("Name", t.name(), what + "'s name")) return false;
        if (!targets_.paths[i].empty()) out_.attribute("Path", targets_.paths[i]);
        if (const fb::Vec3* p = t.pivot()) out_.attribute("Pivot", floats({p->x(), p->y(), p->z()}));
        if (t.collision()) out_.attribute("Collision", "1");
        if (const fb::Quat* q = t.rotation()) {
            const std::array<float, 4> xyzw = {q->x(), q->y(), q->z(), q->w()};
            std::string text;
            append_unit(text, xyzw);
            out_.attribute("Rotation", text);
        }
        if (const fb::Vec3* s = t.scale()) out_.attribute("Scale", floats({s->x(), s->y(), s->z()}));
        if (len(t.sub_targets()) == 0) {
            out_.end_empty();
            return true;
        }
        out_.end_open();
        for (std::size_t k = 0; k < t.sub_targets()->size(); ++k) {
            const fb::SubTarget& s = *at(t.sub_targets(), k);
            out_.start("SubTarget");
            if (!text_attribute("Name", s.name(), what + "'s sub-target " + std::to_string(k) + " name"))
                return false;
            out_.attribute("Type", upper(fb::EnumNameSubTargetType(s.type())));
            if (len(s.indices()) != 0) {
                std::string list;
                for (std::size_t j = 0; j < s.indices()->size(); ++j) {
                    if (j > 0) list += ' ';
                    append_integer(list, at(s.indices(), j));
                }
                out_.attribute("Indices", list);
            }
            out_.end_empty();
        }
        out_.close();
        return true;
    }

    bool animation(std::size_t i) {
        const fb::Animation& a = animation_at(i);
        const fb::Animation* parent =
            a.parent() >= 0 ? &animation_at(static_cast<std::size_t>(a.parent())) : nullptr;
        const std::string what = "animation " + std::to_string(i);
        std::string name;
        std::optional<std::string> stored;
        if (!optional_text(a.name(), what + "'s name", stored, why_) || !names_.written_name(i, name, why_)) {
            return false;
        }
        out_.start("Animation");
        if (!name.empty()) out_.attribute("Name", name);

        const std::int32_t inherited_target = parent != nullptr ? parent->target() : -1;
        if (a.target() >= 0 && a.target() != inherited_target) {
            const std::string& ref = targets_.references[static_cast<std::size_t>(a.target())];
            if (ref.empty())
                return fail(what + "'s target is a TargetObject that no Target attribute can name");
            out_.attribute("Target", ref);
        } else if (a.target() < 0 && inherited_target >= 0) {
            return fail(what + " has no target but its parent has one, which a nested animation inherits");
        }
        if (a.instance_of() >= 0) {
            const auto ref = names_.instance_of(i, static_cast<std::size_t>(a.instance_of()));
            if (!ref)
                return fail(what +
                            " is an instance of an animation that no InstanceOf can name (unnamed, or its "
                            "name is shadowed)");
            out_.attribute("InstanceOf", *ref);
        }
        // Each parameter where it differs from what the animation would inherit.
        const auto param = [&](const char* attr, std::uint32_t value, std::uint32_t inherited) {
            if (value != inherited) out_.attribute(attr, integer_text(value));
        };
        const auto boolean = [&](const char* attr, bool value, bool inherited) {
            if (value != inherited) out_.attribute(attr, flag(value));
        };
        param("Loop", a.loop(), parent != nullptr ? parent->loop() : 0);
        boolean("RLoop", a.rloop(), parent != nullptr && parent->rloop());
        param("Delay", a.delay(), parent != nullptr ? parent->delay() : 0);
        boolean("Active", a.active(), parent == nullptr || parent->active());
        param("CurrentTick", a.current_tick(), parent != nullptr ? parent->current_tick() : 0);
        param("AccelTime", a.accel_time(), parent != nullptr ? parent->accel_time() : 0);
        param("DecelTime", a.decel_time(), parent != nullptr ? parent->decel_time() : 0);

        const bool keys = a.instance_of() < 0 && (a.timeline() >= 0 || a.interpolator_count() > 0);
        if (!keys && a.descendant_count() == 0) {
            out_.end_empty();
            return true;
        }
        out_.end_open();
        if (keys) {
            if (!write_timeline(doc_, static_cast<std::size_t>(a.timeline()), out_, why_)) return false;
            for (std::size_t k = 0; k < a.interpolator_count(); ++k) {
                if (!write_interpolator(doc_, a.first_interpolator() + k, out_, decoded_, why_)) return false;
            }
        }
        const std::size_t end = i + 1 + a.descendant_count();
        for (std::size_t c = i + 1; c < end; c += 1 + animation_at(c).descendant_count()) {
            if (!animation(c)) return false;
        }
        out_.close();
        return true;
    }

    // Sensor names are not stored (schema: Sensor.name is deprecated), and
    // only SSR: references need one: a referenced sensor is named after its
    // index ("s3"), which no other sensor's name can equal (the others are
    // unnamed); lowering resolves the reference back to the index and drops
    // the name again.
    static std::string sensor_name(std::size_t s) { return "s" + std::to_string(s); }

    // Which sensors a Condition or Action names (SSR:), by index.
    std::vector<bool> referenced_sensors() const {
        std::vector<bool> out(len(doc_.sensors()), false);
        const auto mark = [&out](fb::RefKind kind, std::int32_t target) {
            if (kind == fb::RefKind::Sensor) out[static_cast<std::size_t>(target)] = true;
        };
        for (std::size_t k = 0; k < len(doc_.sensors()); ++k) {
            const fb::Sensor& x = *at(doc_.sensors(), k);
            for (std::size_t c = 0; c < len(x.conditions()); ++c) {
                mark(at(x.conditions(), c)->target_kind(), at(x.conditions(), c)->target());
            }
            for (std::size_t a = 0; a < len(x.actions()); ++a) {
                mark(at(x.actions(), a)->target_kind(), at(x.actions(), a)->target());
            }
        }
        return out;
    }

    // The Target attribute of a Condition or Action; fails when no text names it.
    bool reference(fb::RefKind kind, std::int32_t index, const std::string& what) {
        std::optional<std::string> text;
        switch (kind) {
            case fb::RefKind::None:
                return true;
            case fb::RefKind::Animation:
                text = names_.reference(static_cast<std::size_t>(index));
                break;
            case fb::RefKind::Sensor:
                text = "SSR:" + sensor_name(static_cast<std::size_t>(index));
                break;
            case fb::RefKind::Target: {
                const std::string& ref = targets_.references[static_cast<std::size_t>(index)];
                if (!ref.empty()) text = ref;
                break;
            }
        }
        if (!text) return fail(what + "'s target cannot be named: it is unnamed, or its name is not unique");
        out_.attribute("Target", *text);
        return true;
    }

    bool sensor(std::size_t s) {
        const fb::Sensor& x = *at(doc_.sensors(), s);
        const std::string what = "sensor " + std::to_string(s);
        out_.start("Sensor");
        if (referenced_sensors_[s]) out_.attribute("Name", sensor_name(s));
        if (!x.active()) out_.attribute("Active", "0");
        if (x.delay() != 0) out_.attribute("Delay", integer_text(x.delay()));
        if (len(x.conditions()) == 0 && len(x.actions()) == 0) {
            out_.end_empty();
            return true;
        }
        out_.end_open();
        for (std::size_t c = 0; c < len(x.conditions()); ++c) {
            if (!condition(*at(x.conditions(), c), what + " condition " + std::to_string(c))) return false;
        }
        for (std::size_t a = 0; a < len(x.actions()); ++a) {
            if (!action(*at(x.actions(), a), what + " action " + std::to_string(a))) return false;
        }
        out_.close();
        return true;
    }

    bool condition(const fb::Condition& c, const std::string& what) {
        const auto event = static_cast<std::size_t>(c.event());
        if (event >= check::events().size())
            return fail(what + " has an event this decompiler does not know");
        out_.start("Condition");
        if (!reference(c.target_kind(), c.target(), what)) return false;
        out_.attribute("Event", check::events()[event].name);
        if (!text_attribute("Value", c.value(), what + "'s value")) return false;
        if (c.invert()) out_.attribute("Invert", "1");
        if (c.idle_only()) out_.attribute("IdleOnly", "1");
        out_.end_empty();
        return true;
    }

    bool action(const fb::Action& a, const std::string& what) {
        const bool user = a.type() == fb::ActionType::User;
        const auto type = static_cast<std::size_t>(a.type());
        if (!user && type >= check::actions().size())
            return fail(what + " has a type this decompiler does not know");
        out_.start("Action");
        if (user) {
            // The host's: Target as written (lowering resolves it again) and the type's name.
            std::optional<std::string> name;
            if (!text_attribute("Target", a.target_text(), what + "'s target") ||
                !optional_text(a.type_name(), what + "'s type name", name, why_)) {
                return false;
            }
            if (!name || name->front() != '$')
                return fail(what + " is a user action whose type does not start with '$'");
            if (a.target_text() == nullptr && a.target_kind() != fb::RefKind::None) {
                return fail(what + " is a user action with a target but no target text");
            }
            out_.attribute("Type", *name);
        } else {
            if (a.type_name() != nullptr || a.target_text() != nullptr) {
                return fail(what + " has a type name or target text, which only user ($) actions keep");
            }
            if (!reference(a.target_kind(), a.target(), what)) return false;
            out_.attribute("Type", check::actions()[type].name);
        }
        if (!text_attribute("Value", a.value(), what + "'s value")) return false;
        if (a.value_delay() != value_delay(a)) return fail(what + "'s delay is not the one its Value gives");
        if (a.delay() != 0) out_.attribute("Delay", integer_text(a.delay()));
        out_.end_empty();
        return true;
    }

    // As lowering reads it: ACTIVATE and CONTINUE take a Value that is a
    // non-negative integer as a delay in ticks; every other action has none.
    static std::uint32_t value_delay(const fb::Action& a) {
        if (a.type() != fb::ActionType::Activate && a.type() != fb::ActionType::Continue) return 0;
        const auto ticks =
            model::parse_integer(trim(a.value() == nullptr ? std::string_view() : a.value()->string_view()));
        return ticks && *ticks >= 0 && *ticks <= check::kMaxTime ? static_cast<std::uint32_t>(*ticks) : 0;
    }

    const fb::Document& doc_;
    Why& why_;
    AnimationNames names_;
    TargetPlan targets_;
    std::vector<bool> referenced_sensors_;
    XmlWriter out_;
    std::size_t decoded_ = 0;
};

}  // namespace

std::optional<Raised> raise_xml(const rt::Program& program, std::string* why) {
    Why reason;
    std::optional<Raised> raised = Raiser(program.document(), reason).run();
    if (!raised && why != nullptr) *why = reason.failed() ? reason.message() : "it cannot be written as XML";
    return raised;
}

}  // namespace hsfanim::raise
