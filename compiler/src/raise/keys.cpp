// Numeric keys are read through rt::KeyReader, the decoder the player uses:
// exact tracks give their stored floats, quantized ones (format 1.1) the
// values they decode to, which XML then holds exactly (it has no quantized
// spelling), so such a track lowers back to an exact one that plays the same.
//
// The attributes lowering fills per kind (compiler/src/lower/keys.cpp,
// lower_interpolator) are written back from the fields; a field set on a kind
// that lowering never sets it on, or set to the value lowering leaves out
// (an axis of 0 0 1, a direction of 0 1 0), cannot be written and is refused.
// Fields with a default of their own: GeomType lowers to "everything" when
// absent, a Trail's Color and Style to "lines = white" and "----"; an empty
// Color or Style (Color="") is stored as no string, so a Trail without one
// is written with the empty attribute.
#include "keys.h"

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/interpolator_traits.h"
#include "hsfanim/rt/keys.h"
#include "hsfanim/rt/ticks.h"
#include "modifiers.h"
#include "numbers.h"
#include "text.h"
#include "vectors.h"

namespace hsfanim::raise {
namespace {

// The document model's kind of a compiled interpolator, matched by element
// name (the schema's kind names are the elements' less "Interpolator").
std::optional<model::InterpKind> model_kind(fb::InterpolatorKind k) {
    const std::string element = std::string(fb::EnumNameInterpolatorKind(k)) + "Interpolator";
    for (auto i = 0U; i <= static_cast<unsigned>(model::InterpKind::instance_create); ++i) {
        const auto kind = static_cast<model::InterpKind>(i);
        if (element == model::element_name(kind)) return kind;
    }
    return std::nullopt;
}

// An axis or direction: a unit vector, as lowering keeps it (numbers.h).
void append_unit_vec3(std::string& out, const fb::Vec3& v) {
    const std::array<float, 3> xyz = {v.x(), v.y(), v.z()};
    append_unit(out, xyz);
}

bool equals(const fb::Vec3& v, float x, float y, float z) {
    return v.x() == x && v.y() == y && v.z() == z;
}

// An item: its own modifier words (if any) before its values, in brackets
// unless it is one bare number or string.
std::string item_text(const std::string& own, const std::string& values, bool bare_ok) {
    if (own.empty() && bare_ok) return values;
    return "[" + own + (own.empty() ? "" : " ") + values + "]";
}

// InstanceCreate keys are stored as three fields; lowering splits the written
// key at the first "$$" and then the next one, needs both segment fields
// non-empty and refuses a third "$$" (lower/keys.cpp, instance_fields). The
// fields joined with "$$" split back the same way when none holds "$$" and
// the first two neither are empty nor end in '$' (which would move the
// first "$$" one place left).
const char* unjoinable(const std::array<std::string_view, 3>& f) {
    for (const std::string_view x : f) {
        if (x.find("$$") != std::string_view::npos) return "a field holds \"$$\"";
    }
    if (f[0].empty() || f[1].empty()) return "a segment field is empty";
    if (f[0].back() == '$' || f[1].back() == '$') return "a segment field ends in '$'";
    return nullptr;
}

class KeyWriter {
public:
    KeyWriter(const fb::Document& doc, std::size_t index, XmlWriter& out, Why& why)
        : doc_(doc),
          ip_(*at(doc.interpolators(), index)),
          out_(out),
          why_(why),
          what_("interpolator " + std::to_string(index)) {}

    /// Quantized tracks written with their decoded values so far.
    [[nodiscard]] std::size_t decoded() const { return decoded_; }

