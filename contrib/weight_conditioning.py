#!/usr/bin/env python3
"""Condition number of the moment matrix A^T A of the particle weight fit
(doc/method.md section 3.2) with monomials in (x - c) / diameter, as Strata
used before, against the Legendre products on [-1, 1]^dim it uses now, for
the bicubic and reduced-bicubic sets, regular and random particles in a
square or cube. Prints one line per case.

  /usr/bin/python3 contrib/weight_conditioning.py
"""

import itertools

import numpy as np
from numpy.polynomial import legendre


def needed_by_q2(a):
    """Q2, or x_j (or 1) times a monomial of a derivative of Q2."""
    d = len(a)
    if all(x <= 2 for x in a):
        return True
    for i in range(d):
        for j in range(d + 1):
            psi = list(a)
            if j < d:
                if psi[j] == 0:
                    continue
                psi[j] -= 1
            if all(psi[k] <= (1 if k == i else 2) for k in range(d)):
                return True
    return False


def main():
    rng = np.random.default_rng(1)
    print("dim particles scheme layout moments cond(monomials) cond(Legendre)")
    for dim, n in [(2, 16), (3, 64)]:
        q3 = list(itertools.product(range(4), repeat=dim))
        for name, exponents in [("reduced-bicubic", [a for a in q3 if needed_by_q2(a)]),
                                ("bicubic", q3)]:
            for layout in ["regular", "random"]:
                if layout == "regular":
                    k = round(n ** (1 / dim))
                    g = (np.arange(k) + 0.5) / k - 0.5
                    x = np.array(list(itertools.product(g, repeat=dim)))
                else:
                    x = rng.random((n, dim)) - 0.5
                # Unit cell: diameter sqrt(dim); [-1, 1] is 2 x.
                mono = np.array([[np.prod([(p[d] / np.sqrt(dim)) ** a[d] for d in range(dim)])
                                  for a in exponents] for p in x])
                leg = np.array([[np.prod([legendre.legval(2 * p[d], [0] * a[d] + [1])
                                          for d in range(dim)]) for a in exponents] for p in x])
                print("%d %d %s %s %d %.1e %.1e" % (dim, n, name, layout, len(exponents),
                                                   np.linalg.cond(mono.T @ mono),
                                                   np.linalg.cond(leg.T @ leg)))


if __name__ == "__main__":
    main()
