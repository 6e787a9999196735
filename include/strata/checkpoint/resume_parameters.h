#pragma once

#include <deal.II/base/parameter_handler.h>
#include <map>
#include <string>

namespace strata::Checkpoint
{
  /** Every parameter as "Subsection/Name" -> value. */
  std::map<std::string, std::string>
  flatten_parameters(const dealii::ParameterHandler &prm);

  /** The flattened parameters as lines "Subsection/Name = value". */
  std::string
  to_text(const std::map<std::string, std::string> &parameters);

  std::map<std::string, std::string>
  from_text(const std::string &text);

  /**
   * Whether a parameter may differ between a checkpoint and the run that
   * resumes it: the output directory (the checkpoint folder may be moved),
   * the end of the run ('Time/End time', 'Time/Maximum number of
   * steps'), output ('Output/...'), checkpoints ('Checkpoints/...') and what
   * to do on nonconvergence. Everything else defines the state or its
   * evolution (mesh, element, materials, boundary conditions, particles,
   * solvers, time step) and must stay.
   */
  bool
  may_change_on_resume(const std::string &path);

  /**
   * "" if a run with @p now may resume a checkpoint written with
   * @p saved, else a message naming the first parameter that differs.
   */
  std::string
  check_resume_parameters(const std::map<std::string, std::string> &saved,
                          const std::map<std::string, std::string> &now);
} // namespace strata::Checkpoint
