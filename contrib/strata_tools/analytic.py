"""Published and analytic answers that the tests and the studies compare
Strata with (doc/energy.md, doc/extension.md).

  BLANKENBACH                 Nu, Vrms, q1, q2 of Blankenbach et al. (1989), 1a, 1b, 1c, 2a
  extension_prediction(...)   the extension scene's elastic loading tau(t)
"""

import math

# Blankenbach et al. (1989, Geophys. J. Int. 98), cases 1a, 1b and 1c
# (isoviscous, Ra = 1e4, 1e5, 1e6) and 2a at steady state: the published values.
BLANKENBACH = {
    "1a": {"nusselt": 4.884409, "vrms": 42.864947, "q1": 8.059384, "q2": 0.588810},
    "1b": {"nusselt": 10.534095, "vrms": 193.21454, "q1": 19.079440, "q2": 0.722751},
    "1c": {"nusselt": 21.972465, "vrms": 833.98977, "q1": 45.964416, "q2": 0.877110},
    # Temperature-dependent viscosity exp(-ln(1000) T), Ra = 1e4 at T = 0.
    "2a": {"nusselt": 10.0660, "vrms": 480.4334, "q1": 17.53136, "q2": 1.00851},
}


def extension_prediction(t_end, mu, eta, v, length0, n=200000):
    """The stress invariant of the extension scene before yield as a
    function of time: the layer stretches uniformly at v / L(t), L(t) =
    length0 + v t, and d tau / dt = 2 mu v / L(t) - (mu / eta) tau,
    tau(0) = 0, integrated on n steps up to @p t_end (midpoint rule of the
    ODE's exact propagator)."""
    h = t_end / n
    taus, tau = [0.0], 0.0
    decay = math.exp(-mu / eta * h)
    for i in range(n):
        tm = (i + 0.5) * h
        rate = 2 * mu * v / (length0 + v * tm)
        tau = tau * decay + rate * h * math.exp(-mu / eta * 0.5 * h)
        taus.append(tau)
    return lambda t: taus[min(n, int(round(t / h)))]
