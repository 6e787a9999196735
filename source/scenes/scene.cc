#include <algorithm>
#include <cmath>
#include <limits>
#include <strata/core/component_names.h>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/rheology/composite_materials.h>
#include <strata/rheology/property_expression.h>
#include <strata/scenes/scene.h>

namespace strata::Scenes
{
  namespace
  {
    /** "xx; yy; xy" in 2D, as the 'Initial stress' expressions are given. */
    std::string
    join_components(const unsigned int dim)
    {
      std::string out;
      for (const auto &c : Core::symmetric_tensor_components(dim))
        out += (out.empty() ? "" : "; ") + c;
      return out;
    }

    /** A benchmark's own definitions must not be overridden silently. */
    void
    refuse_overrides(const std::string &benchmark, const Core::PrmReader &reader)
    {
      for (const std::string prefix : {"Materials/", "Boundary conditions/", "Gravity/"})
      {
        const auto set = reader.set_paths_under(prefix);
        // Averaging is a discretisation choice, allowed with benchmarks.
        for (const auto &path : set)
          if (path != "Materials/Viscosity averaging")
            Core::throw_input_error(reader,
                                    path,
                                    "is defined by 'Benchmark/Name = " + benchmark +
                                      "' itself (unit box, free slip, its "
                                      "own materials and gravity); remove "
                                      "this setting or set 'Name = none'");
      }
    }
    /** The mean of log(eta) of a viscosity expression over a grid of 9
     * points per direction of the box [@p lower, @p upper] (at t = 0, T =
     * 0, p = 0, edot = 1) where it is positive and finite, and how many
     * points counted. */
    template <int dim>
    std::pair<double, unsigned int>
    mean_log_over_box(const std::string                                 &expression,
                      const std::vector<std::pair<std::string, double>> &constants,
                      const dealii::Point<dim>                          &lower,
                      const dealii::Point<dim>                          &upper)
    {
      const Rheology::PropertyExpression eta(expression, dim, constants);
      double                             log_sum  = 0;
      unsigned int                       n_points = 0;
      const unsigned int                 n_grid   = dim == 2 ? 81 : 729;
      for (unsigned int i = 0; i < n_grid; ++i)
      {
        Rheology::PropertyPoint point;
        point.edot   = 1;
        double *x[3] = {&point.x, &point.y, &point.z};
        for (unsigned int d = 0, j = i; d < dim; ++d, j /= 9)
          *x[d] = lower[d] + (upper[d] - lower[d]) * (j % 9) / 8.;
        if (const double v = eta.value(point); v > 0 && std::isfinite(v))
        {
          log_sum += std::log(v);
          ++n_points;
        }
      }
      return {n_points > 0 ? log_sum / n_points : 0., n_points};
    }

    /**
     * The viscosity of the pressure scale (s = eta_ref / h): the geometric
     * mean of the materials' viscosities; an expression counts with
     * mean_log_over_box(), a creep law with its value at the reference
     * strain rate, p = 0 and the reference temperature, within the
     * material's viscosity bounds. 1 if no material counts.
     */
    template <int dim>
    double
    reference_viscosity(const Rheology::MaterialParameters &m,
                        const dealii::Point<dim>           &lower,
                        const dealii::Point<dim>           &upper)
    {
      double       log_sum = 0;
      unsigned int n_terms = 0;
      for (unsigned int k = 0; k < m.viscosity.size(); ++k)
      {
        double log_viscous = 0;
        bool   has_viscous = m.viscous[k];
        if (has_viscous && m.viscosity_expression[k].empty())
          log_viscous = std::log(m.viscosity[k]);
        else if (has_viscous)
        {
          const auto [mean, n_points] =
            mean_log_over_box<dim>(m.viscosity_expression[k], m.constants, lower, upper);
          log_viscous = mean;
          has_viscous = n_points > 0;
        }
        double log_eta = log_viscous;
        if (m.has_creep_law(k))
        {
          Rheology::CreepState state;
          state.temperature = m.scale_temperature;
          const double viscous =
            has_viscous ? std::exp(log_viscous) : std::numeric_limits<double>::infinity();
          const double eta =
            Rheology::bound_viscosity(m.creep_viscosity(k, {viscous, 0.}, state).value,
                                      m.minimum_viscosity[k],
                                      m.maximum_viscosity[k],
                                      Rheology::BoundsForm::clip)
              .value;
          has_viscous = eta > 0 && std::isfinite(eta);
          log_eta     = has_viscous ? std::log(eta) : 0.;
        }
        if (has_viscous)
        {
          log_sum += log_eta;
          ++n_terms;
        }
      }
      return n_terms > 0 ? std::exp(log_sum / n_terms) : 1.;
    }
  } // namespace

