#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/checkpoint/checkpoint_parameters.h>
#include <strata/core/prm_reader.h>
#include <strata/core/run_parameters.h>
#include <strata/energy/temperature_parameters.h>
#include <strata/fe/stokes_element.h>
#include <strata/mesh/adaptivity.h>
#include <strata/mesh/free_surface_parameters.h>
#include <strata/output/output_parameters.h>
#include <strata/postprocess/postprocess_parameters.h>
#include <strata/scenes/scene.h>
#include <strata/stokes/nonlinear_parameters.h>
#include <strata/stokes/solver_parameters.h>
#include <strata/swarm/swarm_parameters.h>

namespace strata
{
  /**
   * Every parameter of a run: the registry that declares each module's
   * subsection and parses it after the file has been read.
   */
  struct Parameters
  {
    Core::RunParameters                run;
    FE::ElementParameters              element;
    Scenes::SceneParameters            scene;
    Swarm::SwarmParameters             swarm;
    Energy::TemperatureParameters      temperature;
    Stokes::SolverParameters           solver;
    Stokes::NonlinearParameters        nonlinear;
    Output::OutputParameters           output;
    Postprocess::PostprocessParameters postprocess;
    Checkpoint::CheckpointParameters   checkpoint;
    Mesh::AdaptivityParameters         adaptivity;
    Mesh::FreeSurfaceParameters        free_surface;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Parse all subsections and check their combinations. */
    void
    parse_parameters(dealii::ParameterHandler &prm, const Core::PrmReader &reader);
  };
} // namespace strata
