// parse_number (validator/src/model/item_parser.cpp) reads short decimals
// without std::from_chars (Clinger's fast path); its values must be the
// same doubles, bit for bit, as from_chars gives, which reads every number
// the fast path does not.
#include <doctest/doctest.h>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include "hsfanim/model/item_parser.h"

namespace {

using hsfanim::model::parse_number;

std::uint64_t bits(double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

// What from_chars reads, for a text in the grammar without a '+'.
double reference(const std::string& text) {
    double v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    REQUIRE(ec == std::errc{});
    REQUIRE(ptr == text.data() + text.size());
    return v;
}

}  // namespace

TEST_CASE("numbers: short decimals read as from_chars reads them, bit for bit") {
    std::mt19937_64 rng(7);
    for (int n = 0; n < 200000; ++n) {
        // 1 to 17 digits (past the fast path's 15 too), the point anywhere or nowhere, a sign.
        const int digits = 1 + static_cast<int>(rng() % 17);
        std::string text = (rng() % 3 == 0) ? "-" : "";
        const int point = static_cast<int>(rng() % static_cast<std::uint64_t>(digits + 2)) - 1;  // -1: none
        for (int d = 0; d < digits; ++d) {
            if (d == point) text += '.';
            text += static_cast<char>('0' + rng() % 10);
        }
        if (point == digits) text += '.';
        const auto v = parse_number(text);
        INFO(text);
        REQUIRE(v);
        CHECK(bits(*v) == bits(reference(text)));
    }
}

TEST_CASE("numbers: the edges of the fast path") {
    for (const char* text : {"0", "-0", "0.0", "-0.000", ".5", "5.", "999999999999999", "99999999999999.9",
                             "0.000000000000001", "1234567890.12345", "9007199254740993", "0.1", "0.3",
                             "123456.789012345", "-1.7976931348623157", "3.4028234663852886"}) {
        INFO(text);
        const auto v = parse_number(text);
        REQUIRE(v);
        CHECK(bits(*v) == bits(reference(text)));
    }
    CHECK(bits(*parse_number("+2.5")) == bits(2.5));
    CHECK(bits(*parse_number("1e3")) == bits(1000.0));  // the exponent goes to from_chars
}
