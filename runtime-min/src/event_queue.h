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
// not each child's time elsewhere, and n entries are log4 n steps deep.
// The heap starts where each node's four children share one cache line. Every
// vector is sized by reset and never grows while the player plays (it
// allocates nothing then).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hsfanim::rt {

class EventQueue {
public:
    /// Empties the queue and sizes it for the ids 0..n-1 (Player::create only: it allocates).
    void reset(std::size_t n) {
        pos_.assign(n, absent);
        storage_.assign(n + arity, Entry{});
        // heap_[1], the root's first child, at a line's start: storage_ is
        // aligned to an Entry, so at most arity - 1 entries are skipped.
        const auto first_child = reinterpret_cast<std::uintptr_t>(storage_.data() + 1);
        heap_ = storage_.data() + (line - first_child % line) % line / sizeof(Entry);
        size_ = 0;
    }
    EventQueue() = default;
    EventQueue(EventQueue&&) noexcept = default;  // storage_ keeps its buffer, so heap_ stays valid
    EventQueue& operator=(EventQueue&&) noexcept = default;
    EventQueue(const EventQueue&) = delete;
    EventQueue& operator=(const EventQueue&) = delete;
    [[nodiscard]] bool empty() const { return size_ == 0; }
    /// The first id (by time, then id) and its time; the queue must not be empty.
    [[nodiscard]] std::uint32_t top() const { return heap_[0].id; }
    [[nodiscard]] double top_time() const { return heap_[0].time; }
    [[nodiscard]] bool contains(std::uint32_t id) const { return pos_[id] != absent; }
    /// Queues `id` at `time`, or moves it there when it is queued already.
    void set(std::uint32_t id, double time) {
        if (pos_[id] == absent) {
            pos_[id] = static_cast<std::uint32_t>(size_);
            heap_[size_++] = {time, id};  // within the storage sized by reset
        } else {
            heap_[pos_[id]].time = time;
        }
        down(up(pos_[id]));
    }
    void erase(std::uint32_t id) {
        const std::uint32_t p = pos_[id];
        if (p == absent) return;
        pos_[id] = absent;
        const Entry last = heap_[--size_];
        if (last.id == id) return;
        place(p, last);
        down(up(p));
    }
    /// Removes and returns the first id.
    std::uint32_t pop() {
        const std::uint32_t id = heap_[0].id;
        pos_[id] = absent;
        const Entry last = heap_[--size_];
        if (size_ == 0) return id;
        // The last entry is among the latest: rather than move it down from
        // the root, comparing it at each step, the hole moves down to a leaf
        // along the first children, and the last entry up from there (Floyd).
        std::size_t p = 0;
        for (std::size_t first = 1; first < size_; first = arity * p + 1) {
            const std::size_t c = first_child(first);
            place(p, heap_[c]);
            p = c;
        }
        place(p, last);
        up(p);
        return id;
    }
    void clear() {
        for (std::size_t p = 0; p < size_; ++p) pos_[heap_[p].id] = absent;
        size_ = 0;
    }

private:
    static constexpr std::uint32_t absent = ~std::uint32_t{0};
    static constexpr std::size_t arity = 4;
    static constexpr std::uintptr_t line = 64;
    struct alignas(16) Entry {  // 16-aligned storage, so that the skip above is exact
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
    // The first of the children that start at `first` (< size_).
    [[nodiscard]] std::size_t first_child(std::size_t first) const {
        if (first + arity <= size_) {  // four (all but the last node): no loop, two pairs, then their firsts
            const std::size_t a = before(heap_[first + 1], heap_[first]) ? first + 1 : first;
            const std::size_t b = before(heap_[first + 3], heap_[first + 2]) ? first + 3 : first + 2;
            return before(heap_[b], heap_[a]) ? b : a;
        }
        std::size_t c = first;
        for (std::size_t k = first + 1; k < size_; ++k) {
            if (before(heap_[k], heap_[c])) c = k;
        }
        return c;
    }
    void down(std::size_t p) {
        const Entry e = heap_[p];
        for (;;) {
            const std::size_t first = arity * p + 1;
            if (first >= size_) break;
            const std::size_t c = first_child(first);
            if (!before(heap_[c], e)) break;
            place(p, heap_[c]);
            p = c;
        }
        place(p, e);
    }

    static_assert(sizeof(Entry) * arity == line);
    std::vector<std::uint32_t> pos_;  // per id: its place in heap_, or absent
    std::vector<Entry> storage_;      // heap_'s, with room to align it
    // A 4-ary min-heap on (time, id) of size_ entries: p's children are 4p + 1 .. 4p + 4.
    Entry* heap_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace hsfanim::rt
