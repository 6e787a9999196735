// Postprocessor: one line per step on standard output (rank 0).

#include <iomanip>
#include <sstream>
#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class ProgressLine : public Postprocessor<dim>
    {
    public:
      explicit ProgressLine(const Sources<dim> &sources)
          : sources(sources)
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &) override
      {
        const auto        &report = *state.report;
        std::ostringstream line;
        line << "step " << std::setw(4) << state.step << "  t " << std::setw(10)
             << std::setprecision(4) << state.time << "  dt " << std::setw(10) << state.dt
             << "  solver " << std::setw(3) << report.outer_total << " (" << report.inner_total
             << " inner, residual " << std::setprecision(2) << std::scientific
             << report.linear.relative_residual << std::defaultfloat << ")";
        if (sources.scene->material_model->is_nonlinear())
          line << "  nonlinear " << report.nonlinear_iterations;
        line << "  vrms " << std::setprecision(5) << state.velocity->vrms << "  wall " << std::fixed
             << std::setprecision(1) << *sources.wall_offset + sources.wall_clock->wall_time()
             << " s" << std::defaultfloat;
        *sources.out << line.str() << std::endl;
      }

    private:
      const Sources<dim> sources;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_progress_line(const Sources<dim> &sources)
  {
    return std::make_unique<ProgressLine<dim>>(sources);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_progress_line<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_progress_line<3>(const Sources<3> &);
} // namespace strata::Postprocess
