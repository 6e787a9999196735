// Postprocessor: where the time of a step went, and the peak memory
// (statistics.csv).

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class TimingColumns : public Postprocessor<dim>
    {
    public:
      TimingColumns(const dealii::Timer &wall_clock,
                    const double        &wall_offset,
                    const double        &setup_seconds,
                    MPI_Comm             comm)
          : wall_clock(wall_clock)
          , wall_offset(wall_offset)
          , setup_seconds(setup_seconds)
          , comm(comm)
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &s) override
      {
        if (state.step == 0)
          s.set("setup_seconds", setup_seconds);
        s.set("assembly_seconds", state.report->assembly_seconds);
        s.set("preconditioner_seconds", state.report->linear.setup_seconds);
        // 1 where the matrix and its AMG were those of the step before.
        s.set("matrix_reused", state.report->linear.preconditioner_reused ? 1 : 0);
        s.set("solve_seconds", state.report->linear.solve_seconds);
        s.set("wall_seconds", wall_offset + wall_clock.wall_time());
        dealii::Utilities::System::MemoryStats memory;
        dealii::Utilities::System::get_memory_stats(memory);
        s.set("peak_memory_MB", dealii::Utilities::MPI::max(memory.VmHWM / 1024., comm));
      }

    private:
      const dealii::Timer &wall_clock;
      const double        &wall_offset;
      const double        &setup_seconds;
      const MPI_Comm       comm;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_timing_columns(const Sources<dim> &sources)
  {
    return std::make_unique<TimingColumns<dim>>(*sources.wall_clock,
                                                *sources.wall_offset,
                                                *sources.setup_seconds,
                                                sources.comm);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_timing_columns<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_timing_columns<3>(const Sources<3> &);
} // namespace strata::Postprocess