    bool run() {
        const auto kind = model_kind(ip_.kind());
        if (!kind) return why_.fail(what_ + " is of a kind this decompiler does not know");
        kind_ = *kind;
        const check::InterpolatorTraits& traits = check::traits(kind_);
        std::vector<ItemModifiers> items;
        if (!fields() || !read_modifiers(ip_.modifiers(), ip_.tcb(), ip_.spins(), ip_.key_count(),
                                         traits.key_modifiers, what_, items, why_)) {
            return false;
        }
        const ModifierWords words = modifier_words(items);
        std::vector<std::string> keys;
        if (!(traits.strings != 0 ? string_keys(traits, words, keys) : numeric_keys(traits, words, keys)))
            return false;

        out_.start(model::element_name(kind_));
        if (name_) out_.attribute("Name", *name_);
        std::string modifiers = words.shared;
        if (const fb::Vec3* axis = ip_.axis()) {
            modifiers += modifiers.empty() ? "[v " : " [v ";
            append_unit_vec3(modifiers, *axis);
            modifiers += ']';
        }
        if (!modifiers.empty()) out_.attribute("Modifiers", modifiers);
        for (const auto& [name, value] : attributes_) out_.attribute(name, value);
        out_.begin_items();
        for (const std::string& k : keys) out_.item(k);
        out_.end_items();
        return true;
    }

private:
    bool fail(const std::string& what) { return why_.fail(what_ + " " + what); }
    bool is(fb::InterpolatorKind k) const { return ip_.kind() == k; }

    // Every field but the keys: the kind's attributes, refusing fields of other kinds.
    bool fields() {
        const bool morph = is(fb::InterpolatorKind::VertexMorph) || is(fb::InterpolatorKind::ColorMorph);
        if (!morph && ip_.name() != nullptr)
            return fail("has a name, which the compiler keeps on morphs only");
        if (!optional_text(ip_.name(), what_ + "'s name", name_, why_)) return false;
        if (!is(fb::InterpolatorKind::Pos) && ip_.follow_path())
            return fail("follows a path but is not a Pos");
        if (!is(fb::InterpolatorKind::Color) &&
            (ip_.color_component() != fb::ColorComponent::Diffuse || ip_.geom_types() != nullptr)) {
            return fail("has a colour component or geometry types but is not a Color");
        }
        if (!is(fb::InterpolatorKind::Trail) &&
            (ip_.trail_type() != fb::TrailType::Forward || ip_.trail_color() != nullptr ||
             ip_.trail_weight() != 1 || ip_.trail_style() != nullptr)) {
            return fail("has trail settings but is not a Trail");
        }
        if (!is(fb::InterpolatorKind::ColorMorph) && ip_.use_findex())
            return fail("uses findex but is not a ColorMorph");
        if (ip_.axis() != nullptr && equals(*ip_.axis(), 0, 0, 1)) {
            return fail("stores the default axis 0 0 1, which the compiler leaves out");
        }
        if (ip_.direction() != nullptr && equals(*ip_.direction(), 0, 1, 0)) {
            return fail("stores the default direction 0 1 0, which the compiler leaves out");
        }
        switch (ip_.kind()) {
            case fb::InterpolatorKind::Pos:
                if (ip_.follow_path()) attributes_.emplace_back("FollowPath", "1");
                if (const fb::Vec3* d = ip_.direction()) {
                    std::string text;
                    append_unit_vec3(text, *d);
                    attributes_.emplace_back("Direction", text);
                }
                return true;
            case fb::InterpolatorKind::Color:
                return color();
            case fb::InterpolatorKind::Trail:
                return trail();
            case fb::InterpolatorKind::ColorMorph:
                if (ip_.use_findex()) attributes_.emplace_back("UseFIndex", "1");
                return true;
            default:
                return true;
        }
    }

    bool color() {
        if (ip_.color_component() != fb::ColorComponent::Diffuse) {
            attributes_.emplace_back("Type", lower(fb::EnumNameColorComponent(ip_.color_component())));
        }
        const auto* types = ip_.geom_types();
        if (len(types) == 0)
            return fail("has no geometry types, where the compiler stores at least \"everything\"");
        std::string list;
        for (std::size_t i = 0; i < types->size(); ++i) {
            const std::string_view g = at(types, i)->string_view();
            if (g.empty() || g.find_first_of(", \t\n\r") != std::string_view::npos) {
                return fail(
                    "has a geometry type that is empty or holds a comma or blank, which separate them");
            }
            if (const char* bad = unwritable(g, false))
                return fail(std::string("has a geometry type that cannot be written: ") + bad);
            if (i > 0) list += ',';
            list += g;
        }
        if (list != "everything") attributes_.emplace_back("GeomType", list);
        return true;
    }

