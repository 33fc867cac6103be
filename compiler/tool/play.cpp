// hsfanim play: plays a compiled animation (or an .xml compiled in memory)
// with runtime-min, exactly as a host would, and prints its state per tick.
//
// Output (JSON lines): one object per sampled tick,
//   {"tick": T, "seconds": S, "targets": {PATH: {...}, ...},
//    "animations": {NAME: {...}, ...}, "actions": [...]}
// targets keyed by their resolved path (Program::target_path), in target order.
// Numbers: every float is rounded to 6 decimals, then printed in the
// shortest form that reads back as that double (so -0 and 1e-9 noise print as
// 0, and goldens stay stable across compilers and optimisation levels).
// Playback is simulated from tick 0 with the --events posted at their ticks,
// so sensors and state are what a live viewer would show.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "front_end.h"
#include "input_events.h"
#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/render.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"
#include "hsfanim/rt/ticks.h"
#include "options.h"
#include "report.h"
#include "read_bytes.h"

namespace hsfanim::tool {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* kUsage =
    "Usage: hsfanim play [OPTIONS] FILE.hsfa|FILE.xml|-\n"
    "\n"
    "Plays an animation with runtime-min from tick 0, as a viewer would, and\n"
    "prints one JSON object per line per sampled tick: the state of every\n"
    "target (translation, rotation x y z w, scale, visibility, colours, ...),\n"
    "of every animation, and the actions handed to the host since the last line.\n"
    "Floats are rounded to 6 decimals. An .xml file is checked and compiled in\n"
    "memory first. Without --at or --from/--to, every tick from 0 to one past\n"
    "the end is printed (at most 10000 lines).\n"
    "\n"
    "Options:\n";

constexpr const char* kExit =
    "\n"
    "Exit status: 0 played, 1 not a valid .hsfa file (or the .xml has errors),\n"
    "2 usage error, 3 a file could not be read, 4 internal error.\n";

std::vector<OptionSpec> specs() {
    return {
        {"help", 'h', false, "", "show this help and exit"},
        {"at", 0, true, "T1,T2,...", "print these ticks"},
        {"from", 0, true, "A", "print ticks from A (default 0)"},
        {"to", 0, true, "B", "... to B (default: one past the end)"},
        {"step", 0, true, "S", "... every S ticks (default 1)"},
        {"events", 0, true, "FILE", "post the events of FILE: [{\"tick\": T, \"event\": \"ONLCLICK\", \"target\": PATH}]"},
        {"format", 0, true, "FORMAT", "json (default) or table"},
        {"max-file-size", 0, true, "BYTES", "refuse inputs larger than BYTES (default 268435456)"},
    };
}


double rounded(double v) {
    if (!std::isfinite(v)) return 0;
    const double r = std::round(v * 1e6) / 1e6;
    return r == 0 ? 0.0 : r;  // no -0
}

json num(double v) {
    const double r = rounded(v);
    if (r == std::floor(r) && std::fabs(r) < 1e15) return static_cast<std::int64_t>(r);
    return r;
}

json vec(rt::Vec3 v) { return json::array({num(v.x), num(v.y), num(v.z)}); }

json str(const rt::Program& p, std::uint32_t i) {
    if (i == rt::none) return nullptr;
    return std::string(p.string(i));
}

using Members = std::vector<std::pair<std::string, json>>;

// "a": 1 with ": " and ", " separators, on one line.
void write(std::ostream& out, const json& j);

void write(std::ostream& out, const Members& members) {
    out << '{';
    bool first = true;
    for (const auto& [k, v] : members) {
        if (!first) out << ", ";
        first = false;
        out << json(k).dump() << ": ";
        write(out, v);
    }
    out << '}';
}

void write(std::ostream& out, const json& j) {
    if (j.is_object()) {
        out << '{';
        bool first = true;
        for (const auto& [k, v] : j.items()) {
            if (!first) out << ", ";
            first = false;
            out << json(k).dump() << ": ";
            write(out, v);
        }
        out << '}';
    } else if (j.is_array()) {
        out << '[';
        for (std::size_t i = 0; i < j.size(); ++i) {
            if (i > 0) out << ", ";
            write(out, j[i]);
        }
        out << ']';
    } else {
        out << j.dump(-1, ' ', false, json::error_handler_t::replace);
    }
}



// The scene camera that camera targets (reference 6.11) drive.
json camera_json(const rt::CameraState& c) {
    return json{{"position", vec(c.position)},
                {"target", vec(c.target)},
                {"up", vec(c.up)},
                {"field", json::array({num(c.field[0]), num(c.field[1])})}};
}

// Whether any target is a camera role: only then is the camera printed.
bool has_camera_target(const rt::Program& p) {
    for (std::uint32_t t = 0; t < p.target_count(); ++t) {
        if (p.document().targets()->Get(t)->camera() != fb::CameraRole::None) return true;
    }
    return false;
}

json target_json(const rt::Program& p, const rt::Player& pl, std::uint32_t t) {
    const rt::TargetState& s = pl.target(t);
    json o;
    o["translation"] = vec(s.translation);
    o["rotation"] = json::array({num(s.rotation.x), num(s.rotation.y), num(s.rotation.z), num(s.rotation.w)});
    o["scale"] = vec(s.scale);
    o["visible"] = s.visible;
    if (s.matrix_key) {
        json m = json::array();
        for (float f : s.matrix.m) m.push_back(num(f));
        o["matrix"] = m;
    }
    json colors = json::array();
    for (const rt::ColorState& c : pl.colors(s)) {
        if (!c.set) continue;
        json g = json::array();
        if (const auto* gt = p.document().interpolators()->Get(c.interpolator)->geom_types()) {
            for (flatbuffers::uoffset_t i = 0; i < gt->size(); ++i) g.push_back(gt->Get(i)->str());
        }
        colors.push_back(json{{"component", component_name(c.component)}, {"geom_types", g}, {"rgb", vec(c.rgb)}});
    }
    if (!colors.empty()) o["colors"] = colors;
    if (s.attribute != rt::none) o["attribute"] = str(p, s.attribute);
    if (s.segment != rt::none) o["segment"] = str(p, s.segment);
    if (s.vertex_morph.from != rt::none) {
        o["vertex_morph"] = json{{"from", str(p, s.vertex_morph.from)}, {"to", str(p, s.vertex_morph.to)},
                                 {"weight", num(s.vertex_morph.weight)}};
    }
    if (s.color_morph.from != rt::none) {
        o["color_morph"] = json{{"from", str(p, s.color_morph.from)}, {"to", str(p, s.color_morph.to)},
                                {"weight", num(s.color_morph.weight)}};
    }
    json trails = json::array();
    for (const rt::TrailState& tr : pl.trails(s)) {
        json pts = json::array();
        for (std::uint32_t i = 0; tr.first + i < tr.last; ++i) pts.push_back(vec(pl.trail_point(tr, i)));
        trails.push_back(json{{"first_tick", tr.first}, {"points", pts}});
    }
    if (!trails.empty()) o["trails"] = trails;
    return o;
}

// The tick after which nothing changes by itself: the end of the longest finite animation.
double default_end(const rt::Program& p, const rt::Player& player) {
    (void)player;
    double end = 0;
    const fb::Document& d = p.document();
    for (std::uint32_t i = 0; i < p.animation_count(); ++i) {
        const fb::Animation* a = d.animations()->Get(i);
        double length = 0;
        if (a->timeline() >= 0) {
            const rt::Ticks ticks(*d.timelines()->Get(static_cast<flatbuffers::uoffset_t>(a->timeline())));
            length = ticks.back();
            for (std::uint32_t k = 0; k < a->interpolator_count(); ++k) {
                const fb::Interpolator* ip = d.interpolators()->Get(a->first_interpolator() + k);
                if (ip->keys_per_tick() > 1 && ticks.size() > 1) {
                    const double x = static_cast<double>(ip->key_count() - 1) / ip->keys_per_tick();
                    const double n1 = static_cast<double>(ticks.size() - 1);
                    length = std::max(length, ticks.back() + (x - n1) * (static_cast<double>(ticks.back()) -
                                                                         ticks[ticks.size() - 2]));
                }
            }
        }
        const double cycles = a->loop() == 1 ? 2.0 : a->loop() == 0 ? 1.0 : a->loop();
        end = std::max(end, static_cast<double>(d.delay()) + a->delay() + cycles * (a->rloop() ? 2 : 1) * length);
    }
    return std::min(end + 1, 9999.0);
}

}  // namespace

