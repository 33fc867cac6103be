// Lowering (compiler/src/lower/plan.cpp, keys()) walks the non-instance
// animations in pre-order; each takes the next interpolators (its range
// starts where the previous one's ended, also when it has none), its Timeline
// becomes the next one unless an equal one is already stored, and each
// string key becomes the next string unless already stored. A binary in any
// other order or sharing came from elsewhere, and XML cannot say it.
#include "sharing.h"

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/rt/ticks.h"
#include "vectors.h"

namespace hsfanim::raise {
namespace {

// A timeline's ticks and resolved modifiers, for finding equal ones.
template <class V>
void append_bytes(std::string& key, const V* v, std::size_t item_size) {
    const std::size_t n = len(v);
    key.append(reinterpret_cast<const char*>(&n), sizeof n);
    if (n != 0) key.append(reinterpret_cast<const char*>(v->Data()), n * item_size);
}

std::string timeline_key(const fb::Timeline& t) {
    std::string key;
    const rt::Ticks ticks(t);  // as they read, packed or not
    const std::size_t n = ticks.size();
    key.append(reinterpret_cast<const char*>(&n), sizeof n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t tick = ticks[k];
        key.append(reinterpret_cast<const char*>(&tick), sizeof tick);
    }
    append_bytes(key, t.modifiers(), sizeof(fb::Modifier));
    append_bytes(key, t.tcb(), sizeof(fb::Tcb));
    return key;
}

}  // namespace

bool check_sharing(const fb::Document& doc, Why& why) {
    const std::size_t animations = len(doc.animations());
    const std::size_t timelines = len(doc.timelines());
    const std::size_t interpolators = len(doc.interpolators());
    std::vector<char> timeline_seen(timelines, 0);
    std::size_t next_timeline = 0, next_interpolator = 0;
    for (std::size_t i = 0; i < animations; ++i) {
        const fb::Animation& a = *at(doc.animations(), i);
        if (a.instance_of() >= 0) continue;  // the source's keys (A3)
        const std::string what = "animation " + std::to_string(i);
        if (a.first_interpolator() != next_interpolator) {
            return why.fail(what + "'s interpolators are not the ones after the previous animation's");
        }
        next_interpolator += a.interpolator_count();
        if (a.timeline() < 0) continue;
        const auto t = static_cast<std::size_t>(a.timeline());
        if (timeline_seen[t] != 0) continue;
        if (t != next_timeline)
            return why.fail(what + "'s timeline is not the next one in order of first use");
        timeline_seen[t] = 1;
        ++next_timeline;
    }
    if (next_interpolator != interpolators) {
        return why.fail("interpolator " + std::to_string(next_interpolator) + " belongs to no animation");
    }
    if (next_timeline != timelines)
        return why.fail("timeline " + std::to_string(next_timeline) + " is not used");
    std::set<std::string> keys;
    for (std::size_t t = 0; t < timelines; ++t) {
        if (!keys.insert(timeline_key(*at(doc.timelines(), t))).second) {
            return why.fail("timeline " + std::to_string(t) +
                            " equals an earlier one, which the compiler shares");
        }
    }

    const std::size_t strings = len(doc.strings());
    std::size_t next_string = 0;
    for (std::size_t i = 0; i < interpolators; ++i) {
        const auto* keys_of = at(doc.interpolators(), i)->strings();
        for (std::size_t k = 0; k < len(keys_of); ++k) {
            const std::uint32_t s = at(keys_of, k);
            if (s > next_string) {
                return why.fail("interpolator " + std::to_string(i) + " uses string " + std::to_string(s) +
                                " before string " + std::to_string(next_string));
            }
            if (s == next_string) ++next_string;
        }
    }
    if (next_string != strings) return why.fail("string " + std::to_string(next_string) + " is not used");
    std::set<std::string_view> distinct;
    for (std::size_t s = 0; s < strings; ++s) {
        if (!distinct.insert(at(doc.strings(), s)->string_view()).second) {
            return why.fail("string " + std::to_string(s) +
                            " equals an earlier one, which the compiler stores once");
        }
    }
    return true;
}

}  // namespace hsfanim::raise