    bool trail() {
        if (ip_.trail_type() != fb::TrailType::Forward) {
            attributes_.emplace_back("Type", lower(fb::EnumNameTrailType(ip_.trail_type())));
        }
        std::optional<std::string> color, style;
        if (!optional_text(ip_.trail_color(), what_ + "'s trail colour", color, why_) ||
            !optional_text(ip_.trail_style(), what_ + "'s trail style", style, why_)) {
            return false;
        }
        if (color != "lines = white") attributes_.emplace_back("Color", color.value_or(""));
        if (ip_.trail_weight() != 1) attributes_.emplace_back("Weight", integer_text(ip_.trail_weight()));
        if (style != "----") attributes_.emplace_back("Style", style.value_or(""));
        return true;
    }

    // Through the runtime's one key decoder: exact floats as stored, and a
    // quantized track's keys as the values they decode to (what plays).
    bool numeric_keys(const check::InterpolatorTraits& traits, const ModifierWords& words,
                      std::vector<std::string>& keys) {
        const rt::KeyReader reader(ip_);
        if (reader.stride() != traits.numbers) return fail("has keys of a size its kind does not have");
        if (reader.bits() != 0) ++decoded_;
        keys.reserve(ip_.key_count());
        std::array<float, rt::max_key_floats> value{};
        for (std::uint32_t k = 0; k < ip_.key_count(); ++k) {
            reader.read(k, value.data());
            std::string v;
            if (ip_.kind() == fb::InterpolatorKind::QuatRot) {
                append_unit(v, std::span<const float>(value.data(), traits.numbers));
            } else {
                for (std::size_t j = 0; j < traits.numbers; ++j) {
                    if (j > 0) v += ' ';
                    append_float(v, value[j]);
                }
            }
            keys.push_back(item_text(words.own[k], v, traits.numbers == 1));
        }
        return true;
    }

    bool string_keys(const check::InterpolatorTraits& traits, const ModifierWords& words,
                     std::vector<std::string>& keys) {
        const auto* indices = ip_.strings();
        keys.reserve(ip_.key_count());
        for (std::size_t k = 0; k < ip_.key_count(); ++k) {
            std::array<std::string_view, 3> fields{};
            std::string text;
            for (std::size_t j = 0; j < traits.strings; ++j) {
                const std::uint32_t s = at(indices, k * traits.strings + j);
                fields[j] = doc_.strings()->Get(s)->string_view();
                if (j > 0) text += "$$";
                text += fields[j];
            }
            if (traits.strings == 3) {
                if (const char* bad = unjoinable(fields))
                    return fail("key " + std::to_string(k) + ": " + bad);
            }
            if (const char* bad = unwritable(text, true)) {
                return fail("key " + std::to_string(k) + " cannot be written: " + bad);
            }
            std::string quoted = "\"";
            append_escaped(quoted, text);
            quoted += '"';
            keys.push_back(item_text(words.own[k], quoted, true));
        }
        return true;
    }

    const fb::Document& doc_;
    const fb::Interpolator& ip_;
    XmlWriter& out_;
    Why& why_;
    std::string what_;
    model::InterpKind kind_ = model::InterpKind::pos;
    std::optional<std::string> name_;
    std::vector<std::pair<std::string, std::string>> attributes_;
    std::size_t decoded_ = 0;
};

}  // namespace

bool write_timeline(const fb::Document& doc, std::size_t index, XmlWriter& out, Why& why) {
    const fb::Timeline& t = *at(doc.timelines(), index);
    const rt::Ticks ticks(t);
    const std::size_t n = ticks.size();
    std::vector<ItemModifiers> items;
    if (!read_modifiers(t.modifiers(), t.tcb(), nullptr, n, check::kTimelineModifiers,
                        "timeline " + std::to_string(index), items, why)) {
        return false;
    }
    const ModifierWords words = modifier_words(items);
    out.start("Timeline");
    if (!words.shared.empty()) out.attribute("Modifiers", words.shared);
    out.begin_items();
    for (std::size_t i = 0; i < n; ++i) {
        out.item(item_text(words.own[i], integer_text(ticks[i]), true));
    }
    out.end_items();
    return true;
}

bool write_interpolator(const fb::Document& doc, std::size_t index, XmlWriter& out, std::size_t& decoded,
                        Why& why) {
    KeyWriter writer(doc, index, out, why);
    const bool ok = writer.run();
    decoded += writer.decoded();
    return ok;
}

}  // namespace hsfanim::raise
