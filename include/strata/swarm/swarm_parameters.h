#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/core/prm_reader.h>
#include <strata/fe/stokes_element.h>
#include <strata/swarm/weight_fitting.h>

namespace strata::Swarm
{
  /** Time integration of particle paths. */
  enum class AdvectionScheme
  {
    euler,
    rk2,
    rk4
  };

  /** The velocity of the stages of a particle step in time (Swarm::StageVelocity). */
  enum class AdvectionVelocity
  {
    /** The step's solution, held fixed (the paper's; first order in time). */
    start_of_step,
    /** Extrapolated linearly in time from the last two solves (second
     * order in time). */
    extrapolated
  };

  /** Initial particle positions in each cell. */
  enum class InitialLayout
  {
    regular,
    random
  };

  /** Subsection "Particles". */
  struct SwarmParameters
  {
    /** 0: no particles; the material is taken at Gauss points from the
     * layout. */
    unsigned int  particles_per_cell = 0;
    InitialLayout layout             = InitialLayout::regular;
    unsigned int  seed               = 1;
    WeightScheme  weights            = WeightScheme::linear;
    /** Total degree of the per-cell fit of the particles' coefficients
     * integrated at Gauss points (0: none; doc/method.md section 3.6). */
    unsigned int reconstruction_degree = 0;
    /** The weights of cells whose particles carry more than one material:
     * with a reconstruction, the element's moments if they are more than
     * those of 'weights'; otherwise 'weights'. */
    WeightScheme mixed_weights = WeightScheme::linear;
    /** The maximum per cell of the cells that fit mixed_weights, where
     * those differ from 'weights' (max_per_cell: that of the others). */
    unsigned int max_per_mixed_cell = 0;
    unsigned int min_per_cell       = 0;
    unsigned int max_per_cell       = 0;
    /** How many of a new particle's nearest particles vote on its
     * material (1: it copies the nearest; fill_donor). */
    unsigned int fill_voters = 1;
    /** Principal stretch of a particle's local volume beyond which it is
     * split in two; 0: no splitting (and no deformation stored). */
    double            split_stretch      = 0;
    AdvectionScheme   advection          = AdvectionScheme::rk2;
    AdvectionVelocity advection_velocity = AdvectionVelocity::start_of_step;
    /** Steps between repartitionings that balance particles (0: never). */
    unsigned int repartition_interval = 10;
    /** Cost of one particle relative to one cell, for load balancing. */
    double particle_cost = 0.05;
    /** A benchmark aid: time deal.II's plain Euler step and sort on a copy
     * of the particles every step (Swarm::time_plain_step). */
    bool measure_floor = false;

    bool
    enabled() const
    {
      return particles_per_cell > 0;
    }

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Parse and resolve the automatic choices for @p element and @p dim;
     * @p newton: the nonlinear scheme assembles Newton's tangent at the
     * particles (no automatic coefficient reconstruction). */
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const Core::PrmReader    &reader,
                     FE::StokesElement         element,
                     unsigned int              dim,
                     bool                      newton);
  };
} // namespace strata::Swarm