int run_play(int argc, char** argv) {
    Options o(specs(), argc, argv, 2);
    if (!o.error().empty()) return usage_error("play", o.error());
    if (o.has("help")) {
        std::cout << kUsage << o.help() << kExit;
        return exit_ok;
    }
    if (o.positional().size() != 1) return usage_error("play", "needs exactly one input file");
    const std::string format = o.value("format").value_or("json");
    if (format != "json" && format != "table") return usage_error("play", "unknown format '" + format + "' (json, table)");
    const auto cap = binary_size_cap(o);
    if (!cap) return usage_error("play", "--max-file-size needs a number of bytes");
    const std::size_t max = *cap;
    std::vector<double> at;
    for (const std::string& v : o.values("at")) {
        const auto t = parse_tick(v);
        if (!t) return usage_error("play", "--at needs ticks (numbers >= 0), not '" + v + "'");
        at.push_back(*t);
    }
    std::optional<double> from, to, step;
    for (auto [name, slot] : {std::pair{"from", &from}, std::pair{"to", &to}, std::pair{"step", &step}}) {
        if (auto v = o.value(name)) {
            *slot = parse_tick(*v);
            if (!*slot) return usage_error("play", std::string("--") + name + " needs a tick (a number >= 0)");
        }
    }
    if (step && *step <= 0) return usage_error("play", "--step must be above 0");

    const std::string file = o.positional().front();
    int status = exit_input;
    const auto bytes = program_bytes("play", file, max, status);
    if (!bytes) return status;
    rt::Error error;
    auto program = rt::Program::open(bytes->data(), bytes->size(), &error);
    if (!program) {
        std::cerr << diag::printable(file) << ": " << error.message << " [" << rt::to_string(error.code) << "]\n";
        return exit_input;
    }
    std::vector<InputEventAt> events;
    if (auto e = o.value("events")) {
        if (auto bad = read_events(*e, *program, events)) {
            std::cerr << "hsfanim play: " << *bad << '\n';
            return exit_io;
        }
    }
    auto player = rt::Player::create(*program);
    if (!player) return exit_internal;
    const bool has_camera = has_camera_target(*program);

    std::vector<double> ticks = at;
    if (at.empty() || from || to) {
        const double a = from.value_or(0);
        const double b = to.value_or(default_end(*program, *player));
        const double s = step.value_or(1);
        for (std::size_t i = 0; a + static_cast<double>(i) * s <= b && ticks.size() < 100000; ++i) {
            ticks.push_back(a + static_cast<double>(i) * s);
        }
    }
    std::stable_sort(ticks.begin(), ticks.end());

    const double tps = program->ticks_per_second();
    std::size_t next_event = 0;
    std::ostringstream out;
    for (const double t : ticks) {
        while (next_event < events.size() && events[next_event].tick <= t) {
            const InputEventAt& ev = events[next_event++];
            player->advance_ticks(ev.tick - player->tick());
            player->post(ev.event, ev.target);
        }
        player->advance_ticks(t - player->tick());
        // Targets and animations are written as lists of members, not as
        // json objects: an ordered_json object finds a key in linear time,
        // which made large documents quadratic.
        const json tick = num(t), seconds = num(t / tps);
        Members targets, anims;
        targets.reserve(program->target_count());
        for (std::uint32_t i = 0; i < program->target_count(); ++i) {
            targets.emplace_back(target_path(*program, i), target_json(*program, *player, i));
        }
        anims.reserve(program->animation_count());
        for (std::uint32_t i = 0; i < program->animation_count(); ++i) {
            const rt::AnimationState& a = player->animation(i);
            std::string name(program->animation_name(i));
            if (name.empty()) name = "#" + std::to_string(i);
            json aj{{"running", a.running}, {"finished", a.finished}, {"position", num(a.position)}};
            if (a.seg_switch != rt::none) aj["seg_switch"] = str(*program, a.seg_switch);
            if (a.instance[0] != rt::none) {
                aj["instance"] = json::array({str(*program, a.instance[0]), str(*program, a.instance[1]),
                                              str(*program, a.instance[2])});
            }
            anims.emplace_back(std::move(name), std::move(aj));
        }
        json actions = json::array();
        for (const rt::HostAction& h : player->actions()) {
            json aj{{"type", h.type_name}, {"target", h.target != rt::none ? target_path(*program, h.target) : h.target_text},
                    {"value", h.value}, {"tick", num(h.tick)}};
            actions.push_back(aj);
        }
        player->clear_actions();
        if (format == "json") {
            out << "{\"tick\": ";
            write(out, tick);
            out << ", \"seconds\": ";
            write(out, seconds);
            out << ", \"targets\": ";
            write(out, targets);
            if (has_camera) {
                out << ", \"camera\": ";
                write(out, camera_json(player->camera()));
            }
            out << ", \"animations\": ";
            write(out, anims);
            out << ", \"actions\": ";
            write(out, actions);
            out << "}\n";
        } else {
            out << "tick " << tick.dump() << " (" << seconds.dump() << " s)\n";
            for (const auto& [path, s] : targets) {
                out << "  " << path << "  t=" << s["translation"].dump() << " r=" << s["rotation"].dump()
                    << " s=" << s["scale"].dump() << (s["visible"].get<bool>() ? "" : " hidden") << '\n';
            }
            if (has_camera) {
                const json c = camera_json(player->camera());
                out << "  camera  position=" << c["position"].dump() << " target=" << c["target"].dump()
                    << " up=" << c["up"].dump() << " field=" << c["field"].dump() << '\n';
            }
            for (const auto& [name, a] : anims) {
                out << "  ANIM:" << name << "  position " << a["position"].dump()
                    << (a["running"].get<bool>() ? " running" : "") << (a["finished"].get<bool>() ? " finished" : "")
                    << '\n';
            }
            for (const json& a : actions) {
                out << "  action " << a["type"].get<std::string>() << " " << a["value"].get<std::string>() << '\n';
            }
        }
    }
    std::cout << out.str();
    return exit_ok;
}

}  // namespace hsfanim::tool
