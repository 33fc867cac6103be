#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "diag/json_writer.h"

using hsfanim::diag::JsonWriter;

namespace {

using Json = nlohmann::ordered_json;

// What the renderers wrote before they streamed: nlohmann's dump with
// replacement of ill-formed UTF-8, then C2 80..C2 9F (C1) escaped.
std::string reference(const Json& j) {
    const std::string dumped = j.dump(2, ' ', false, Json::error_handler_t::replace);
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    for (std::size_t i = 0; i < dumped.size(); ++i) {
        const auto c = static_cast<unsigned char>(dumped[i]);
        const auto next = i + 1 < dumped.size() ? static_cast<unsigned char>(dumped[i + 1]) : 0U;
        if (c == 0xC2 && next >= 0x80 && next <= 0x9F) {
            out += "\\u00";
            out += kHex[next >> 4];
            out += kHex[next & 0xF];
            ++i;
        } else {
            out += dumped[i];
        }
    }
    return out + '\n';
}

std::string written(std::string_view text) {
    JsonWriter w;
    w.value(text);
    return std::move(w).finish();
}

// The bytes where UTF-8's rules change: ASCII that JSON escapes, DEL, each
// end of the continuation range and of every lead byte's second-byte range.
constexpr unsigned char kBytes[] = {0x00, 0x01, 0x08, 0x09, 0x0A, 0x0C, 0x0D, 0x1F, 0x20, 0x22,
                                    0x41, 0x5C, 0x7F, 0x80, 0x8F, 0x90, 0x9F, 0xA0, 0xBF, 0xC0,
                                    0xC1, 0xC2, 0xDF, 0xE0, 0xE1, 0xEC, 0xED, 0xEE, 0xEF, 0xF0,
                                    0xF1, 0xF3, 0xF4, 0xF5, 0xFF};

}  // namespace

TEST_CASE("JsonWriter strings: byte for byte what nlohmann::json wrote, for every short sequence") {
    std::string text;
    std::size_t mismatches = 0;
    for (unsigned char a : kBytes) {
        for (unsigned char b : kBytes) {
            for (unsigned char c : kBytes) {
                text.assign({static_cast<char>(a), static_cast<char>(b), static_cast<char>(c)});
                for (std::size_t n = 1; n <= 3; ++n) {
                    const std::string_view s(text.data(), n);
                    if (written(s) != reference(Json(s))) ++mismatches;
                }
            }
        }
    }
    CHECK(mismatches == 0);
}

TEST_CASE("JsonWriter strings: longer random mixes of those bytes and of valid UTF-8") {
    std::mt19937 rng(2026);
    const std::vector<std::string> pieces = {"\xE2\x82\xAC", "\xF0\x9F\x98\x80", "\xF4\x8F\xBF\xBF",
                                             "\xED\x9F\xBF", "\xEF\xBF\xBD", "\xC2\x85", "ab"};
    std::size_t mismatches = 0;
    for (int round = 0; round < 20000; ++round) {
        std::string s;
        const int length = static_cast<int>(rng() % 12);
        for (int i = 0; i < length; ++i) {
            if (rng() % 3 == 0) {
                s += pieces[rng() % pieces.size()];
            } else {
                s += static_cast<char>(kBytes[rng() % sizeof kBytes]);
            }
        }
        if (written(s) != reference(Json(s))) {
            ++mismatches;
            CAPTURE(s);
        }
    }
    CHECK(mismatches == 0);
}

TEST_CASE("JsonWriter layout: nested, empty and non-empty containers as nlohmann::json dumps them") {
    JsonWriter w;
    w.begin_object();
    w.key("a").value(1);
    w.key("empty object").begin_object();
    w.end_object();
    w.key("empty array").begin_array();
    w.end_array();
    w.key("list").begin_array();
    w.value("x");
    w.null();
    w.begin_object();
    w.key("n").value(std::uint64_t{18446744073709551615ULL});
    w.key("m").value(std::int64_t{-9223372036854775807LL - 1});
    w.key("inner").begin_array();
    w.begin_array();
    w.end_array();
    w.value(0U);
    w.end_array();
    w.end_object();
    w.end_array();
    w.key("q\"uote").value(-3);
    w.end_object();

    Json expected = Json::object();
    expected["a"] = 1;
    expected["empty object"] = Json::object();
    expected["empty array"] = Json::array();
    Json inner_object = Json::object();
    inner_object["n"] = std::uint64_t{18446744073709551615ULL};
    inner_object["m"] = std::int64_t{-9223372036854775807LL - 1};
    inner_object["inner"] = Json::array({Json::array(), 0U});
    expected["list"] = Json::array({"x", nullptr, inner_object});
    expected["q\"uote"] = -3;
    CHECK(std::move(w).finish() == reference(expected));
}

TEST_CASE("JsonWriter: an empty document at the top") {
    JsonWriter object;
    object.begin_object();
    object.end_object();
    CHECK(std::move(object).finish() == "{}\n");
    JsonWriter array;
    array.begin_array();
    array.end_array();
    CHECK(std::move(array).finish() == "[]\n");
}
