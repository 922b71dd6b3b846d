// SPDX-License-Identifier: MIT
// The event calendar: one predicted event time per sphere in an indexed
// binary min-heap (the earliest at the top; a sphere's time can be changed
// in O(log n)). Ties go to the lower sphere index, so the order of events
// is a function of the times alone. Each heap node holds its time beside
// its sphere, so that a step down the heap reads one place in memory, not
// two.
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
        for (std::int32_t i = 0; i < n; ++i) {
            heap_[i] = Node{kInf, i};
            where_[i] = i;
        }
    }
    std::int32_t top() const { return heap_[0].i; }
    double top_time() const { return heap_[0].t; }
    double time(std::int32_t i) const { return heap_[where_[i]].t; }

    void update(std::int32_t i, double t) {
        const std::int32_t p = where_[i];
        const Node x{t, i};
        if (less(x, heap_[p])) up(p, x);
        else down(p, x);
    }
    // Sets every time at once (then O(n) heapify).
    void assign(const double* times) {
        const std::int32_t n = static_cast<std::int32_t>(heap_.size());
        for (std::int32_t i = 0; i < n; ++i) {
            heap_[i] = Node{times[i], i};
            where_[i] = i;
        }
        for (std::int32_t p = n / 2 - 1; p >= 0; --p) {
            const Node x = heap_[p];  // a copy: down() overwrites heap_[p]
            down(p, x);
        }
    }
    std::size_t bytes() const { return heap_.capacity() * sizeof(Node) + where_.capacity() * 4; }

private:
    struct Node {
        double t;
        std::int32_t i;
    };
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    // | and & of bools: no branches (which child is the earlier is random).
    static bool less(const Node& a, const Node& b) { return (a.t < b.t) | ((a.t == b.t) & (a.i < b.i)); }
    void put(std::int32_t p, const Node& x) {
        heap_[p] = x;
        where_[x.i] = p;
    }
    // x into the hole at p, moving it towards the top.
    void up(std::int32_t p, const Node& x) {
        while (p > 0) {
            const std::int32_t q = (p - 1) / 2;
            if (!less(x, heap_[q])) break;
            put(p, heap_[q]);
            p = q;
        }
        put(p, x);
    }
    // x into the hole at p, moving it towards the leaves.
    void down(std::int32_t p, const Node& x) {
        const std::int32_t n = static_cast<std::int32_t>(heap_.size());
        for (;;) {
            std::int32_t c = 2 * p + 1;
            if (c >= n) break;
            c += (c + 1 < n) && less(heap_[c + 1], heap_[c]);
            if (!less(heap_[c], x)) break;
            put(p, heap_[c]);
            p = c;
        }
        put(p, x);
    }
    std::vector<Node> heap_;
    std::vector<std::int32_t> where_;
};

}  // namespace rcpack::pack3d
