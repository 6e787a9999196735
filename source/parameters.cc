#include <strata/core/named_list.h>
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
    Energy::TemperatureParameters::declare_parameters(prm);
    Scenes::TimedChangesParameters::declare_parameters(prm);
    Stokes::SolverParameters::declare_parameters(prm);
    Stokes::NonlinearParameters::declare_parameters(prm);
    Output::OutputParameters::declare_parameters(prm);
    Postprocess::PostprocessParameters::declare_parameters(prm);
    Checkpoint::CheckpointParameters::declare_parameters(prm);
    Mesh::AdaptivityParameters::declare_parameters(prm);
    Mesh::FreeSurfaceParameters::declare_parameters(prm);
  }

  void
  Parameters::parse_parameters(dealii::ParameterHandler &prm, const Core::PrmReader &reader)
  {
    run.parse_parameters(prm, reader);
    const unsigned int dim = run.dimension;
    scene.box.parse_parameters(prm, reader, dim);
    element.parse_parameters(prm);
    nonlinear.parse_parameters(prm, reader);
    swarm.parse_parameters(prm,
                           reader,
                           element.element,
                           dim,
                           nonlinear.scheme != Stokes::NonlinearScheme::picard);
    scene.materials.parse_parameters(prm, reader, dim);
    scene.timed.parse_parameters(prm, reader, scene.materials);
    scene.boundary.parse_parameters(prm, reader, dim);
    scene.gravity.parse_parameters(prm);
    scene.benchmark.parse_parameters(prm, reader);
    solver.parse_parameters(prm, reader);
    solver.resolve(element.element, reader);

    // Viscoelastic laws need an elastic time step before the first solve.
    const auto &m = scene.materials;
    if (m.any_elastic() && !scene.benchmark.defines_scene() && m.elastic_time_step == 0 &&
        run.fixed_time_step == 0)
      Core::throw_input_error(reader,
                              "Materials/Elastic time step",
                              "is 0 (follow the advection step), but the advection step "
                              "comes from the Courant condition, known only after the "
                              "first solve; elastic materials need 'Materials/Elastic "
                              "time step' or 'Time/Fixed time step'");
    if ((m.any_elastic() || m.any_plastic()) && !scene.benchmark.defines_scene() &&
        !swarm.enabled())
      Core::throw_input_error(reader,
                              "Particles/Particles per cell",
                              "is 0, but elastic and plastic materials keep their stress "
                              "and plastic strain on particles; set it (e.g. 16)");
    // Particles are the integration points: a step that carries them past
    // more than one cell skips cells, and the stress history and the
    // population control see a motion the velocity of one cell cannot
    // describe.
    if (swarm.enabled() && run.courant_number > 1)
      Core::throw_input_error(reader,
                              "Time/Courant number",
                              "is " + Core::format_number(run.courant_number) +
                                ", but with particles at most 1 is allowed (a step would "
                                "carry them across more than one cell; 0.5 is the default)");
    if (nonlinear.scheme != Stokes::NonlinearScheme::picard &&
        m.averaging != Rheology::Averaging::none)
      Core::throw_input_error(reader,
                              "Nonlinear solver/Scheme",
                              "is Newton, whose tangent is that of each point's law, but "
                              "'Materials/Viscosity averaging' averages the viscosity over "
                              "each cell; set the averaging to none or the scheme to picard");
    if (nonlinear.scheme != Stokes::NonlinearScheme::picard && swarm.enabled() &&
        swarm.reconstruction_degree > 0)
      Core::throw_input_error(reader,
                              "Nonlinear solver/Scheme",
                              "is Newton, whose tangent is assembled at the particles alone, "
                              "but 'Particles/Coefficient reconstruction' integrates part of "
                              "the viscous block at Gauss points; set the reconstruction to "
                              "none or the scheme to picard");
    temperature.parse_parameters(prm, reader, dim);
    if (swarm.enabled() && swarm.advection_velocity == Swarm::AdvectionVelocity::extrapolated)
    {
      if (swarm.advection == Swarm::AdvectionScheme::euler)
        Core::throw_input_error(reader,
                                "Particles/Advection velocity",
                                "is extrapolated, but the Euler scheme has only the stage at "
                                "the start of the step, where nothing is extrapolated; set "
                                "'Particles/Advection scheme' to RK2 or RK4");
      if (temperature.enabled && temperature.coupling_iterations > 1)
        Core::throw_input_error(reader,
                                "Particles/Advection velocity",
                                "is extrapolated from the last two solves, but with "
                                "'Temperature/Coupling iterations' above 1 a step's solve "
                                "starts from the coupling's velocity of the step's end; use "
                                "one or the other");
    }
    for (const double b : m.temperature_factor)
      if (b != 0 && !temperature.enabled)
        Core::throw_input_error(reader,
                                "Materials/Temperature factor",
                                "makes a viscosity depend on temperature, but the scene has "
                                "none; set 'Temperature/Model temperature = true'");
    if (const std::string path = m.creep_parameter_using_temperature();
        !path.empty() && !temperature.enabled)
      Core::throw_input_error(reader,
                              path,
                              "makes a creep law depend on temperature (exp((E + p V) / "
                              "(n R T))), but the scene has none; set 'Temperature/Model "
                              "temperature = true'");
    scene.materials.scale_temperature = temperature.reference_temperature;
    if (const std::string path = m.expression_using("T"); !path.empty() && !temperature.enabled)
      Core::throw_input_error(reader,
                              path,
                              "is an expression of the temperature T, but the scene has "
                              "none; set 'Temperature/Model temperature = true'");
    if (temperature.thermal_expansion != 0 && !temperature.enabled)
      Core::throw_input_error(reader,
                              "Temperature/Thermal expansion",
                              "is set, but 'Temperature/Model temperature' is false");
    output.parse_parameters(prm);
    postprocess.parse_parameters(prm, reader, dim);
    checkpoint.parse_parameters(prm, reader);
    adaptivity.parse_parameters(prm, reader, scene.box.global_refinement);
    free_surface.parse_parameters(prm, reader);
    bool any_free_surface = false;
    for (const auto kind : scene.boundary.kind)
      any_free_surface = any_free_surface || kind == FE::BoundaryKind::free_surface;
    if (!any_free_surface)
      for (const char *key : {"Surface motion",
                              "Stabilisation theta",
                              "Initial topography",
                              "Topography diffusivity",
                              "Surface load"})
        if (const std::string path = std::string("Free surface/") + key; reader.is_changed(path))
          Core::throw_input_error(reader,
                                  path,
                                  "is set, but no face of 'Boundary conditions' is a free "
                                  "surface (set 'Top = free surface')");
    if (any_free_surface)
    {
      // Side faces that move stretch the box under the surface; a bottom
      // that moves would move the box in the surface's direction.
      if (scene.boundary.kind[2 * (dim - 1)] == FE::BoundaryKind::normal_velocity)
        Core::throw_input_error(reader,
                                "Boundary conditions/Bottom",
                                "is 'normal velocity' under a free surface; Strata moves the "
                                "side faces under a free surface, not the bottom");
    }
    if (adaptivity.enabled())
    {
      if (adaptivity.uses(Mesh::RefinementCriterion::temperature) && !temperature.enabled)
        Core::throw_input_error(reader,
                                "Adaptivity/Criteria",
                                "has 'temperature', but the scene has none; set "
                                "'Temperature/Model temperature = true'");
      if (adaptivity.uses(Mesh::RefinementCriterion::material_interface) && m.names.size() < 2 &&
          !scene.benchmark.defines_scene())
        Core::throw_input_error(reader,
                                "Adaptivity/Criteria",
                                "has 'material interface', but 'Materials/Names' has one "
                                "material only");
    }
    // Q1-P0 is poor next to hanging faces (doc/adaptivity.md, "Q1-P0 and
    // hanging nodes"): said, not refused, since where the flow is smooth
    // across the level changes it agrees with the uniform mesh.
    if (element.element == FE::StokesElement::q1_p0 &&
        (adaptivity.enabled() || !scene.box.refinement_regions.empty()))
      reader.warn("Discretization/Stokes element",
                  "is Q1-P0 on a mesh with hanging nodes (" +
                    std::string(adaptivity.enabled() ? "Adaptivity" :
                                                       "Geometry/Refinement regions") +
                    "), where its P0 pressure is poorly controlled: measured, the SolKz "
                    "pressure error twice that of the coarser uniform mesh, a sinking block "
                    "14% and a 3D sinking sphere 2.4 to 2.7 times too fast (doc/adaptivity.md); "
                    "Q2-P1disc has no such error. Compare with a uniform mesh before trusting "
                    "the result");
  }
} // namespace strata
