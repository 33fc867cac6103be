// EventQueue: the ids 0..n-1, each at most once, ordered by (time, id).
//
// The player's clock keeps one per kind of event (an animation's next event,
// a sensor's arming), so that a sub-step of a call finds its end and its due
// events in O(log n), not by a pass over every animation or sensor: a file
// whose animations all end at different ticks would otherwise cost the
// square of their number per call (reliability.md §7 B.7). An indexed binary
// heap: `pos_` finds an id's place, so that set and erase are O(log n) and
// the queue never holds stale entries; every vector is sized by reset and
// never grows while the player plays (it allocates nothing then).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hsfanim::rt {

class EventQueue {
public:
    /// Empties the queue and sizes it for the ids 0..n-1 (Player::create only: it allocates).
    void reset(std::size_t n) {
        time_.assign(n, 0);
        pos_.assign(n, absent);
        heap_.clear();
        heap_.reserve(n);
    }
    [[nodiscard]] bool empty() const { return heap_.empty(); }
    /// The first id (by time, then id) and its time; the queue must not be empty.
    [[nodiscard]] std::uint32_t top() const { return heap_.front(); }
    [[nodiscard]] double top_time() const { return time_[heap_.front()]; }
    [[nodiscard]] bool contains(std::uint32_t id) const { return pos_[id] != absent; }
    /// Queues `id` at `time`, or moves it there when it is queued already.
    void set(std::uint32_t id, double time) {
        time_[id] = time;
        if (pos_[id] == absent) {
            pos_[id] = static_cast<std::uint32_t>(heap_.size());
            heap_.push_back(id);  // within the capacity reserved by reset
        }
        down(up(pos_[id]));
    }
    void erase(std::uint32_t id) {
        const std::uint32_t p = pos_[id];
        if (p == absent) return;
        pos_[id] = absent;
        const std::uint32_t last = heap_.back();
        heap_.pop_back();
        if (last == id) return;
        heap_[p] = last;
        pos_[last] = p;
        down(up(p));
    }
    /// Removes and returns the first id.
    std::uint32_t pop() {
        const std::uint32_t id = heap_.front();
        erase(id);
        return id;
    }
    void clear() {
        for (const std::uint32_t id : heap_) pos_[id] = absent;
        heap_.clear();
    }

private:
    static constexpr std::uint32_t absent = ~std::uint32_t{0};

    [[nodiscard]] bool before(std::uint32_t a, std::uint32_t b) const {
        return time_[a] < time_[b] || (time_[a] == time_[b] && a < b);
    }
    void place(std::size_t p, std::uint32_t id) {
        heap_[p] = id;
        pos_[id] = static_cast<std::uint32_t>(p);
    }
    // Moves the id at p towards the root while it comes first; returns its place.
    std::size_t up(std::size_t p) {
        const std::uint32_t id = heap_[p];
        while (p > 0 && before(id, heap_[(p - 1) / 2])) {
            place(p, heap_[(p - 1) / 2]);
            p = (p - 1) / 2;
        }
        place(p, id);
        return p;
    }
    void down(std::size_t p) {
        const std::uint32_t id = heap_[p];
        for (;;) {
            std::size_t c = 2 * p + 1;
            if (c >= heap_.size()) break;
            if (c + 1 < heap_.size() && before(heap_[c + 1], heap_[c])) ++c;
            if (!before(heap_[c], id)) break;
            place(p, heap_[c]);
            p = c;
        }
        place(p, id);
    }

    std::vector<double> time_;          // per id: its time while queued
    std::vector<std::uint32_t> pos_;    // per id: its place in heap_, or absent
    std::vector<std::uint32_t> heap_;   // a binary min-heap of ids
};

}  // namespace hsfanim::rt
