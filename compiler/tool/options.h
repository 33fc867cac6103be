// Command-line options of a subcommand: a declared table in, values out.
//
// Accepts `--name=value`, `--name value`, `-x value`, `-xvalue`, repeated
// options, and `--` to end options. Unknown options and missing values are
// usage errors (exit 2), reported with the subcommand's name.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hsfanim::tool {

struct OptionSpec {
    std::string_view name;      // long name without dashes: "max-issues"
    char short_name = 0;        // 'j', or 0
    bool takes_value = false;
    std::string_view value_name;  // for --help: "N"
    std::string_view help;
};

class Options {
public:
    /// Parses argv[first..argc). On a usage error, error() is non-empty.
    Options(std::vector<OptionSpec> specs, int argc, char** argv, int first);

    [[nodiscard]] bool has(std::string_view name) const;
    /// The last value given for `name`.
    [[nodiscard]] std::optional<std::string> value(std::string_view name) const;
    /// Every value given for `name`, in order; comma-separated lists are split.
    [[nodiscard]] std::vector<std::string> values(std::string_view name) const;
    [[nodiscard]] const std::vector<std::string>& positional() const { return positional_; }
    [[nodiscard]] const std::string& error() const { return error_; }

    /// The options part of --help, one line per option, aligned.
    [[nodiscard]] std::string help() const;

private:
    std::vector<OptionSpec> specs_;
    std::vector<std::pair<std::string, std::string>> given_;  // name, value ("" for flags)
    std::vector<std::string> positional_;
    std::string error_;
};

/// Parses a non-negative integer option value; nullopt when malformed.
[[nodiscard]] std::optional<unsigned long> parse_count(std::string_view text);

/// Parses a tick option value: a finite number from 0 to 2^31 - 1
/// (fractions allowed); nullopt when malformed or out of range.
[[nodiscard]] std::optional<double> parse_tick(std::string_view text);

}  // namespace hsfanim::tool
