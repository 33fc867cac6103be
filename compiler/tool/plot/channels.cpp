#include "plot/channels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/player.h"
#include "input_events.h"

namespace hsfanim::tool::plot {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double pi = 3.14159265358979323846;

// The channel kinds, in panel order.
enum class Group : std::uint8_t {
    position, rotation, scale, matrix, colour, seg_switch, att_switch, seg_move, vertex_morph, color_morph, trail,
    instance,
};

struct GroupInfo {
    const char* name;
    const char* unit;
};

GroupInfo info(Group g) {
    switch (g) {
        case Group::position: return {"position", ""};
        case Group::rotation: return {"rotation", "Euler angles y-x-z, degrees"};
        case Group::scale: return {"scale", ""};
        case Group::matrix: return {"matrix", "translation"};
        case Group::colour: return {"colour", ""};
        case Group::seg_switch: return {"segment switch", "segment shown"};
        case Group::att_switch: return {"attribute switch", "style applied"};
        case Group::seg_move: return {"segment move", "where it lives"};
        case Group::vertex_morph: return {"vertex morph", "blend weight"};
        case Group::color_morph: return {"colour morph", "blend weight"};
        case Group::trail: return {"trail", "points shown"};
        case Group::instance: return {"instance creation", "current key"};
    }
    return {"?", ""};
}

Group group_of(fb::InterpolatorKind k) {
    switch (k) {
        case fb::InterpolatorKind::Pos: return Group::position;
        case fb::InterpolatorKind::QuatRot:
        case fb::InterpolatorKind::AxisRot: return Group::rotation;
        case fb::InterpolatorKind::Scale: return Group::scale;
        case fb::InterpolatorKind::Color: return Group::colour;
        case fb::InterpolatorKind::SegSwitch: return Group::seg_switch;
        case fb::InterpolatorKind::AttSwitch: return Group::att_switch;
        case fb::InterpolatorKind::VertexMorph: return Group::vertex_morph;
        case fb::InterpolatorKind::ColorMorph: return Group::color_morph;
        case fb::InterpolatorKind::Trail: return Group::trail;
        case fb::InterpolatorKind::Matrix: return Group::matrix;
        case fb::InterpolatorKind::SegMove: return Group::seg_move;
        case fb::InterpolatorKind::InstanceCreate: return Group::instance;
    }
    return Group::position;
}

// Kinds whose state lives on the animation, not the target: they are plotted
// even for an animation without a target.
bool on_animation(Group g) { return g == Group::seg_switch || g == Group::instance; }

struct Channel {
    std::uint32_t animation = 0;
    std::uint32_t interpolator = 0;
};

// The channels of one panel.
struct Bucket {
    std::uint64_t order = 0;  // targets first, in Document order, then animations without one
    Group group = Group::position;
    std::int64_t target = -1;
    std::vector<Channel> channels;
    std::vector<std::uint32_t> animations;  // distinct, in order
};

std::string animation_label(const rt::Program& p, std::uint32_t a) {
    const std::string_view n = p.animation_name(a);
    return n.empty() ? "#" + std::to_string(a) : std::string(n);
}

std::vector<Bucket> buckets(const rt::Program& p, const Selection& sel) {
    std::map<std::pair<std::uint64_t, Group>, Bucket> by_key;
    const fb::Document& d = p.document();
    for (std::uint32_t a = 0; a < p.animation_count(); ++a) {
        if (a >= sel.animations.size() || !sel.animations[a]) continue;
        const fb::Animation* fa = d.animations()->Get(a);
        for (std::uint32_t k = 0; k < fa->interpolator_count(); ++k) {
            const std::uint32_t ip = fa->first_interpolator() + k;
            const Group g = group_of(d.interpolators()->Get(ip)->kind());
            if (fa->target() < 0 && !on_animation(g)) continue;  // nothing to apply it to
            if (sel.target && static_cast<std::int64_t>(*sel.target) != fa->target()) continue;
            const std::uint64_t order = fa->target() >= 0 ? static_cast<std::uint64_t>(fa->target())
                                                          : std::uint64_t{p.target_count()} + a;
            Bucket& b = by_key[{order, g}];
            b.order = order;
            b.group = g;
            b.target = fa->target();
            b.channels.push_back({a, ip});
            if (std::find(b.animations.begin(), b.animations.end(), a) == b.animations.end()) b.animations.push_back(a);
        }
    }
    std::vector<Bucket> out;
    for (auto& [key, b] : by_key) out.push_back(std::move(b));
    return out;
}

void sort_unique(std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end(), [](double x, double y) { return std::fabs(x - y) < 1e-7; }), v.end());
}

