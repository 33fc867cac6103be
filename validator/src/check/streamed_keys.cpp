// StreamedKeys (hsfanim/check/streamed_keys.h): the key rules run on each
// interpolator as its element ends, into a record instead of the sink.
//
// Why the findings are recorded rather than reported at once: the sink folds
// identical findings after the first few and caps how many it keeps, in the
// order they come, and sorts by offset only at the end, stably. Reported
// during the read, key findings would come before the XSD's later errors and
// before every other rule's, and the folds, the cap and the order of findings
// at one offset would change. Replayed by check_keys where it would have
// judged the keys, they reach the sink exactly as from the whole model.
//
// Interpolators with nothing to keep (no finding, no key text, and no key
// offset T3 could ask for) get no record: check_keys then walks their keys, which are gone,
// and finds nothing, as it would have.
#include "hsfanim/check/streamed_keys.h"

#include <algorithm>
#include <cassert>

#include "hsfanim/diag/sink.h"
#include "rules.h"

namespace hsfanim::check {
namespace {

// Kinds whose keys name targets, which the reference rules resolve once the
// whole document is read (rules_references.cpp, check_keys).
bool keys_name_targets(model::InterpKind kind) {
    using model::InterpKind;
    switch (kind) {
        case InterpKind::seg_switch:
        case InterpKind::att_switch:
        case InterpKind::seg_move:
        case InterpKind::vertex_morph:
        case InterpKind::color_morph:
        case InterpKind::instance_create:
            return true;
        default:
            return false;
    }
}

}  // namespace

bool StreamedKeys::take(const model::Document& doc, const model::Animation& owner,
                        const model::Interpolator& ip) {
    Judged j;
    j.at = ip.at;
    {
        // The key rules read the source and the interpolator only: no resolution, no options,
        // and, with a record, no sink.
        const Resolved none;
        const CheckOptions options;
        diag::DiagnosticSink unused;
        const Context ctx{doc, none, options, unused, &j.findings};
        check_key_items(ctx, ip);
    }
    // T3 (rules_timing.cpp, check_counts) places KEYS_PAST_END at key k(n-1)+1 of m = kn keys
    // for the n ticks of the Animation's first Timeline. Written before this interpolator, that
    // Timeline is complete now; otherwise every offset is kept, for whichever n comes.
    const std::size_t m = ip.keys.size();
    if (owner.timelines.empty()) {
        j.key_at.reserve(m);
        for (const model::Key& k : ip.keys) j.key_at.push_back(k.at);
    } else if (const std::size_t n = owner.timelines.front().entry_count(); n != 0 && m > n && m % n == 0) {
        j.past_end_key = (m / n) * (n - 1) + 1;
        j.past_end_at = ip.keys[j.past_end_key].at;
    }
    if (keys_name_targets(ip.kind)) {
        for (const model::Key& k : ip.keys) {
            if (k.has_text) j.texts.push_back({ip.text_at_of(k), std::string(ip.text_of(k))});
        }
    }
    if (!j.findings.empty() || !j.texts.empty() || !j.key_at.empty() || j.past_end_key != 0) {
        judged_.push_back(std::move(j));
    }
    return true;
}

bool StreamedKeys::take(const model::Document& doc, const model::Animation&, const model::Timeline& t) {
    // A Timeline keeps its first and last few entries (Timeline::drop_entries): below that, nothing to take.
    if (t.entries.size() <= 1 + model::Timeline::kept_tail) return false;
    JudgedTimeline j;
    j.at = t.at;
    const Resolved none;
    const CheckOptions options;
    diag::DiagnosticSink unused;
    check_ticks(Context{doc, none, options, unused, &j.ticks}, t);
    check_entry_modifiers(Context{doc, none, options, unused, &j.modifiers}, t);
    if (!j.ticks.empty() || !j.modifiers.empty()) timelines_.push_back(std::move(j));
    return true;
}

const StreamedKeys::JudgedTimeline* StreamedKeys::find(const model::Timeline& t) const {
    const auto it = std::lower_bound(timelines_.begin(), timelines_.end(), t.at,
                                     [](const JudgedTimeline& j, model::Offset at) { return j.at < at; });
    return it != timelines_.end() && it->at == t.at ? &*it : nullptr;
}

const StreamedKeys::Judged* StreamedKeys::find(const model::Interpolator& ip) const {
    // Interpolators hold no elements, so they end in the order they start: judged_ is sorted.
    const auto it = std::lower_bound(judged_.begin(), judged_.end(), ip.at,
                                     [](const Judged& j, model::Offset at) { return j.at < at; });
    return it != judged_.end() && it->at == ip.at ? &*it : nullptr;
}

model::Offset StreamedKeys::key_at(const model::Interpolator& ip, std::size_t index) const {
    const Judged* j = find(ip);
    assert(j != nullptr);
    if (!j->key_at.empty()) return j->key_at[index];
    assert(index == j->past_end_key);
    return j->past_end_at;
}

}  // namespace hsfanim::check
