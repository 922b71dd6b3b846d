// SPDX-License-Identifier: MIT
// The packer's remainders for large n: a radix heap, a max-priority queue for
// keys that never exceed the last one taken (the packer's largest gap never
// grows, docs/algorithm.md section 2), on the bits of the gap (a double >= 0,
// whose bit pattern orders like its value), in digits of kBits bits.
//
// The equal bucket holds gaps equal to the last one taken; bucket (i, j)
// those whose highest digit differing from it is digit i, where their digit
// is j (below the last one's). The largest gap is in the equal bucket or
// else in the first nonempty bucket (lowest i, then highest j), whose
// largest key is kept. Taking it: a bucket of at most kScan gaps gives it up
// by a scan; a larger one is first spilled into lower digits around its
// largest gap (each gap moves down at most kDigits times). At wide
// distributions most rods chip a little off gaps clustered just below the
// largest, so the work stays in a few small buckets instead of the depth of
// a binary heap (a cache miss per level); measured in docs/performance.md.
//
// Buckets are linked chunks of kChunk doubles (a link, then kChunk - 1 gaps)
// in the packer's array, from the bottom up, freed chunks reused; the caller
// supplies room when a chunk must be added. At most
// ceil(h / (kChunk - 1)) + kBuckets chunks hold h gaps, one more while a
// bucket is spilled. The buckets' heads
// (16 bytes each, 33 KB) are in the object: measured faster than in the
// array.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace rcpack {

class RadixGaps {
public:
    static constexpr std::size_t kChunk = 128;
    static constexpr int kBits = 8, kRadix = 1 << kBits;      // digits of 8 bits
    static constexpr int kDigits = (63 + kBits - 1) / kBits;  // keys < 2^63
    static constexpr int kBuckets = kDigits * kRadix + 1;     // and the equal one
    static constexpr std::uint32_t kScan = 16;  // a bucket this small is scanned, not spilled

    // Doubles of the array used whatever the gaps: a partly filled chunk
    // per bucket, and one more for a bucket being spilled.
    static constexpr std::int64_t kFixedDoubles = static_cast<std::int64_t>((kBuckets + 1) * kChunk);
    // Doubles the radix heap can need beyond its gaps, for h gaps.
    static constexpr std::int64_t overhead_doubles(std::int64_t h) {
        return h / static_cast<std::int64_t>(kChunk - 1) + 1 + kFixedDoubles;
    }

    void init(double* a) {
        a_ = a;
        for (Bucket& b : bucket_) b = {0, 0};
        end_ = 0;
        free_ = kNone;
        levels_ = 0;
        for (std::uint64_t& w : words_) w = 0;
        last_ = kInfBits;
        top_ = -1.0;
    }

    std::size_t end() const { return end_; }  // doubles used from the bottom

    // The largest gap, or -1 if there is none (kept: the packer asks per rod).
    double top() const { return top_; }

    // Removes the largest gap. room(k) must make end() + k doubles usable.
    template <class Room>
    void pop(Room&& room) {
        take(room);
        top_ = bucket_[kEqual].next != 0 ? from_bits(last_)
                                              : (levels_ ? from_bits(bucket_[first()].max) : -1.0);
    }

    // Adds a gap v >= 0 (a negative gap's bits would order above every
    // positive one), at most the last gap taken (by any queue).
    template <class Room>
    void push(double v, Room&& room) {
        insert(v, room);
        if (v > top_) top_ = v;
    }

private:
    static constexpr std::size_t kNone = ~std::size_t(0);
    static constexpr std::uint32_t kFull = kChunk - 1;  // gaps per chunk
    static constexpr std::uint64_t kInfBits = 0x7ff0000000000000u;
    static constexpr int kEqual = kBuckets - 1;
    static constexpr int kWords = kRadix / 64;  // of a level's bit set of nonempty buckets
    static_assert(kRadix % 64 == 0 && kDigits * kWords <= 64, "one bit per word in levels_");

    // A bucket's newest chunk c holds its last `fill` gaps (the others are
    // full), in slots c kChunk + 1 .. c kChunk + fill of the array; `next`
    // is the slot after them, 0 for an empty bucket. So next % kChunk == 0
    // says "no room": the newest chunk is full, or there is none.
    struct Bucket {
        std::size_t next;   // c kChunk + 1 + fill, or 0
        std::uint64_t max;  // largest key (0 if empty; not kept for the equal bucket)
    };
    static std::size_t chunk_of(std::size_t next) { return (next - 1) / kChunk; }
    static std::uint32_t fill_of(std::size_t next) { return static_cast<std::uint32_t>((next - 1) % kChunk); }