std::vector<double> key_ticks(const rt::Program& p, const Trace& trace, const Bucket& b) {
    std::vector<double> out;
    for (const Channel& c : b.channels) {
        std::vector<double> positions = key_positions(p, c.animation, c.interpolator);
        sort_unique(positions);
        for (const double k : positions) {
            for (const double g : ticks_at_position(p, trace, c.animation, k)) out.push_back(g);
        }
    }
    sort_unique(out);
    return out;
}

// The first driver that plays more than one pass.
std::vector<Span> cycles(const rt::Program& p, const Trace& trace, const Bucket& b, std::uint32_t& which) {
    for (const std::uint32_t a : b.animations) {
        auto ps = passes(p, trace, a);
        if (!ps.empty()) {
            which = a;
            return ps;
        }
    }
    return {};
}

using Extract = rt::Vec3 (*)(const Sample&, std::uint32_t target);

void xyz_series(Panel& panel, const Trace& trace, std::uint32_t target, Extract f, const std::array<const char*, 3>& names) {
    static constexpr std::array<const char*, 3> strokes = {"#d62728", "#2ca02c", "#1f77b4"};
    for (std::size_t c = 0; c < 3; ++c) panel.series.push_back(Series{names[c], strokes[c], {}, {}, {}});
    for (const Sample& s : trace.samples) {
        const rt::Vec3 v = f(s, target);
        panel.series[0].values.push_back(v.x);
        panel.series[1].values.push_back(v.y);
        panel.series[2].values.push_back(v.z);
    }
}

// A step series over named levels, the levels in order of first appearance.
void step_series(Panel& panel, std::string name, const std::vector<std::string>& values) {
    Series s{std::move(name), "#444444", {}, {}, {}};
    for (const std::string& v : values) {
        auto it = std::find(panel.levels.begin(), panel.levels.end(), v);
        if (it == panel.levels.end()) it = panel.levels.insert(panel.levels.end(), v);
        s.values.push_back(static_cast<double>(it - panel.levels.begin()));
    }
    panel.series.push_back(std::move(s));
}

std::string text_or(const rt::Program& p, std::uint32_t i, const char* absent) {
    return i == rt::none ? std::string(absent) : std::string(p.string(i));
}

void morph_series(Panel& panel, const rt::Program& p, const Trace& trace, std::uint32_t target, bool vertex) {
    Series s{"weight", "#9467bd", {}, {}, {}};
    std::uint32_t from = rt::none, to = rt::none;
    for (const Sample& smp : trace.samples) {
        const rt::MorphState& m = vertex ? smp.targets[target].vertex_morph : smp.targets[target].color_morph;
        s.values.push_back(m.from == rt::none ? nan : m.weight);
        if (m.from != rt::none && (m.from != from || m.to != to)) {
            panel.notes.push_back({smp.tick, std::string(p.string(m.from)) + " \u2192 " + std::string(p.string(m.to))});
        }
        from = m.from;
        to = m.to;
    }
    panel.series.push_back(std::move(s));
}


