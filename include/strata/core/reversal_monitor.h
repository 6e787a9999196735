#pragma once

namespace strata::Core
{
  /**
   * Watches a quantity that a step changes by a vector d_n for the mark of
   * an explicit coupling that overshoots: d_n reverses direction and grows
   * at every step (the sloshing of a free surface whose load lags behind
   * it, Kaus et al. 2010; the stored elastic stress of a stiff layer in a
   * far weaker matrix, doc/extension.md). A physical motion does not
   * reverse at every step; a stable, over-stepped one reverses and decays.
   *
   * observe() takes the dot product of d_n with d_{n-1} and their norms;
   * a step counts when the cosine of their angle is below -1/2, |d_n| >
   * |d_{n-1}| and |d_n| is above @p significance (changes at the level of
   * solver noise do not count); unstable() after @p steps successive ones.
   */
  class ReversalMonitor
  {
  public:
    explicit ReversalMonitor(double significance = 0, unsigned int steps = 3)
        : significance(significance)
        , required(steps)
    {
    }

    /** One step: (d_n . d_{n-1}, |d_n|, |d_{n-1}|). */
    void
    observe(double dot, double norm, double last_norm);

    /** No previous change (a mesh change, a jump of the velocity). */
    void
    reset()
    {
      count = 0;
    }

    bool
    unstable() const
    {
      return count >= required;
    }

    unsigned int
    reversals() const
    {
      return count;
    }

  private:
    double       significance;
    unsigned int required;
    unsigned int count = 0;
  };
} // namespace strata::Core