  std::vector<Swarm::PropertyField>
  history_fields(const SceneParameters &p, const unsigned int dim)
  {
    std::vector<Swarm::PropertyField> fields;
    if (p.benchmark.defines_scene())
      return fields;
    if (p.materials.any_elastic())
      fields.push_back({"stress", dim * (dim + 1) / 2, Core::symmetric_tensor_components(dim)});
    if (p.materials.any_plastic())
    {
      fields.push_back({"plastic_strain", 1});
      fields.push_back({"yielding", 1});
    }
    return fields;
  }

  template <int dim>
  std::unique_ptr<Rheology::MaterialModel<dim>>
  make_material_model(const Rheology::MaterialParameters &materials,
                      const Swarm::PropertyLayout        *properties)
  {
    Rheology::HistorySlots slots;
    if (properties)
    {
      slots.stress         = properties->find("stress").first;
      slots.plastic_strain = properties->find("plastic_strain").first;
      slots.yielding       = properties->find("yielding").first;
    }
    return std::make_unique<Rheology::CompositeMaterials<dim>>(materials, slots);
  }

  template <int dim>
  Scene<dim>
  make_scene(const SceneParameters       &p,
             const Core::PrmReader       &reader,
             const Swarm::PropertyLayout *properties)
  {
    Scene<dim> scene;
    const auto [lower, upper]       = Mesh::box_corners<dim>(p.box);
    const dealii::Point<dim> centre = 0.5 * (lower + upper);

    if (!p.box.refinement_regions.empty())
    {
      std::vector<std::pair<unsigned int, const dealii::FunctionParser<dim> *>> regions;
      for (const auto &[levels, condition] : p.box.refinement_regions)
      {
        scene.refinement_conditions.push_back(
          Core::make_parsed_function<dim>(condition,
                                          1,
                                          p.materials.constants,
                                          reader,
                                          "Geometry/Refinement regions",
                                          centre));
        Core::check_finite_over_box(*scene.refinement_conditions.back(),
                                    std::to_string(levels) + ":" + condition,
                                    lower,
                                    upper,
                                    reader,
                                    "Geometry/Refinement regions");
        regions.emplace_back(levels, scene.refinement_conditions.back().get());
      }
      // The parsers live on the heap, owned by the scene.
      scene.refinement_levels = [regions](const dealii::Point<dim> &x)
      {
        unsigned int levels = 0;
        for (const auto &[n, condition] : regions)
          if (n > levels)
            if (const double v = condition->value(x); v != 0. && !std::isnan(v))
              levels = n;
        return levels;
      };
    }

    scene.benchmark = make_benchmark<dim>(p.benchmark, reader);
    if (scene.benchmark)
    {
      if (p.benchmark.defines_scene())
        refuse_overrides(p.benchmark.name, reader);
      for (unsigned int d = 0; d < dim; ++d)
        if (p.box.origin[d] != 0. || p.box.extent[d] != 1.)
          Core::throw_input_error(reader,
                                  p.box.origin[d] != 0. ? "Geometry/Box origin" :
                                                          "Geometry/Box extent",
                                  "must describe the unit box for 'Benchmark/"
                                  "Name = " +
                                    p.benchmark.name + "'");
      scene.benchmark_name = p.benchmark.name;
      scene.exact_solution = &scene.benchmark->exact_solution();
    }
    if (scene.benchmark && p.benchmark.defines_scene())
    {
      scene.material_names      = scene.benchmark->material_names();
      scene.material_model      = scene.benchmark->make_material_model();
      const Benchmark<dim> *b   = scene.benchmark.get();
      scene.material_at         = [b](const dealii::Point<dim> &x) { return b->material_at(x); };
      scene.gravity[dim - 1]    = -scene.benchmark->gravity();
      scene.reference_viscosity = 1;
      return scene; // free slip everywhere is the default boundary
    }

    const auto &m        = p.materials;
    scene.material_names = m.names;
    if (p.benchmark.exact_solution.find_first_not_of(" \t") != std::string::npos)
    {
      scene.exact_expression = Core::make_parsed_function<dim>(p.benchmark.exact_solution,
                                                               dim + 1,
                                                               m.constants,
                                                               reader,
                                                               "Benchmark/Exact solution",
                                                               centre);
      scene.exact_solution   = scene.exact_expression.get();
    }
    if ((m.any_elastic() || m.any_plastic()) && properties == nullptr)
      Core::throw_input_error(reader,
                              "Materials/Rheology",
                              "names elastic or plastic materials, whose stress history "
                              "lives on particles; set 'Particles/Particles per cell'");
    scene.material_model = make_material_model<dim>(m, properties);

    if (!m.initial_stress.empty())
    {
      if (!m.any_elastic())
        Core::throw_input_error(reader,
                                "Materials/Initial stress",
                                "is set, but no material is elastic");
      constexpr unsigned int n     = dim * (dim + 1) / 2;
      const auto             parts = Core::split_list(m.initial_stress, ';');
      if (parts.size() != n)
        Core::throw_input_error(reader,
                                "Materials/Initial stress",
                                "needs " + std::to_string(n) + " expressions separated by ';' (" +
                                  join_components(dim) + ")");
      for (const auto &part : parts)
        scene.initial_stress.push_back(Core::make_parsed_function<dim>(part,
                                                                       1,
                                                                       m.constants,
                                                                       reader,
                                                                       "Materials/Initial stress",
                                                                       centre));
      // The parsers live on the heap, owned by the scene; moving the
      // scene keeps these pointers valid.
      std::vector<const dealii::FunctionParser<dim> *> functions;
      for (const auto &f : scene.initial_stress)
        functions.push_back(f.get());
      const unsigned int first         = properties->find("stress").first;
      const auto         elastic       = m.elastic;
      const unsigned int material_slot = properties->material.first;
      scene.initial_history =
        [functions, first, elastic, material_slot](const dealii::Point<dim> &x,
                                                   dealii::ArrayView<double> props)
      {
        if (!elastic[static_cast<unsigned int>(props[material_slot])])
          return;
        for (unsigned int k = 0; k < functions.size(); ++k)
          props[first + k] = functions[k]->value(x);
      };
    }
    scene.layout = std::make_unique<MaterialLayout<dim>>(m, reader, lower, upper);
    const MaterialLayout<dim> *layout = scene.layout.get();
    scene.material_at = [layout](const dealii::Point<dim> &x) { return layout->material_at(x); };
    scene.gravity[dim - 1] = -p.gravity.magnitude;

    scene.reference_viscosity = reference_viscosity(m, lower, upper);

    for (unsigned int id = 0; id < 2 * dim; ++id)
    {
      scene.boundary.kind[id] = p.boundary.kind[id];
      const auto kind         = p.boundary.kind[id];
      if (kind == FE::BoundaryKind::velocity || kind == FE::BoundaryKind::normal_velocity)
        scene.boundary.function[id] =
          Core::make_parsed_function<dim>(p.boundary.expression[id],
                                          kind == FE::BoundaryKind::velocity ? dim : 1,
                                          m.constants,
                                          reader,
                                          "Boundary conditions/" + Mesh::face_key(id, dim) +
                                            " velocity",
                                          centre);
      if (!p.boundary.region[id].empty())
      {
        const std::string path =
          "Boundary conditions/" + Mesh::face_key(id, dim) + " velocity region";
        scene.boundary.region[id] = Core::make_parsed_function<dim>(p.boundary.region[id],
                                                                    1,
                                                                    m.constants,
                                                                    reader,
                                                                    path,
                                                                    centre);
        Core::check_finite_over_box(*scene.boundary.region[id],
                                    p.boundary.region[id],
                                    lower,
                                    upper,
                                    reader,
                                    path);
      }
    }
    return scene;
  }

  template Scene<2>
  make_scene<2>(const SceneParameters &, const Core::PrmReader &, const Swarm::PropertyLayout *);
  template Scene<3>
  make_scene<3>(const SceneParameters &, const Core::PrmReader &, const Swarm::PropertyLayout *);
  template std::unique_ptr<Rheology::MaterialModel<2>>
  make_material_model<2>(const Rheology::MaterialParameters &, const Swarm::PropertyLayout *);
  template std::unique_ptr<Rheology::MaterialModel<3>>
  make_material_model<3>(const Rheology::MaterialParameters &, const Swarm::PropertyLayout *);
} // namespace strata::Scenes
