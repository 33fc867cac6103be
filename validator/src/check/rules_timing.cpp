// Timing rules T1-T3 (check.h): one Timeline per animation, well-formed
// ticks, and the keys-against-ticks rule of DECISIONS.md §4.
#include <cstdint>

#include "hsfanim/check/limits.h"
#include "hsfanim/check/streamed_keys.h"
#include "rules.h"

namespace hsfanim::check {

using diag::Code;

void check_ticks(const Context& ctx, const model::Timeline& t) {
    if (t.entries.empty()) {
        ctx.emit({Code::TIMELINE_EMPTY, t.at, {}, t.path});
        return;
    }
    const model::TimelineEntry* prev = nullptr;
    for (const model::TimelineEntry& e : t.entries) {
        if (e.tick < 0) {
            ctx.emit({Code::TICK_NEGATIVE, e.at, {std::to_string(e.tick)}, t.path});
        } else if (e.tick > kMaxTime) {
            ctx.emit({Code::TICK_RANGE, e.at, {std::to_string(e.tick), std::to_string(kMaxTime)}, t.path});
        }
        if (prev != nullptr && e.tick <= prev->tick) {
            ctx.emit({Code::TICK_NOT_INCREASING,
                      e.at,
                      {std::to_string(e.tick), std::to_string(prev->tick)},
                      t.path,
                      true,
                      prev->at,
                      "previous tick here"});
        }
        prev = &e;
    }
}

namespace {

// "tick 30 is" / "ticks 20 and 30 are" / "ticks 20, 30 and 40 are" / "the last 7 ticks are".
// `item(i)` names the i-th of `count`; with more than Timeline::kept_tail it is not asked.
template <class Item>
std::string list_phrase(std::size_t count, Item&& item, const char* one, const char* many, const char* is,
                        const char* are) {
    static_assert(model::Timeline::kept_tail == 4, "the phrase lists at most the ticks a Timeline keeps");
    std::string s;
    if (count > model::Timeline::kept_tail) {
        return std::string("the last ") + std::to_string(count) + " " + many + " " + are;
    }
    s = count == 1 ? one : many;
    for (std::size_t i = 0; i < count; ++i) {
        s += i == 0 ? " " : (i + 1 == count ? " and " : ", ");
        s += item(i);
    }
    return s + " " + (count == 1 ? is : are);
}

void check_counts(const Context& ctx, const model::Timeline& t, const model::Interpolator& ip) {
    const std::size_t n = t.entry_count();
    const std::size_t m = ip.key_count();
    const std::string label = interpolator_label(ip);
    if (m == 0) {
        ctx.report(Code::INTERPOLATOR_EMPTY, ip.at, {label}, ip.path);
        return;
    }
    if (n == 0 || t.malformed || ip.malformed) return;  // counting would repeat an earlier error
    if (m < n) {
        const auto unused = [&](std::size_t i) { return std::to_string(t.tick_at(m + i)); };
        ctx.report(Code::TIMELINE_UNUSED, ip.at,
                   {label, std::to_string(m), std::to_string(n),
                    list_phrase(n - m, unused, "tick", "ticks", "is", "are")},
                   ip.path);
    } else if (m > n && m % n != 0) {
        ctx.report(Code::KEYS_NOT_MULTIPLE, ip.at, {label, std::to_string(m), std::to_string(n)}, ip.path)
            .note(ctx.at(t.at), "the Timeline with " + std::to_string(n) + " ticks is here");
    } else if (m > n) {
        // Keyframe j sits at position j/k; those with j > k(n-1) lie past the last tick.
        const std::size_t k = m / n;
        const std::size_t first_past = k * (n - 1) + 1;
        const auto keys = [&](std::size_t i) { return std::to_string(first_past + i + 1); };
        // Keys judged while reading are gone; StreamedKeys kept this one's offset.
        const model::Offset at =
            ip.dropped_keys == 0 ? ip.keys[first_past].at : ctx.options.streamed->key_at(ip, first_past);
        ctx.report(Code::KEYS_PAST_END, at,
                   {label, std::to_string(m), std::to_string(n),
                    list_phrase(m - first_past, keys, "key", "keys", "lies", "lie"),
                    std::to_string(t.tick_at(n - 1))},
                   ip.path);
    }
}

}  // namespace

void check_timing(const Context& ctx) {
    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        const model::Animation& node = *a.node;
        if (a.is_instance()) continue;  // instances use their source's Timeline (rules_instancing)
        if (node.timelines.empty()) {
            // A pure grouping animation (children, no interpolators) needs none.
            if (!node.interpolators.empty() || node.children.empty()) {
                ctx.report(Code::TIMELINE_MISSING, node.at, {animation_ref(ctx, a)}, node.path);
            }
            continue;
        }
        for (std::size_t i = 1; i < node.timelines.size(); ++i) {
            ctx.report(Code::TIMELINE_DUPLICATE, node.timelines[i].at, {animation_ref(ctx, a)},
                       node.timelines[i].path)
                .note(ctx.at(node.timelines[0].at), "first Timeline here");
        }
        for (const model::Timeline& t : node.timelines) {
            if (t.dropped_entries == 0) {
                check_ticks(ctx, t);
            } else if (const auto* judged = ctx.options.streamed->find(t)) {
                ctx.replay(judged->ticks);  // judged as it was read (StreamedKeys)
            }
        }
        for (const model::Interpolator& ip : node.interpolators) check_counts(ctx, node.timelines[0], ip);
    }
}

}  // namespace hsfanim::check
