// StreamedKeys: the key and tick rules judged while a document is read, so
// that lint holds one interpolator's keys at a time instead of every key of
// the file.
//
// Installed as the reader's KeyConsumer (LoadOptions::key_consumer), it runs
// the per-key rules of check_keys (K1-K4 on each key) on every interpolator
// whose keys only those rules read, and T2 and K3 on every Timeline's
// entries, records what they find, and lets the reader free the keys and
// the entries (a Timeline keeps its first and last few, which the other
// rules read). check() (CheckOptions::streamed) then reports the recorded
// findings where it would have judged the keys, in the same order, and
// takes from here what the timing rule T3 needs of keys that are gone.
// The report is the same, byte for byte, as a check of the whole model
// (tests/check/streamed_keys_test.cpp holds the corpus to that).
//
// Of the interpolators whose keys carry target descriptors (SegSwitch,
// AttSwitch, SegMove, VertexMorph, ColorMorph, InstanceCreate) it keeps the
// texts: the reference rules resolve them against names that may come later
// in the document.
//
// It is not for the HOOPS rules (CheckOptions::hoops): they compare keys
// with their neighbours and with their animation's place in the tree. The
// caller loads without a consumer then (tool/front_end.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hsfanim/diag/diagnostic.h"
#include "hsfanim/model/document.h"
#include "hsfanim/model/load.h"

namespace hsfanim::check {

class StreamedKeys final : public model::KeyConsumer {
public:
    /// One diagnostic a rule found, as it would have been reported.
    struct Finding {
        diag::Code code;
        model::Offset at;
        std::vector<std::string> args;
        std::string path;
        bool has_note = false;  // with a note at note_at
        model::Offset note_at = 0;
        std::string note{};
    };

    /// A key's string, for the reference rules (Interpolator::text_of and text_at_of).
    struct KeyText {
        model::Offset at;
        std::string text;
    };

    /// What is kept of one interpolator whose keys were taken.
    struct Judged {
        model::Offset at = 0;           // the interpolator's '<': its identity
        std::vector<Finding> findings;  // in the order the rules found them
        std::vector<KeyText> texts;     // of the keys that have one, in order, for kinds that name targets
        // The one key offset T3 can ask for (KEYS_PAST_END), when the
        // Animation's Timeline came first; else every key's offset.
        std::size_t past_end_key = 0;
        model::Offset past_end_at = 0;
        std::vector<model::Offset> key_at;
    };

    /// What is kept of one Timeline whose entries were taken.
    struct JudgedTimeline {
        model::Offset at = 0;
        std::vector<Finding> ticks;      // T2 (check_timing)
        std::vector<Finding> modifiers;  // K3 on its entries (check_keys)
    };

    /// model::KeyConsumer: judges and takes the keys of `ip`.
    bool take(const model::Document& doc, const model::Animation& owner, const model::Interpolator& ip) override;
    /// model::KeyConsumer: judges and takes the entries of `t` when it has
    /// more than the reader keeps of it anyway.
    bool take(const model::Document& doc, const model::Animation& owner, const model::Timeline& t) override;

    /// What was kept of `t` when its entries were taken and the rules found
    /// something in them; else null.
    [[nodiscard]] const JudgedTimeline* find(const model::Timeline& t) const;

    /// What was kept of `ip`; null when nothing was: its keys are in the
    /// model, or they were taken and nothing of them is needed (no finding,
    /// no text, no offset T3 asks for).
    [[nodiscard]] const Judged* find(const model::Interpolator& ip) const;

    /// The offset of key `index` of `ip`, whose keys were taken; `index` is
    /// the one T3 asks for: the first key past the last tick of the
    /// Animation's first Timeline when there are k times as many keys.
    [[nodiscard]] model::Offset key_at(const model::Interpolator& ip, std::size_t index) const;

private:
    std::vector<Judged> judged_;  // in document order, which is the order of `at`
    std::vector<JudgedTimeline> timelines_;  // the same
};

}  // namespace hsfanim::check