void colour_series(Panel& panel, const rt::Program& p, const Trace& trace, const Bucket& b) {
    if (trace.samples.empty()) return;
    const auto t = static_cast<std::size_t>(b.target);
    const auto& first = trace.samples.front().colors[t];
    for (std::size_t k = 0; k < first.size(); ++k) {
        const std::uint32_t ip = first[k].interpolator;
        if (std::none_of(b.channels.begin(), b.channels.end(), [&](const Channel& c) { return c.interpolator == ip; })) {
            continue;
        }
        std::string name = component_name(first[k].component);
        if (const auto* gt = p.document().interpolators()->Get(ip)->geom_types()) {
            std::string types;
            for (flatbuffers::uoffset_t i = 0; i < gt->size(); ++i) types += (i > 0 ? " " : "") + gt->Get(i)->str();
            if (!types.empty()) name += " (" + types + ")";
        }
        Series s{std::move(name), "", {}, {}, {}};
        for (const Sample& smp : trace.samples) {
            const rt::ColorState& c = smp.colors[t][k];
            s.colors.push_back({c.rgb.x, c.rgb.y, c.rgb.z});
            s.set.push_back(c.set);
        }
        panel.series.push_back(std::move(s));
    }
}

void fill(Panel& panel, const rt::Program& p, const Trace& trace, const Bucket& b) {
    const auto t = static_cast<std::uint32_t>(std::max<std::int64_t>(b.target, 0));
    std::vector<std::string> strings;
    switch (b.group) {
        case Group::position:
            xyz_series(panel, trace, t, [](const Sample& s, std::uint32_t i) { return s.targets[i].translation; },
                       {"x", "y", "z"});
            break;
        case Group::scale:
            xyz_series(panel, trace, t, [](const Sample& s, std::uint32_t i) { return s.targets[i].scale; },
                       {"x", "y", "z"});
            break;
        case Group::matrix:
            xyz_series(panel, trace, t,
                       [](const Sample& s, std::uint32_t i) {
                           const float* m = s.targets[i].matrix.m;
                           return rt::Vec3{m[12], m[13], m[14]};
                       },
                       {"x", "y", "z"});
            break;
        case Group::rotation:
            xyz_series(panel, trace, t, [](const Sample& s, std::uint32_t i) { return euler_degrees(s.targets[i].rotation); },
                       {"x (pitch)", "y (yaw)", "z (roll)"});
            unwrap_degrees(panel.series[1].values);
            unwrap_degrees(panel.series[2].values);
            break;
        case Group::colour:
            panel.kind = PanelKind::bands;
            colour_series(panel, p, trace, b);
            break;
        case Group::seg_switch:
        case Group::instance:
            panel.kind = PanelKind::steps;
            for (const std::uint32_t a : b.animations) {
                strings.clear();
                for (const Sample& s : trace.samples) {
                    const rt::AnimationState& st = s.animations[a];
                    if (b.group == Group::seg_switch) {
                        strings.push_back(text_or(p, st.seg_switch, "(none yet)"));
                    } else {
                        strings.push_back(st.instance[0] == rt::none
                                              ? std::string("(none yet)")
                                              : text_or(p, st.instance[0], "") + ", " + text_or(p, st.instance[1], "") +
                                                    ", " + text_or(p, st.instance[2], ""));
                    }
                }
                step_series(panel, animation_label(p, a), strings);
            }
            break;
        case Group::att_switch:
        case Group::seg_move:
            panel.kind = PanelKind::steps;
            for (const Sample& s : trace.samples) {
                strings.push_back(b.group == Group::att_switch ? text_or(p, s.targets[t].attribute, "(untouched)")
                                                               : text_or(p, s.targets[t].segment, "(in place)"));
            }
            step_series(panel, info(b.group).name, strings);
            break;
        case Group::vertex_morph:
        case Group::color_morph:
            morph_series(panel, p, trace, t, b.group == Group::vertex_morph);
            break;
        case Group::trail:
            panel.series.push_back(Series{"points", "#8c564b", {}, {}, {}});
            for (const Sample& s : trace.samples) panel.series.back().values.push_back(s.trail_points[t]);
            break;
    }
}

}  // namespace

