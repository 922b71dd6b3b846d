// SPDX-License-Identifier: MIT
#include "packing/packer_positions.hpp"

#include "packing/packer.hpp"     // validate_rods
#include "packing/summation.hpp"  // NeumaierSum

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <vector>

namespace rcpack {

namespace {

using Index = OrderList::Index;
constexpr Index kNone = OrderList::kNone;

Status pack_positions_impl(std::int64_t n, const double* rods, double f, double* left_ends,
                           double& line_length, double& phi) {
    // Lengths are packed as L 2^-e with e the exponent of the longest rod
    // (a power of two <= 2^1022, so the product is exact, subnormal rods
    // included), which keeps the line's sums far from overflow whatever the
    // caller's units. e >= -1022 as in rcp_pack, so that a huge f overflows
    // (RCP_ERANGE) exactly when it does there.
    const int exponent = std::max(std::ilogb(rods[0]), -1022);
    const double scale = std::ldexp(1.0, -exponent);
    const auto rod = [&](Index i) { return rods[i] * scale; };

    OrderList order(n);
    std::vector<double> gap(static_cast<std::size_t>(n));  // gap right of rod i
    std::vector<Index> heap;
    heap.reserve(static_cast<std::size_t>(n));
    // "a before b" in the heap's sense: a has lower priority than b.
    const auto lower = [&](Index a, Index b) {
        const double ga = gap[static_cast<std::size_t>(a)], gb = gap[static_cast<std::size_t>(b)];
        if (ga != gb) return ga < gb;
        return order.label(a) > order.label(b);  // further right: lower priority
    };

    // First rod: line L (1 + f), one gap f L to its own periodic image.
    gap[0] = f * rod(0);
    heap.push_back(0);
    for (Index i = 1; i < n; ++i) {
        const double L = rod(i);
        std::pop_heap(heap.begin(), heap.end(), lower);
        const Index r = heap.back();  // the largest gap, left-most among equals
        heap.pop_back();
        const double g = gap[static_cast<std::size_t>(r)];
        const double need = L > 0.0 ? L * (1.0 + 2.0 * f) : 0.0;  // not 0 * inf
        const double side = f * L;
        if (!std::isfinite(need)) return Status::out_of_range;  // the line overflows
        // The rod goes f L right of rod r, in both cases; if the gap is too
        // small it is widened to exactly `need` (the line grows by need - g,
        // everything right of the gap shifts, implicitly).
        order.insert_after(r, i);
        gap[static_cast<std::size_t>(r)] = side;
        gap[static_cast<std::size_t>(i)] = g >= need ? g - L - side : side;
        heap.push_back(r);
        std::push_heap(heap.begin(), heap.end(), lower);
        heap.push_back(i);
        std::push_heap(heap.begin(), heap.end(), lower);
    }

    // Walk the line from rod 0: line length first (checked before anything
    // is written), then the positions.
    NeumaierSum total_rods, line;
    for (Index p = 0; p != kNone; p = order.next(p)) {
        total_rods.add(rod(p));
        line.add(rod(p));
        line.add(gap[static_cast<std::size_t>(p)]);
    }
    const double line_scaled = line.value();
    // A huge f overflows the line (rcp_pack: out_of_range too). phi <= 1
    // exactly; the two sums may round an ulp or two apart when the gaps are
    // negligible (f = 0 or tiny).
    if (!std::isfinite(line_scaled)) return Status::out_of_range;
    double p_out = total_rods.value() / line_scaled;
    if (!(p_out > 0.0 && p_out <= 1.0 + 8 * std::numeric_limits<double>::epsilon()))
        return Status::internal_error;
    p_out = std::min(p_out, 1.0);
    const double line_out = std::ldexp(line_scaled, exponent);
    if (!std::isfinite(line_out)) return Status::out_of_range;

    // rods[p] is read before left_ends[p] is written: left_ends may be rods.
    NeumaierSum x;
    for (Index p = 0; p != kNone; p = order.next(p)) {
        const double L = rod(p);
        left_ends[p] = std::ldexp(x.value(), exponent);
        x.add(L);
        x.add(gap[static_cast<std::size_t>(p)]);
    }
    line_length = line_out;
    phi = p_out;
    return Status::ok;
}

}  // namespace

void OrderList::insert_after(Index a, Index b) {
    const Index c = next(a);
    set_next(b, c);
    set_prev(b, a);
    set_next(a, b);
    if (c != kNone) set_prev(c, b);
    const std::uint64_t lo = label(a);
    const std::uint64_t hi = c == kNone ? kUniverse : label(c);
    if (hi - lo >= 2) {
        label_[static_cast<std::size_t>(b)] = lo + (hi - lo) / 2;
        return;
    }
    relabel_around(a, b);
}

// b has just been linked after a but has no label. Finds the smallest aligned
// label range around label(a) that is sparse enough and spreads its rods (b
// included) evenly over it. Labels outside the range are untouched, and the
// rods in it are contiguous in the list, so the order of all labels is kept.
void OrderList::relabel_around(Index a, Index b) {
    const std::uint64_t la = label(a);
    Index first = a, last = b;  // the rods in the current range, b included
    std::uint64_t count = 2;
    double capacity = 1.0;  // (2/T)^i
    for (int i = 1; i <= kBits; ++i) {
        capacity *= 2.0 / kT;
        const std::uint64_t size = std::uint64_t(1) << i;
        const std::uint64_t lo = la & ~(size - 1);
        const std::uint64_t hi = lo + size;  // <= kUniverse
        for (Index p = prev(first); p != kNone && label(p) >= lo; p = prev(first)) {
            first = p;
            ++count;
        }
        for (Index q = next(last); q != kNone && label(q) < hi; q = next(last)) {
            last = q;
            ++count;
        }
        // The whole universe is always accepted: n <= 2^40 rods leave a
        // spacing >= 2^22 there.
        if (static_cast<double>(count) <= capacity || i == kBits) {
            const std::uint64_t step = size / count;
            std::uint64_t l = lo;
            for (Index p = first;; p = next(p)) {
                label_[static_cast<std::size_t>(p)] = l;
                l += step;
                if (p == last) break;
            }
            return;
        }
    }
}

Status pack_positions(std::int64_t n, const double* rods, double f, double* left_ends,
                      double& line_length, double& phi) noexcept {
    if (const Status s = validate_rods(n, rods, f); s != Status::ok) return s;
    try {
        return pack_positions_impl(n, rods, f, left_ends, line_length, phi);
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    } catch (const std::length_error&) {
        return Status::out_of_memory;
    } catch (...) {
        return Status::internal_error;
    }
}

}  // namespace rcpack
