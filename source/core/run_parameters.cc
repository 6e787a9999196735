#include <strata/core/run_parameters.h>

namespace strata::Core
{
  void
  RunParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.declare_entry("Dimension",
                      "2",
                      Integer(2, 3),
                      "Space dimension of the scene: 2 or 3. The same scene "
                      "description serves both; vectors given per coordinate "
                      "must then have this many entries.");
    prm.declare_entry("Output directory",
                      "output",
                      dealii::Patterns::FileName(dealii::Patterns::FileName::output),
                      "Folder for the fields (VTU/PVTU/PVD), statistics.csv "
                      "and the resolved parameters of the run. Created if "
                      "missing; relative to the working directory.");

    prm.enter_subsection("Time");
    {
      prm.declare_entry("End time",
                        "0",
                        Double(0),
                        "Model time at which the run stops, in the time unit "
                        "of the scene (s for dimensional scenes). With 0, the "
                        "run solves once at t = 0 unless 'Maximum number of "
                        "steps' asks for more.");
      prm.declare_entry("Maximum number of steps",
                        "0",
                        Integer(0),
                        "The run stops after this many time steps (the solve "
                        "at t = 0 is step 0). 0: no limit other than the end "
                        "time.");
      prm.declare_entry("Courant number",
                        "0.5",
                        Double(0),
                        "Time step as a fraction of the time the fastest "
                        "point needs to cross its cell: dt = C min_K h_K / "
                        "max|u|_K (dimensionless). At most 1 with particles. "
                        "Without particles larger values are allowed (the "
                        "temperature step is implicit), but no step carries the "
                        "fastest point more than a quarter of the box's shortest "
                        "side: longer steps are capped and counted in "
                        "statistics.csv ('capped_time_steps').");
      prm.declare_entry("Fixed time step",
                        "0",
                        Double(0),
                        "A constant time step in scene time units, used "
                        "instead of the Courant condition. 0: use the Courant "
                        "condition. Capped, with a note, where it would carry "
                        "particles across more than one cell or the fastest point "
                        "more than a quarter of the box (see 'Courant number').");
      prm.declare_entry("Maximum time step",
                        "0",
                        Double(0),
                        "Upper bound on the Courant time step, in scene time "
                        "units. 0: no bound.");
      prm.declare_entry("Steady state tolerance",
                        "0",
                        Double(0),
                        "Stop before 'End time' once the flow is steady: when the "
                        "mean relative rate of change of vrms (and of the "
                        "Nusselt number, with a temperature field), "
                        "|d ln(q)/dt|, over a window of the last 10 steps or "
                        "more and at least the last 5% of the time run is below "
                        "this value (1/time unit): a slow oscillation is not "
                        "taken for a steady state, solver noise from step to "
                        "step does not prevent one. 0: run to the end.");
    }
    prm.leave_subsection();
  }

  void
  RunParameters::parse_parameters(dealii::ParameterHandler &prm, const PrmReader &reader)
  {
    dimension        = prm.get_integer("Dimension");
    output_directory = prm.get("Output directory");
    if (output_directory.empty())
      throw_input_error(reader, "Output directory", "must not be empty");

    prm.enter_subsection("Time");
    end_time         = prm.get_double("End time");
    max_steps        = prm.get_integer("Maximum number of steps");
    courant_number   = prm.get_double("Courant number");
    fixed_time_step  = prm.get_double("Fixed time step");
    max_time_step    = prm.get_double("Maximum time step");
    steady_tolerance = prm.get_double("Steady state tolerance");
    prm.leave_subsection();

    if (end_time > 0 && fixed_time_step == 0 && courant_number == 0)
      throw_input_error(reader,
                        "Time/Courant number",
                        "is 0 and no 'Fixed time step' is given, so time "
                        "cannot advance towards 'End time'");
  }
} // namespace strata::Core
