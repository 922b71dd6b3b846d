// The event calendar: one predicted event time per sphere in an indexed
// binary min-heap (the earliest at the top; a sphere's time can be changed
// in O(log n)). Ties go to the lower sphere index, so the order of events
// is a function of the times alone.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace rcpack::pack3d {

class EventHeap {
public:
    // n spheres, every time +infinity. May throw std::bad_alloc.
    void reset(std::int32_t n) {
        heap_.resize(static_cast<std::size_t>(n));
        where_.resize(static_cast<std::size_t>(n));
        key_.assign(static_cast<std::size_t>(n), kInf);
        for (std::int32_t i = 0; i < n; ++i) heap_[i] = where_[i] = i;
    }
    std::int32_t top() const { return heap_[0]; }
    double top_time() const { return key_[heap_[0]]; }
    double time(std::int32_t i) const { return key_[i]; }

    void update(std::int32_t i, double t) {
        const double old = key_[i];
        key_[i] = t;
        if (less(t, i, old, i)) up(where_[i]);
        else down(where_[i]);
    }
    // Sets every time at once (then O(n) heapify).
    void assign(const double* times) {
        const std::int32_t n = static_cast<std::int32_t>(heap_.size());
        for (std::int32_t i = 0; i < n; ++i) {
            key_[i] = times[i];
            heap_[i] = where_[i] = i;
        }
        for (std::int32_t p = n / 2 - 1; p >= 0; --p) down(p);
    }
    std::size_t bytes() const { return heap_.capacity() * 8 + key_.capacity() * 8; }

private:
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    static bool less(double ta, std::int32_t a, double tb, std::int32_t b) { return ta < tb || (ta == tb && a < b); }
    bool below(std::int32_t p, std::int32_t q) const { return less(key_[heap_[p]], heap_[p], key_[heap_[q]], heap_[q]); }
    void put(std::int32_t p, std::int32_t i) {
        heap_[p] = i;
        where_[i] = p;
    }
    void up(std::int32_t p) {
        const std::int32_t i = heap_[p];
        while (p > 0) {
            const std::int32_t q = (p - 1) / 2;
            if (!less(key_[i], i, key_[heap_[q]], heap_[q])) break;
            put(p, heap_[q]);
            p = q;
        }
        put(p, i);
    }
    void down(std::int32_t p) {
        const std::int32_t n = static_cast<std::int32_t>(heap_.size());
        const std::int32_t i = heap_[p];
        for (;;) {
            std::int32_t c = 2 * p + 1;
            if (c >= n) break;
            if (c + 1 < n && below(c + 1, c)) ++c;
            if (!less(key_[heap_[c]], heap_[c], key_[i], i)) break;
            put(p, heap_[c]);
            p = c;
        }
        put(p, i);
    }
    std::vector<std::int32_t> heap_, where_;
    std::vector<double> key_;
};

}  // namespace rcpack::pack3d
