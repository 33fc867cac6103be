// EventQueue: the ids 0..n-1, each at most once, ordered by (time, id).
//
// The player's clock keeps one per kind of event (an animation's next event,
// a sensor's arming), so that a sub-step of a call finds its end and its due
// events in O(log n), not by a pass over every animation or sensor: a file
// whose animations all end at different ticks would otherwise cost the
// square of their number per call (reliability.md §7 B.7). An indexed heap:
// `pos_` finds an id's place, so that set and erase are O(log n) and the
// queue never holds stale entries. Each entry holds its time, and a node has
// four children side by side (64 bytes): a step down reads them together,
// not each child's time elsewhere, and n entries are log4 n steps deep. Every vector is sized by reset and never grows while
// the player plays (it allocates nothing then).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hsfanim::rt {

class EventQueue {
public:
    /// Empties the queue and sizes it for the ids 0..n-1 (Player::create only: it allocates).
    void reset(std::size_t n) {
        pos_.assign(n, absent);
        heap_.clear();
        heap_.reserve(n);
    }
    [[nodiscard]] bool empty() const { return heap_.empty(); }
    /// The first id (by time, then id) and its time; the queue must not be empty.
    [[nodiscard]] std::uint32_t top() const { return heap_.front().id; }
    [[nodiscard]] double top_time() const { return heap_.front().time; }
    [[nodiscard]] bool contains(std::uint32_t id) const { return pos_[id] != absent; }
    /// Queues `id` at `time`, or moves it there when it is queued already.
    void set(std::uint32_t id, double time) {
        if (pos_[id] == absent) {
            pos_[id] = static_cast<std::uint32_t>(heap_.size());
            heap_.push_back({time, id});  // within the capacity reserved by reset
        } else {
            heap_[pos_[id]].time = time;
        }
        down(up(pos_[id]));
    }
    void erase(std::uint32_t id) {
        const std::uint32_t p = pos_[id];
        if (p == absent) return;
        pos_[id] = absent;
        const Entry last = heap_.back();
        heap_.pop_back();
        if (last.id == id) return;
        place(p, last);
        down(up(p));
    }
    /// Removes and returns the first id.
    std::uint32_t pop() {
        const std::uint32_t id = heap_.front().id;
        erase(id);
        return id;
    }
    void clear() {
        for (const Entry& e : heap_) pos_[e.id] = absent;
        heap_.clear();
    }

private:
    static constexpr std::uint32_t absent = ~std::uint32_t{0};
    static constexpr std::size_t arity = 4;
    struct Entry {
        double time;
        std::uint32_t id;
    };

    [[nodiscard]] static bool before(const Entry& a, const Entry& b) {
        return a.time < b.time || (a.time == b.time && a.id < b.id);
    }
    void place(std::size_t p, const Entry& e) {
        heap_[p] = e;
        pos_[e.id] = static_cast<std::uint32_t>(p);
    }
    // Moves the entry at p towards the root while it comes first; returns its place.
    std::size_t up(std::size_t p) {
        const Entry e = heap_[p];
        while (p > 0 && before(e, heap_[(p - 1) / arity])) {
            place(p, heap_[(p - 1) / arity]);
            p = (p - 1) / arity;
        }
        place(p, e);
        return p;
    }
    void down(std::size_t p) {
        const Entry e = heap_[p];
        for (;;) {
            const std::size_t first = arity * p + 1;
            if (first >= heap_.size()) break;
            std::size_t c = first;
            const std::size_t end = std::min(first + arity, heap_.size());
            for (std::size_t k = first + 1; k < end; ++k) {
                if (before(heap_[k], heap_[c])) c = k;
            }
            if (!before(heap_[c], e)) break;
            place(p, heap_[c]);
            p = c;
        }
        place(p, e);
    }

    std::vector<std::uint32_t> pos_;  // per id: its place in heap_, or absent
    std::vector<Entry> heap_;         // a 4-ary min-heap on (time, id): p's children are 4p + 1 .. 4p + 4
};

}  // namespace hsfanim::rt
