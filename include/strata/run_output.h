#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/checkpoint/checkpoint_store.h>
#include <strata/core/prm_reader.h>
#include <strata/parameters.h>

namespace strata
{
  /**
   * Before anything is computed: refuse a new run in an output directory
   * that holds another run's checkpoints (not when @p resuming); check that
   * every path the run will write can be written (an InputError naming
   * 'Output directory' and the path; @p tracers: tracers.csv is one); write
   * parameters.prm from @p resolved. A resumed run calls it only once its
   * checkpoint is accepted. Collective.
   */
  void
  prepare_output(const Parameters                  &parameters,
                 const Core::PrmReader             &reader,
                 const dealii::ParameterHandler    &resolved,
                 const Checkpoint::CheckpointStore &checkpoints,
                 bool                               tracers,
                 bool                               resuming,
                 MPI_Comm                           comm);
} // namespace strata
