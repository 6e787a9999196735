#include <deal.II/base/data_out_base.h>
#include <deal.II/numerics/data_component_interpretation.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>
#include <strata/output/field_writer.h>
#include <strata/output/output_paths.h>
#include <strata/output/vtu_files.h>


namespace strata::Output
{
  namespace
  {
    /** sqrt(eps:eps / 2), the second invariant of the strain rate. */
    template <int dim>
    class StrainRateInvariant : public dealii::DataPostprocessorScalar<dim>
    {
    public:
      StrainRateInvariant()
          : dealii::DataPostprocessorScalar<dim>("strain_rate_II", dealii::update_gradients)
      {
      }

      void
      evaluate_vector_field(const dealii::DataPostprocessorInputs::Vector<dim> &in,
                            std::vector<dealii::Vector<double>>                &out) const override
      {
        for (unsigned int q = 0; q < in.solution_gradients.size(); ++q)
        {
          double sum = 0;
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = 0; j < dim; ++j)
            {
              const double e =
                0.5 * (in.solution_gradients[q][i][j] + in.solution_gradients[q][j][i]);
              sum += e * e;
            }
          out[q](0) = std::sqrt(0.5 * sum);
        }
      }
    };
  } // namespace

  template <int dim>
  FieldWriter<dim>::FieldWriter(const std::string &output_directory, MPI_Comm comm)
      : directory(output_directory)
      , comm(comm)
  {
  }

  template <int dim>
  std::string
  FieldWriter<dim>::write(const unsigned int                                step,
                          const double                                      time,
                          const FE::StokesDofs<dim>                        &dofs,
                          const dealii::Mapping<dim>                       &mapping,
                          const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                          const Stokes::CellMaterialFields                 &cell_fields,
                          const std::vector<std::string>                   &material_names,
                          const dealii::DoFHandler<dim>                    *temperature_dofs,
                          const dealii::TrilinosWrappers::MPI::Vector      *temperature)
  {
    using namespace dealii::DataComponentInterpretation;
    std::vector<std::string> names(dim, "velocity");
    names.push_back("pressure");
    std::vector<DataComponentInterpretation> interpretation(dim, component_is_part_of_vector);
    interpretation.push_back(component_is_scalar);

    dealii::DataOut<dim> data_out;
    data_out.attach_dof_handler(dofs.dof_handler());
    data_out.add_data_vector(solution, names, dealii::DataOut<dim>::type_dof_data, interpretation);
    const StrainRateInvariant<dim> strain_rate;
    data_out.add_data_vector(solution, strain_rate);
    data_out.add_data_vector(cell_fields.viscosity, "viscosity");
    data_out.add_data_vector(cell_fields.density, "density");
    data_out.add_data_vector(cell_fields.material, "material");
    const auto           &tria = dofs.dof_handler().get_triangulation();
    dealii::Vector<float> rank(tria.n_active_cells());
    rank = static_cast<float>(tria.locally_owned_subdomain());
    data_out.add_data_vector(rank, "rank");
    if (temperature_dofs && temperature)
      data_out.add_data_vector(*temperature_dofs, *temperature, "temperature");

    data_out.build_patches(mapping, dofs.fe().degree);

    const std::string fields = directory + "/fields";
    ensure_folder(fields, comm);
    dealii::DataOutBase::VtkFlags flags;
    flags.time  = time;
    flags.cycle = step;
    // zlib's fastest level: on Blankenbach 1a (Q2, 32 x 32) an output step
    // took 0.02 s against 0.12 s with deal.II's default best_compression,
    // for a file 6% larger (README.md).
    flags.compression_level = dealii::DataOutBase::VtkFlags::best_speed;
    data_out.set_flags(flags);
    return "fields/" + write_vtu_files(data_out,
                                       fields,
                                       "solution",
                                       step,
                                       comm,
                                       string_field_data("material_names", material_names));
  }

  template class FieldWriter<2>;
  template class FieldWriter<3>;
} // namespace strata::Output
