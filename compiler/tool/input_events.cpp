#include "input_events.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "hsfanim/fb/hsfanim_generated.h"

namespace hsfanim::tool {

std::string target_path(const rt::Program& p, std::uint32_t target) {
    std::array<char, 1024> buf{};
    p.target_path(target, buf.data(), buf.size());
    return buf.data();
}

std::optional<std::uint32_t> find_target(const rt::Program& p, const std::string& name) {
    for (std::uint32_t t = 0; t < p.target_count(); ++t) {
        const fb::Target* ft = p.document().targets()->Get(t);
        if (target_path(p, t) == name || (ft->name() != nullptr && "TOB:" + ft->name()->str() == name)) return t;
    }
    return std::nullopt;
}

std::vector<std::string> target_names(const rt::Program& p) {
    std::vector<std::string> out;
    for (std::uint32_t t = 0; t < p.target_count(); ++t) {
        out.push_back(target_path(p, t));
        const fb::Target* ft = p.document().targets()->Get(t);
        if (ft->name() != nullptr) out.push_back("TOB:" + ft->name()->str());
    }
    return out;
}

std::optional<std::string> read_events(const std::string& file, const rt::Program& p,
                                       std::vector<InputEventAt>& out) {
    using json = nlohmann::json;
    std::ifstream in(file);
    if (!in) return "cannot read '" + file + "': " + std::strerror(errno);
    const json j = json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_array()) return "'" + file + "' is not a JSON list of events";
    for (const json& e : j) {
        if (!e.is_object() || !e.contains("tick") || !e["tick"].is_number() || e["tick"].get<double>() < 0 ||
            !e.contains("event") || !e["event"].is_string() || !e.contains("target") || !e["target"].is_string()) {
            return "'" + file + "': each event needs \"tick\" (>= 0), \"event\" and \"target\"";
        }
        InputEventAt ev;
        ev.tick = e["tick"].get<double>();
        ev.name = e["event"].get<std::string>();
        if (ev.name == "ONLCLICK" || ev.name == "ONCLICK") {
            ev.event = rt::InputEvent::click;
        } else if (ev.name == "ONMOUSEENTER") {
            ev.event = rt::InputEvent::mouse_enter;
        } else if (ev.name == "ONMOUSELEAVE") {
            ev.event = rt::InputEvent::mouse_leave;
        } else {
            return "'" + file + "': unknown event '" + ev.name + "' (ONLCLICK, ONMOUSEENTER, ONMOUSELEAVE)";
        }
        ev.target_name = e["target"].get<std::string>();
        const auto t = find_target(p, ev.target_name);
        if (!t) return "'" + file + "': no target '" + ev.target_name + "'";
        ev.target = *t;
        out.push_back(std::move(ev));
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const InputEventAt& a, const InputEventAt& b) { return a.tick < b.tick; });
    return std::nullopt;
}

const char* component_name(std::uint8_t component) {
    switch (static_cast<fb::ColorComponent>(component)) {
        case fb::ColorComponent::Diffuse: return "diffuse";
        case fb::ColorComponent::Specular: return "specular";
        case fb::ColorComponent::Transmission: return "transmission";
        case fb::ColorComponent::All: return "all";
    }
    return "?";
}

}  // namespace hsfanim::tool