rt::Vec3 euler_degrees(const rt::Quat& q) {
    const double x = q.x, y = q.y, z = q.z, w = q.w;
    const double m11 = 1 - 2 * (y * y + z * z), m13 = 2 * (x * z + w * y);
    const double m21 = 2 * (x * y + w * z), m22 = 1 - 2 * (x * x + z * z), m23 = 2 * (y * z - w * x);
    const double m31 = 2 * (x * z - w * y), m33 = 1 - 2 * (x * x + y * y);
    const double deg = 180 / pi;
    const double pitch = std::asin(std::clamp(-m23, -1.0, 1.0));
    double yaw = 0, roll = 0;
    if (std::fabs(m23) < 0.9999999) {
        yaw = std::atan2(m13, m33);
        roll = std::atan2(m21, m22);
    } else {
        yaw = std::atan2(-m31, m11);
    }
    return {static_cast<float>(pitch * deg), static_cast<float>(yaw * deg), static_cast<float>(roll * deg)};
}

void unwrap_degrees(std::vector<double>& values) {
    double offset = 0, previous = nan;
    for (double& v : values) {
        if (std::isnan(v)) continue;
        if (!std::isnan(previous)) offset -= 360 * std::round((v + offset - previous) / 360);
        v += offset;
        previous = v;
    }
}

std::vector<double> exact_ticks(const rt::Program& program, const Trace& trace, const Selection& selection) {
    std::vector<double> out;
    for (const Bucket& b : buckets(program, selection)) {
        for (const double k : key_ticks(program, trace, b)) out.push_back(k);
        std::uint32_t which = 0;
        for (const Span& s : cycles(program, trace, b, which)) {
            out.push_back(s.from);
            out.push_back(s.to);
        }
    }
    for (const Start& s : starts(program, trace)) out.push_back(s.tick);
    for (const HostActionAt& a : trace.actions) out.push_back(a.tick);
    sort_unique(out);
    return out;
}

std::vector<Panel> build_panels(const rt::Program& program, const Trace& trace, const Selection& selection,
                                double from, double to) {
    std::vector<Panel> out;
    for (const Bucket& b : buckets(program, selection)) {
        Panel panel;
        panel.target = b.target >= 0 ? target_path(program, static_cast<std::uint32_t>(b.target))
                                     : "ANIM:" + animation_label(program, b.animations.front());
        panel.channel = info(b.group).name;
        panel.unit = info(b.group).unit;
        for (const std::uint32_t a : b.animations) {
            panel.animations += (panel.animations.empty() ? "" : ", ") + animation_label(program, a);
        }
        fill(panel, program, trace, b);
        if (panel.series.empty()) continue;
        for (const double k : key_ticks(program, trace, b)) {
            if (k >= from - 1e-9 && k <= to + 1e-9) panel.keys.push_back(k);
        }
        std::uint32_t which = 0;
        const std::vector<Span> ps = cycles(program, trace, b, which);
        for (std::size_t k = 0; k < ps.size(); ++k) {
            if (k % 2 == 1) panel.shaded.push_back(ps[k]);
            if (k > 0) panel.boundaries.push_back(ps[k].from);
        }
        if (!ps.empty()) {
            const bool pingpong = program.document().animations()->Get(which)->rloop();
            panel.shading = pingpong ? "backward passes" : "alternate cycles";
            panel.cycling = animation_label(program, which);
        }
        out.push_back(std::move(panel));
    }
    return out;
}

std::vector<Annotation> build_annotations(const rt::Program& program, const Trace& trace, const Selection& selection,
                                          std::span<const InputEventAt> events) {
    std::vector<Annotation> out;
    if (trace.samples.empty()) return out;
    const double from = trace.samples.front().tick, to = trace.samples.back().tick;
    for (const InputEventAt& e : events) out.push_back({e.tick, AnnotationKind::event, e.name + " " + e.target_name});
    for (const Start& s : starts(program, trace)) {
        if (s.animation < selection.animations.size() && selection.animations[s.animation]) {
            out.push_back({s.tick, AnnotationKind::start, "start " + animation_label(program, s.animation)});
        }
    }
    for (const HostActionAt& a : trace.actions) out.push_back({a.tick, AnnotationKind::action, a.text});
    std::erase_if(out, [&](const Annotation& a) { return a.tick < from - 1e-9 || a.tick > to + 1e-9; });
    std::stable_sort(out.begin(), out.end(), [](const Annotation& a, const Annotation& b) { return a.tick < b.tick; });
    return out;
}

}  // namespace hsfanim::tool::plot
