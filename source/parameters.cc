#include <strata/parameters.h>

namespace strata
{
  void
  Parameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    Core::RunParameters::declare_parameters(prm);
    Mesh::BoxParameters::declare_parameters(prm);
    FE::ElementParameters::declare_parameters(prm);
    Rheology::MaterialParameters::declare_parameters(prm);
    Scenes::BoundaryParameters::declare_parameters(prm);
    Scenes::GravityParameters::declare_parameters(prm);
    Scenes::BenchmarkParameters::declare_parameters(prm);
    Swarm::SwarmParameters::declare_parameters(prm);
    Stokes::SolverParameters::declare_parameters(prm);
    Output::OutputParameters::declare_parameters(prm);
    Postprocess::PostprocessParameters::declare_parameters(prm);
  }

  void
  Parameters::parse_parameters(dealii::ParameterHandler &prm,
                               const Core::PrmReader    &reader)
  {
    run.parse_parameters(prm, reader);
    const unsigned int dim = run.dimension;
    scene.box.parse_parameters(prm, reader, dim);
    element.parse_parameters(prm);
    swarm.parse_parameters(prm, reader, element.element, dim);
    scene.materials.parse_parameters(prm, reader);
    scene.boundary.parse_parameters(prm, reader, dim);
    scene.gravity.parse_parameters(prm);
    scene.benchmark.parse_parameters(prm, reader);
    solver.parse_parameters(prm, reader);
    solver.resolve(element.element, reader);
    output.parse_parameters(prm);
    postprocess.parse_parameters(prm, reader);
  }
} // namespace strata
