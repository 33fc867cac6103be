#include "options.h"

#include <charconv>
#include <cmath>

namespace hsfanim::tool {

Options::Options(std::vector<OptionSpec> specs, int argc, char** argv, int first) : specs_(std::move(specs)) {
    const auto find_long = [&](std::string_view n) -> const OptionSpec* {
        for (const OptionSpec& s : specs_) {
            if (s.name == n) return &s;
        }
        return nullptr;
    };
    const auto find_short = [&](char c) -> const OptionSpec* {
        for (const OptionSpec& s : specs_) {
            if (s.short_name == c) return &s;
        }
        return nullptr;
    };
    bool only_positional = false;
    for (int i = first; i < argc && error_.empty(); ++i) {
        const std::string_view a = argv[i];
        if (only_positional || a == "-" || a.size() < 2 || a[0] != '-') {
            positional_.emplace_back(a);
            continue;
        }
        if (a == "--") {
            only_positional = true;
            continue;
        }
        const OptionSpec* spec = nullptr;
        std::optional<std::string> inline_value;
        if (a[1] == '-') {
            std::string_view name = a.substr(2);
            if (const auto eq = name.find('='); eq != std::string_view::npos) {
                inline_value = std::string(name.substr(eq + 1));
                name = name.substr(0, eq);
            }
            spec = find_long(name);
            if (spec == nullptr) {
                error_ = "unknown option '--" + std::string(name) + "'";
                break;
            }
        } else {
            spec = find_short(a[1]);
            // -Werror style: a short option whose name is a whole word.
            if (spec == nullptr || (!spec->takes_value && a.size() > 2)) spec = find_long(a.substr(1));
            if (spec == nullptr) {
                error_ = "unknown option '" + std::string(a) + "'";
                break;
            }
            if (spec->takes_value && spec->short_name == a[1] && a.size() > 2) inline_value = std::string(a.substr(2));
        }
        if (!spec->takes_value) {
            if (inline_value) {
                error_ = "option '--" + std::string(spec->name) + "' takes no value";
                break;
            }
            given_.emplace_back(spec->name, "");
            continue;
        }
        if (!inline_value) {
            if (i + 1 >= argc) {
                error_ = "option '--" + std::string(spec->name) + "' needs a value";
                break;
            }
            inline_value = argv[++i];
        }
        given_.emplace_back(spec->name, *inline_value);
    }
}

bool Options::has(std::string_view name) const {
    for (const auto& [n, v] : given_) {
        if (n == name) return true;
    }
    return false;
}

std::optional<std::string> Options::value(std::string_view name) const {
    std::optional<std::string> out;
    for (const auto& [n, v] : given_) {
        if (n == name) out = v;
    }
    return out;
}

std::vector<std::string> Options::values(std::string_view name) const {
    std::vector<std::string> out;
    for (const auto& [n, v] : given_) {
        if (n != name) continue;
        std::string_view rest = v;
        while (!rest.empty()) {
            const auto comma = rest.find(',');
            if (comma != 0) out.emplace_back(rest.substr(0, comma));
            if (comma == std::string_view::npos) break;
            rest.remove_prefix(comma + 1);
        }
    }
    return out;
}

std::string Options::help() const {
    std::vector<std::pair<std::string, std::string_view>> rows;
    std::size_t width = 0;
    for (const OptionSpec& s : specs_) {
        std::string left = "  ";
        left += s.short_name != 0 ? std::string("-") + s.short_name + ", " : "    ";
        left += "--";
        left += s.name;
        if (s.takes_value) {
            left += ' ';
            left += s.value_name.empty() ? "VALUE" : s.value_name;
        }
        width = std::max(width, left.size());
        rows.emplace_back(std::move(left), s.help);
    }
    std::string out;
    for (const auto& [left, help] : rows) {
        out += left;
        out.append(width + 2 - left.size(), ' ');
        out += help;
        out += '\n';
    }
    return out;
}

std::optional<unsigned long> parse_count(std::string_view text) {
    unsigned long v = 0;
    const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || p != text.data() + text.size() || text.empty()) return std::nullopt;
    return v;
}

std::optional<double> parse_tick(std::string_view text) {
    double v = 0;
    const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v) || v < 0 || v > 2147483647.0) {
        return std::nullopt;
    }
    return v;
}

}  // namespace hsfanim::tool
