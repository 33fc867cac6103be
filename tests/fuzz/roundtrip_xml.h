// fuzz_roundtrip's writer: a Document (roundtrip_model.h) as HSF animation
// XML, the way a person would write it: a TargetObject for every target an
// animation names by TOB:, nested animations inside their parents, key
// modifiers as the first token of a key and interpolator defaults in
// Modifiers.
#pragma once

#include <charconv>
#include <string>

#include "roundtrip_model.h"

namespace hsfanim::fuzz::roundtrip {

inline const char* modifier(Kind k) {
    switch (k) {
        case Kind::linear: return "l";
        case Kind::discrete: return "d";
        case Kind::tcb: return "t";
        case Kind::spline: return "b";
    }
    return "l";
}

inline const char* element(Channel c) {
    switch (c) {
        case Channel::position: return "PosInterpolator";
        case Channel::scale: return "ScaleInterpolator";
        case Channel::rotation: return "QuatRotInterpolator";
    }
    return "PosInterpolator";
}

inline void number(std::string& out, double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(v));
    out.append(buf, r.ptr);
}

inline void write_track(std::string& out, const Document& doc, const Track& t, const std::string& indent) {
    const char* name = element(t.channel);
    out += indent + "<" + name + " Name=\"" + name + "\"";
    if (t.default_kind) out += std::string(" Modifiers=\"") + modifier(*t.default_kind) + "\"";
    out += ">";
    const int components = t.channel == Channel::rotation ? 4 : 3;
    for (std::size_t j = 0; j < t.keys.size(); ++j) {
        if (j > 0) out += doc.separator;
        out += "[";
        if (t.keys[j].kind) out += std::string(modifier(*t.keys[j].kind)) + " ";
        for (int i = 0; i < components; ++i) {
            if (i > 0) out += " ";
            number(out, t.keys[j].v[i]);
        }
        out += "]";
    }
    out += std::string("</") + name + ">\n";
}

inline void write_animation(std::string& out, const Document& doc, const Animation& a, const std::string& indent) {
    out += indent + "<Animation Name=\"" + a.name + "\" Target=\"";
    out += a.through_target_object ? "TOB:o" + std::to_string(a.target) : doc.targets[a.target];
    out += "\">\n" + indent + "  <Timeline>";
    for (std::size_t i = 0; i < a.timeline.size(); ++i) {
        if (i > 0) out += doc.separator;
        number(out, a.timeline[i]);
    }
    out += "</Timeline>\n";
    for (const Track& t : a.tracks) write_track(out, doc, t, indent + "  ");
    for (const Animation& child : a.children) write_animation(out, doc, child, indent + "  ");
    out += indent + "</Animation>\n";
}

inline void write_target_objects(std::string& out, const Document& doc, const Animation& a) {
    if (a.through_target_object)
        out += "  <TargetObject Name=\"o" + std::to_string(a.target) + "\" Path=\"" + doc.targets[a.target] + "\"/>\n";
    for (const Animation& child : a.children) write_target_objects(out, doc, child);
}

inline std::string write_xml(const Document& doc) {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef TicksPerSecond=\"" +
                      std::to_string(doc.ticks_per_second) + "\">\n";
    for (const Animation& a : doc.animations) write_target_objects(out, doc, a);
    for (const Animation& a : doc.animations) write_animation(out, doc, a, "  ");
    out += "</Animdef>\n";
    return out;
}

}  // namespace hsfanim::fuzz::roundtrip
