#include <strata/output/output_parameters.h>

namespace strata::Output
{
  void
  OutputParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Interval",
                      "1",
                      dealii::Patterns::Integer(1),
                      "Write the fields every this many time steps; the first "
                      "and the last step are always written. statistics.csv "
                      "gets a row every step regardless.");
    prm.declare_entry("Write fields",
                      "true",
                      dealii::Patterns::Bool(),
                      "Write VTU/PVTU files with a PVD index (fields/ in the "
                      "output directory) for ParaView.");
    prm.leave_subsection();
  }

  void
  OutputParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    interval     = prm.get_integer("Interval");
    write_fields = prm.get_bool("Write fields");
    prm.leave_subsection();
  }
} // namespace strata::Output
