// A streaming JSON writer for the JSON and SARIF renderers.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hsfanim::diag {

/// Writes one JSON document into a string as it goes, laid out exactly as
/// nlohmann::json's dump(2, ' ', false, error_handler_t::replace) lays out
/// the same tree, followed by the C1 escaping the renderers have always
/// applied:
///
///   - a non-empty object or array opens a line per member, indented by two
///     spaces a level, `"key": value`, members separated by ",\n"; an empty
///     one is `{}` or `[]`;
///   - strings escape `"`, `\`, \b \f \n \r \t, other C0 controls as \u00XX
///     and U+0080..U+009F (C1, which a terminal would obey) as \u00XX, hex in
///     lower case; DEL and every other well-formed UTF-8 sequence stay raw;
///   - each ill-formed UTF-8 sequence becomes one U+FFFD: a byte that cannot
///     start a sequence, a sequence cut short by a byte that cannot continue
///     it (that byte is then read afresh), or one cut short by the end.
///
/// The caller keeps the grammar: inside an object every value follows a
/// key(); inside an array values follow one another; one value at the top.
class JsonWriter {
public:
    void begin_object() { open('{'); }
    void end_object() { close('}'); }
    void begin_array() { open('['); }
    void end_array() { close(']'); }

    /// Starts the next member of the current object.
    JsonWriter& key(std::string_view name);

    void value(std::string_view text);
    void value(const char* text) { value(std::string_view(text)); }
    void value(std::uint64_t number);
    void value(std::int64_t number);
    void value(unsigned number) { value(std::uint64_t{number}); }
    void value(int number) { value(std::int64_t{number}); }
    void null();

    /// The document, ended by a newline.
    [[nodiscard]] std::string finish() &&;

private:
    void open(char bracket);
    void close(char bracket);
    void before_value();
    void next_member();
    void string(std::string_view text);

    std::string out_;
    std::vector<bool> has_members_;  // one per open object or array
    bool after_key_ = false;
};

}  // namespace hsfanim::diag
