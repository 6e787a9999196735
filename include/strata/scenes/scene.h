#pragma once

#include <deal.II/base/function.h>
#include <deal.II/base/tensor.h>
#include <functional>
#include <memory>
#include <strata/core/prm_reader.h>
#include <strata/fe/velocity_boundary.h>
#include <strata/mesh/box.h>
#include <strata/rheology/material_model.h>
#include <strata/rheology/material_parameters.h>
#include <strata/scenes/benchmark.h>
#include <strata/scenes/boundary_parameters.h>
#include <strata/scenes/material_layout.h>
#include <strata/scenes/timed_changes.h>
#include <strata/swarm/particle_set.h>
#include <strata/swarm/property_layout.h>
#include <string>
#include <vector>

namespace strata::Scenes
{
  /**
   * What a run simulates: the materials and their law, the initial layout,
   * the boundary conditions, gravity, and, for a benchmark, the exact
   * solution. Built from the prm (or from a built-in benchmark) by
   * make_scene(); the solver modules see only the pieces.
   */
  template <int dim>
  struct Scene
  {
    std::string                                             benchmark_name = "none";
    std::vector<std::string>                                material_names;
    std::unique_ptr<Rheology::MaterialModel<dim>>           material_model;
    std::function<unsigned int(const dealii::Point<dim> &)> material_at;
    FE::VelocityBoundary<dim>                               boundary;
    dealii::Tensor<1, dim>                                  gravity;
    /** Exact (u, p) of a benchmark, nullptr otherwise. */
    const dealii::Function<dim> *exact_solution = nullptr;
    /** A representative viscosity (Pa s), for scaling. */
    double reference_viscosity = 1;
    /** Extra refinement levels of the initial mesh at a point (from
     * "Geometry/Refinement regions"; empty without regions). */
    std::function<unsigned int(const dealii::Point<dim> &)> refinement_levels;
    /** Sets the history (initial stress) of a new particle. */
    typename Swarm::ParticleSet<dim>::Initializer initial_history;

    // Owners of what the members above refer to.
    std::unique_ptr<Benchmark<dim>>                           benchmark;
    std::unique_ptr<MaterialLayout<dim>>                      layout;
    std::vector<std::unique_ptr<dealii::FunctionParser<dim>>> initial_stress;
    /** 'Benchmark/Exact solution' (dim + 1 components), or nullptr. */
    std::unique_ptr<dealii::FunctionParser<dim>>              exact_expression;
    std::vector<std::unique_ptr<dealii::FunctionParser<dim>>> refinement_conditions;
  };

  /** The parameters a scene is built from. */
  struct SceneParameters
  {
    Mesh::BoxParameters          box;
    Rheology::MaterialParameters materials;
    BoundaryParameters           boundary;
    GravityParameters            gravity;
    BenchmarkParameters          benchmark;
    TimedChangesParameters       timed;
  };

  /**
   * The history fields the scene's physics needs on each particle (name,
   * number of values, component names): the stress of elastic materials
   * (components xx, yy, xy, ...), the plastic strain and yield flag of
   * plastic ones.
   */
  std::vector<Swarm::PropertyField>
  history_fields(const SceneParameters &parameters, unsigned int dim);

  /** The composite material law of @p materials, with its history in
   * @p properties (nullptr without particles). */
  template <int dim>
  std::unique_ptr<Rheology::MaterialModel<dim>>
  make_material_model(const Rheology::MaterialParameters &materials,
                      const Swarm::PropertyLayout        *properties);

  /**
   * Build the scene; its material law finds its history in @p properties
   * (the particles' layout, or nullptr without particles). With a
   * benchmark, refuses (InputError) explicit settings that the benchmark
   * defines itself: box size, materials, boundary conditions and gravity.
   */
  template <int dim>
  Scene<dim>
  make_scene(const SceneParameters       &parameters,
             const Core::PrmReader       &reader,
             const Swarm::PropertyLayout *properties);
} // namespace strata::Scenes