    template <class Room>
    void take(Room& room) {
        if (bucket_[kEqual].next == 0) {
            const int b = first();
            Bucket& q = bucket_[b];
            // A small bucket gives up its largest gap by a scan, not a
            // spill: the others stay where they are (still in place about
            // the last gap taken, which they do not exceed).
            const std::size_t c = chunk_of(q.next);
            const std::uint32_t fill = fill_of(q.next);
            if (fill <= kScan && link(c) == kNone) {
                double* g = a_ + c * kChunk + 1;
                const double top = from_bits(q.max);  // (gaps >= 0 order as doubles too)
                std::uint32_t at = 0;
                while (g[at] != top) ++at;
                const std::uint32_t rest = fill - 1;
                g[at] = g[rest];
                if (rest == 0) {
                    release(c);
                    q = {0, 0};
                    clear(b);
                } else {
                    double m = g[0];
                    for (std::uint32_t r = 1; r < rest; ++r) m = m < g[r] ? g[r] : m;
                    q = {q.next - 1, bits(m)};
                }
                return;
            }
            spill(b, room);
        }
        Bucket& z = bucket_[kEqual];  // (its gaps are all equal: any may go)
        if (--z.next % kChunk == 1) {  // its newest chunk is now empty
            const std::size_t c = z.next / kChunk, older = link(c);
            release(c);
            z.next = older == kNone ? 0 : (older + 1) * kChunk;  // full, or no chunk
        }
    }

    template <class Room>
    void insert(double v, Room& room) {
        const std::uint64_t k = bits(v), x = k ^ last_;
        int b = kEqual;
        if (x != 0) {
            const int i = static_cast<int>(static_cast<unsigned>(63 - __builtin_clzll(x)) / kBits);
            b = i * kRadix + static_cast<int>((k >> (kBits * i)) & (kRadix - 1));
        }
        Bucket& q = bucket_[b];
        std::size_t next = q.next;
        if (next % kChunk == 0) {  // the newest chunk is full, or there is none
            const std::size_t c = acquire(room);
            set_link(c, next == 0 ? kNone : chunk_of(next));
            if (next == 0 && b != kEqual) {
                levels_ |= std::uint64_t(1) << (b / 64);
                words_[b / 64] |= std::uint64_t(1) << (b % 64);
            }
            next = c * kChunk + 1;
        }
        a_[next] = v;
        q.next = next + 1;
        q.max = k > q.max ? k : q.max;
    }

    // The bucket holding the largest gap when the equal bucket is empty:
    // in the lowest level with a nonempty bucket, its highest word and bit.
    int first() const {
        const int low = __builtin_ctzll(levels_) / kWords * kWords;  // the level's first word
        const std::uint64_t level = (levels_ >> low) & ((std::uint64_t(1) << kWords) - 1);
        const int w = low + 63 - __builtin_clzll(level);
        return w * 64 + (63 - __builtin_clzll(words_[w]));
    }

    // Marks bucket b (not the equal one) empty.
    void clear(int b) {
        const int w = b / 64;
        words_[w] &= ~(std::uint64_t(1) << (b % 64));
        if (words_[w] == 0) levels_ &= ~(std::uint64_t(1) << w);
    }

    static std::uint64_t bits(double v) {
        std::uint64_t k;
        std::memcpy(&k, &v, sizeof k);
        return k;
    }
    static double from_bits(std::uint64_t k) {
        double v;
        std::memcpy(&v, &k, sizeof v);
        return v;
    }
    std::size_t link(std::size_t c) const {
        std::size_t l;
        std::memcpy(&l, a_ + c * kChunk, sizeof l);
        return l;
    }
    void set_link(std::size_t c, std::size_t l) { std::memcpy(a_ + c * kChunk, &l, sizeof l); }

    template <class Room>
    std::size_t acquire(Room& room) {
        if (free_ != kNone) {
            const std::size_t c = free_;
            free_ = link(c);
            return c;
        }
        room(end_ + kChunk);
        end_ += kChunk;
        return end_ / kChunk - 1;
    }
    void release(std::size_t c) {
        set_link(c, free_);
        free_ = c;
    }

    // Empties bucket b (the first nonempty one) into lower digits, around
    // its largest key, which becomes the last one taken.
    template <class Room>
    void spill(int b, Room& room) {
        Bucket& q = bucket_[b];
        last_ = q.max;
        std::size_t c = chunk_of(q.next);
        std::uint32_t fill = fill_of(q.next);
        q = {0, 0};
        clear(b);
        while (c != kNone) {
            const std::size_t next = link(c);
            const double* g = a_ + c * kChunk + 1;
            // The next chunk is anywhere in the array, and at large n out
            // of cache: asked for while this one is spilled (measured: 12%
            // less time per rod at sigma = 3, N = 1e8).
            if (next != kNone)
                for (std::size_t l = 0; l < kChunk; l += 8) __builtin_prefetch(a_ + next * kChunk + l);
            for (std::uint32_t r = 0; r < fill; ++r) insert(g[r], room);
            release(c);
            c = next;
            fill = kFull;
        }
    }

    double* a_ = nullptr;
    std::size_t end_ = 0;
    std::size_t free_ = kNone;
    std::uint64_t levels_ = 0;                      // words_ that are not 0
    std::uint64_t words_[kDigits * kWords] = {};  // bucket b nonempty: bit b % 64 of word b / 64
    std::uint64_t last_ = kInfBits;
    double top_ = -1.0;
    Bucket bucket_[kBuckets];
};

}  // namespace rcpack
