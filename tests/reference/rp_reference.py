#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Naive, independent reference implementation of the rod-packing (RP)
random-close-packing estimate (Farr 2013; Farr & Groot 2009).

Definition: docs/algorithm.md.  Deliberately simple and slow;
Python 3 standard library only.

Usage:
    python3 rp_reference.py table
    python3 rp_reference.py rods SIGMA N            # single lognormal, d43 = 1
    python3 rp_reference.py phi N d43,sigma,vol [d43,sigma,vol ...]
"""

import heapq
import math
import sys

F_GAP = 0.7654          # minimum gap as a fraction of the shorter rod
SQRT2 = math.sqrt(2.0)


def Phi(z):
    """Standard normal CDF."""
    return 0.5 * math.erfc(-z / SQRT2)


def Phic(z):
    """Standard normal upper tail, 1 - Phi(z)."""
    return 0.5 * math.erfc(z / SQRT2)


# ---------------------------------------------------------------------------
# Components and the rod-length distribution
# ---------------------------------------------------------------------------

class Component:
    def __init__(self, d43, sigma, volume):
        d43 = float(d43)
        sigma = float(sigma)
        volume = float(volume)
        if not (d43 > 0 and sigma >= 0 and volume > 0):
            raise ValueError("need d43 > 0, sigma >= 0, volume > 0")
        self.d43 = d43
        self.sigma = sigma
        self.volume = volume
        if sigma == 0.0:
            self.D0 = d43            # monodisperse diameter
            self.d32 = d43
        else:
            self.D0 = d43 * math.exp(-3.5 * sigma * sigma)
            self.d32 = d43 * math.exp(-sigma * sigma)

    def cdf(self, L):
        """F_i(L): surface-weighted rod-length CDF of this component."""
        if L <= 0.0:
            return 0.0
        s = self.sigma
        if s == 0.0:
            D = self.D0
            return (L * L) / (D * D) if L < D else 1.0
        lx = math.log(L / self.D0)
        t = lx / s
        first = Phi(t - 2.0 * s)
        pc = Phic(t)
        second = 0.0 if pc == 0.0 else math.exp(2.0 * lx - 2.0 * s * s) * pc
        return first + second

    def tail(self, L):
        """Q_i(L) = 1 - F_i(L), computed directly."""
        if L <= 0.0:
            return 1.0
        s = self.sigma
        if s == 0.0:
            D = self.D0
            return (D - L) * (D + L) / (D * D) if L < D else 0.0
        lx = math.log(L / self.D0)
        t = lx / s
        first = Phic(t - 2.0 * s)
        pc = Phic(t)
        second = 0.0 if pc == 0.0 else math.exp(2.0 * lx - 2.0 * s * s) * pc
        return first - second


class Mixture:
    def __init__(self, components):
        self.components = list(components)
        if not self.components:
            raise ValueError("empty mixture")
        raw = [c.volume / c.d32 for c in self.components]   # surface shares
        tot = math.fsum(raw)
        self.weights = [r / tot for r in raw]

    def cdf(self, L):
        return math.fsum(w * c.cdf(L) for w, c in zip(self.weights, self.components))

    def tail(self, L):
        return math.fsum(w * c.tail(L) for w, c in zip(self.weights, self.components))


def _bisect(below, lo, hi):
    """below(x) is True for x < root, False for x >= root; below(lo) is True,
    below(hi) is False.  Bisect (first on ln L, then on L) until the midpoint
    coincides with an endpoint in double precision; return that midpoint."""
    # bisection on ln L while the bracket spans more than a factor 2
    while hi > 2.0 * lo:
        mid = math.sqrt(lo) * math.sqrt(hi)
        if not (lo < mid < hi):
            break
        if below(mid):
            lo = mid
        else:
            hi = mid
    # plain bisection on L down to adjacent doubles
    while True:
        mid = lo + 0.5 * (hi - lo)
        if mid <= lo or mid >= hi:
            return mid
        if below(mid):
            lo = mid
        else:
            hi = mid


def quantile(mix, num, den):
    """L with F(L) = num/den (num/den in (0,1)).  For targets above 1/2 solve
    the upper tail Q(L) = (den - num)/den instead."""
    start = max(c.d43 for c in mix.components)
    if 2 * num > den:
        q = (den - num) / den
        below = lambda L: mix.tail(L) > q          # Q decreasing
    else:
        p = num / den
        below = lambda L: mix.cdf(L) < p           # F increasing
    hi = start
    while below(hi):
        hi *= 2.0
    lo = start
    while not below(lo):
        lo *= 0.5
    return _bisect(below, lo, hi)


def rods(mix, N):
    """Eq. 24: L_i = F^-1((2N - 2i + 1)/(2N)), i = 1..N (longest first)."""
    return [quantile(mix, 2 * N - 2 * i + 1, 2 * N) for i in range(1, N + 1)]


# ---------------------------------------------------------------------------
# Packer (docs/algorithm.md section 2)
# ---------------------------------------------------------------------------

def pack(rod_list, f=F_GAP):
    """phi = sum(rods)/line length.  rod_list must be sorted longest first."""
    if not rod_list:
        raise ValueError("no rods")
    for a, b in zip(rod_list, rod_list[1:]):
        if b > a:
            raise ValueError("rods must be non-increasing")
    L1 = rod_list[0]
    increments = [L1 * (1.0 + f)]        # line length = fsum(increments)
    gaps = [-(f * L1)]                   # max-heap via negation
    for L in rod_list[1:]:
        g = -heapq.heappop(gaps)
        need = L * (1.0 + 2.0 * f)
        if g >= need:
            heapq.heappush(gaps, -(f * L))
            heapq.heappush(gaps, -(g - L - f * L))
        else:
            increments.append(need - g)
            heapq.heappush(gaps, -(f * L))
            heapq.heappush(gaps, -(f * L))
    return math.fsum(rod_list) / math.fsum(increments)


def phi_rp(components, N):
    mix = Mixture(components)
    return pack(rods(mix, N))


# ---------------------------------------------------------------------------
# Command line
# ---------------------------------------------------------------------------

def _fmt(x):
    return "%#.15g" % x


def _table():
    single = lambda s: [Component(1.0, s, 1.0)]
    mix2 = lambda sa, sb: [Component(1.0, sa, 0.5), Component(2.0, sb, 0.5)]
    rows = []
    for N in (16000, 64000):
        for s in (0.0, 0.5, 1.0):
            rows.append(("table1 sigma=%g" % s, N, single(s)))
    rows.append(("table2 (a) sigma_a=0 single", 16000, single(0.0)))
    rows.append(("table2 (b) sigma_a=0.3 single", 16000, single(0.3)))
    for tag, (sa, sb) in zip("cdef", [(0, 0), (0.3, 0), (0, 0.3), (0.3, 0.3)]):
        rows.append(("table2 (%s) sigma_a=%g sigma_b=%g R=2 w=0.5" % (tag, sa, sb),
                     16000, mix2(sa, sb)))
    for N in (1, 2, 3):
        rows.append(("small-N sigma=0.5", N, single(0.5)))
    for s in (0.5, 1.0, 2.0, 3.0):
        rows.append(("convergence sigma=%g" % s, 1000, single(s)))
    for label, N, comps in rows:
        print("%-48s N=%-6d phi=%s" % (label, N, _fmt(phi_rp(comps, N))), flush=True)


def main(argv):
    if len(argv) >= 1 and argv[0] == "table" and len(argv) == 1:
        _table()
    elif len(argv) == 3 and argv[0] == "rods":
        sigma, N = float(argv[1]), int(argv[2])
        for L in rods(Mixture([Component(1.0, sigma, 1.0)]), N):
            print(repr(L))
    elif len(argv) >= 3 and argv[0] == "phi":
        N = int(argv[1])
        comps = []
        for spec in argv[2:]:
            d43, sigma, vol = (float(x) for x in spec.split(","))
            comps.append(Component(d43, sigma, vol))
        print(_fmt(phi_rp(comps, N)))
    else:
        sys.stderr.write(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
