#include <strata/core/input_error.h>
#include <strata/rheology/constant_materials.h>
#include <strata/scenes/scene.h>

#include <algorithm>
#include <cmath>

namespace strata::Scenes
{
  namespace
  {
    /** A benchmark's own definitions must not be overridden silently. */
    void
    refuse_overrides(const std::string     &benchmark,
                     const Core::PrmReader &reader)
    {
      for (const std::string prefix : {"Materials/",
                                       "Boundary conditions/",
                                       "Gravity/"})
        {
          const auto set = reader.set_paths_under(prefix);
          // Averaging is a discretisation choice, allowed with benchmarks.
          for (const auto &path : set)
            if (path != "Materials/Viscosity averaging")
              Core::throw_input_error(reader,
                                      path,
                                      "is defined by 'Benchmark/Name = " +
                                        benchmark +
                                        "' itself (unit box, free slip, its "
                                        "own materials and gravity); remove "
                                        "this setting or set 'Name = none'");
        }
    }
  } // namespace

  template <int dim>
  Scene<dim>
  make_scene(const SceneParameters &p, const Core::PrmReader &reader)
  {
    Scene<dim> scene;
    const auto [lower, upper] = Mesh::box_corners<dim>(p.box);
    const dealii::Point<dim> centre = 0.5 * (lower + upper);

    scene.benchmark = make_benchmark<dim>(p.benchmark, reader);
    if (scene.benchmark)
      {
        refuse_overrides(p.benchmark.name, reader);
        for (unsigned int d = 0; d < dim; ++d)
          if (p.box.origin[d] != 0. || p.box.extent[d] != 1.)
            Core::throw_input_error(reader,
                                    p.box.origin[d] != 0. ?
                                      "Geometry/Box origin" :
                                      "Geometry/Box extent",
                                    "must describe the unit box for 'Benchmark/"
                                    "Name = " +
                                      p.benchmark.name + "'");
        scene.benchmark_name = p.benchmark.name;
        scene.material_names = scene.benchmark->material_names();
        scene.material_model = scene.benchmark->make_material_model();
        const Benchmark<dim> *b = scene.benchmark.get();
        scene.material_at = [b](const dealii::Point<dim> &x) {
          return b->material_at(x);
        };
        scene.gravity[dim - 1] = -scene.benchmark->gravity();
        scene.exact_solution   = &scene.benchmark->exact_solution();
        scene.reference_viscosity = 1;
        return scene; // free slip everywhere is the default boundary
      }

    const auto &m        = p.materials;
    scene.material_names = m.names;
    scene.material_model =
      std::make_unique<Rheology::ConstantMaterials<dim>>(m.density, m.viscosity);
    scene.layout = std::make_unique<MaterialLayout<dim>>(m, reader, centre);
    const MaterialLayout<dim> *layout = scene.layout.get();
    scene.material_at = [layout](const dealii::Point<dim> &x) {
      return layout->material_at(x);
    };
    scene.gravity[dim - 1] = -p.gravity.magnitude;

    double log_sum = 0;
    for (const double eta : m.viscosity)
      log_sum += std::log(eta);
    scene.reference_viscosity = std::exp(log_sum / m.viscosity.size());

    for (unsigned int id = 0; id < 2 * dim; ++id)
      {
        scene.boundary.kind[id] = p.boundary.kind[id];
        const auto kind         = p.boundary.kind[id];
        if (kind == FE::BoundaryKind::velocity ||
            kind == FE::BoundaryKind::normal_velocity)
          scene.boundary.function[id] = make_parsed_function<dim>(
            p.boundary.expression[id],
            kind == FE::BoundaryKind::velocity ? dim : 1,
            m.constants,
            reader,
            "Boundary conditions/" + Mesh::face_key(id, dim) + " velocity",
            centre);
        if (!p.boundary.region[id].empty())
          scene.boundary.region[id] = make_parsed_function<dim>(
            p.boundary.region[id],
            1,
            m.constants,
            reader,
            "Boundary conditions/" + Mesh::face_key(id, dim) + " velocity region",
            centre);
      }
    return scene;
  }

  template Scene<2>
  make_scene<2>(const SceneParameters &, const Core::PrmReader &);
  template Scene<3>
  make_scene<3>(const SceneParameters &, const Core::PrmReader &);
} // namespace strata::Scenes
