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
    // Appended piece by piece: no temporary strings.
    const char* name = element(t.channel);
    out.append(indent).append("<").append(name).append(" Name=\"").append(name).append("\"");
    if (t.default_kind) out.append(" Modifiers=\"").append(modifier(*t.default_kind)).append("\"");
    out += ">";
    const int components = t.channel == Channel::rotation ? 4 : 3;
    for (std::size_t j = 0; j < t.keys.size(); ++j) {
        if (j > 0) out += doc.separator;
        out += "[";
        if (t.keys[j].kind) out.append(modifier(*t.keys[j].kind)).append(" ");
        for (int i = 0; i < components; ++i) {
            if (i > 0) out += " ";
            number(out, t.keys[j].v[i]);
        }
        out += "]";
    }
    out.append("</").append(name).append(">\n");
}

inline void write_animation(std::string& out, const Document& doc, const Animation& a, const std::string& indent) {
    out.append(indent).append("<Animation Name=\"").append(a.name).append("\" Target=\"");
    if (a.through_target_object) {
        out.append("TOB:o").append(std::to_string(a.target));
    } else {
        out += doc.targets[a.target];
    }
    out.append("\">\n").append(indent).append("  <Timeline>");
    for (std::size_t i = 0; i < a.timeline.size(); ++i) {
        if (i > 0) out += doc.separator;
        number(out, a.timeline[i]);
    }
    out += "</Timeline>\n";
    const std::string inner = indent + "  ";
    for (const Track& t : a.tracks) write_track(out, doc, t, inner);
    for (const Animation& child : a.children) write_animation(out, doc, child, inner);
    out.append(indent).append("</Animation>\n");
}

inline void write_target_objects(std::string& out, const Document& doc, const Animation& a) {
    if (a.through_target_object)
        out += "  <TargetObject Name=\"o" + std::to_string(a.target) + "\" Path=\"" + doc.targets[a.target] + "\"/>\n";
    for (const Animation& child : a.children) write_target_objects(out, doc, child);
}

inline std::string write_xml(const Document& doc) {
    std::string out;
    out.reserve(4096);  // about the most a document takes (roundtrip_generate.h)
    out.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef TicksPerSecond=\"")
        .append(std::to_string(doc.ticks_per_second))
        .append("\">\n");
    for (const Animation& a : doc.animations) write_target_objects(out, doc, a);
    for (const Animation& a : doc.animations) write_animation(out, doc, a, "  ");
    out += "</Animdef>\n";
    return out;
}

}  // namespace hsfanim::fuzz::roundtrip
