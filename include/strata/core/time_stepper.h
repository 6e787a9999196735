#pragma once

#include <deal.II/base/numbers.h>
#include <functional>
#include <strata/core/run_parameters.h>
#include <strata/core/state_visitor.h>
#include <string>
#include <vector>

namespace strata::Core
{
  /**
   * The length of each time step and when the run ends (doc/method.md,
   * time stepping): the Courant condition or a fixed step, bounded by
   * - the largest step, and with particles one cell per step (a fixed step
   *   that would carry them further is cut to the Courant number 1);
   * - a quarter of the box's shortest side for the fastest point (flow and
   *   temperature are coupled explicitly, one Stokes solve per step), the
   *   whole side with the iterated coupling (iterate_coupling()), and after
   *   a step whose coupling did not converge, half of that step's share
   *   (coupling_failed());
   * - the elastic time step dte (the stored stress advances by dt/dte of an
   *   elastic step);
   * - the times of timed changes, which steps land on, and the end time.
   * The caps are counted and announced once. The speeds come from the
   * last converged solve only: after a solve that did not converge, the
   * step is taken from the last converged velocity (and without one the
   * run stops).
   *
   * Pure logic without a mesh, unit-tested in tests/unit/time_stepper.cc.
   */
  class TimeStepper
  {
  public:
    /**
     * @p particles: whether particles move with the flow; @p elastic_time_step
     * the dte of elastic materials (0: none); @p change_times the times of
     * the timed changes, in order; @p note prints a message (rank 0).
     */
    TimeStepper(const RunParameters                     &parameters,
                bool                                     particles,
                double                                   elastic_time_step,
                std::vector<double>                      change_times,
                std::function<void(const std::string &)> note);

    /**
     * The speeds of the solve of @p step: the shortest time for the flow to
     * cross a cell and the largest speed; ignored when @p converged is
     * false (a solve that did not converge).
     */
    void
    observe(unsigned int step, double crossing_time, double max_speed, bool converged);

    /**
     * The step from @p time, for a box whose shortest side is
     * @p shortest_side. Throws a RunError if the last solve did not
     * converge and no earlier one did, without a fixed step, and if the
     * step is zero before 'End time'.
     */
    double
    next(double time, double shortest_side);

    /** Flow and temperature are iterated to their fixed point within each
     * step: a step may carry the fastest point across the box's shortest
     * side, not only a quarter of it. */
    void
    iterate_coupling()
    {
      iterated     = true;
      box_fraction = 1;
    }

    /** The coupling iterations of the step @p dt from @p time did not
     * converge: the next steps carry the fastest point at most half as far
     * as that one did (announced; they grow back with coupling_converged()).
     * Throws a RunError once that is below 1e-6 of the box's side
     * @p shortest_side. */
    void
    coupling_failed(double time, double dt, double shortest_side);

    /** The coupling iterations of a step converged: the share of the box
     * a step may carry grows by 1.2 again, up to the whole side. */
    void
    coupling_converged();

    /** Whether flow and temperature are iterated within each step. */
    bool
    coupling_iterated() const
    {
      return iterated;
    }

    /** Steps repeated because their coupling iterations did not converge. */
    unsigned int
    n_coupling_retries() const
    {
      return coupling_retries;
    }

    /** The most of the box's shortest side that a step may carry the
     * fastest point. */
    double
    largest_box_fraction() const
    {
      return box_fraction;
    }

    /** Whether the run ends with the solve of @p step at @p time: the
     * step count or the end time is reached (without either limit, the run
     * is one solve). */
    bool
    finished(unsigned int step, double time) const;

    /** The indices of the timed changes due at @p time that were not yet
     * applied (in order); marks them applied. */
    std::vector<unsigned int>
    due_changes(double time);

    /** The number of timed changes applied so far. */
    unsigned int
    n_applied_changes() const
    {
      return next_change;
    }

    /** Steps whose length was capped so far. */
    unsigned int
    n_capped_steps() const
    {
      return capped_steps;
    }

    /** Visit the state a checkpoint keeps. */
    void
    visit_state(StateVisitor &visitor);

  private:
    const RunParameters                      parameters;
    const bool                               particles;
    const double                             elastic_time_step;
    const std::vector<double>                change_times;
    std::function<void(const std::string &)> note;

    /** The speeds of the last converged solve and its step. */
    double       last_crossing_time = 0;
    double       last_max_speed     = 0;
    unsigned int last_speed_step    = dealii::numbers::invalid_unsigned_int;
    unsigned int observed_step      = 0;
    /** Whether the last solve did not converge. */
    bool         last_failed  = false;
    unsigned int capped_steps = 0;
    unsigned int next_change  = 0;
    /** The most of the box's shortest side a step carries the fastest
     * point (a quarter with the explicit coupling). */
    double       box_fraction     = 0.25;
    bool         iterated         = false;
    unsigned int coupling_retries = 0;
  };
} // namespace strata::Core
