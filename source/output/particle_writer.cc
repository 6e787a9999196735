#include <deal.II/particles/data_out.h>
#include <strata/output/output_paths.h>
#include <strata/output/particle_writer.h>
#include <strata/output/vtu_files.h>


namespace strata::Output
{
  template <int dim>
  std::string
  write_particles(const Swarm::ParticleSet<dim>  &swarm,
                  const std::vector<std::string> &material_names,
                  const std::string              &output_directory,
                  const unsigned int              step,
                  const double                    time,
                  MPI_Comm                        comm)
  {
    dealii::Particles::DataOut<dim> data_out;
    const auto                     &names = swarm.layout().names();
    data_out.build_patches(
      swarm.handler(),
      names,
      std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation>(
        names.size(),
        dealii::DataComponentInterpretation::component_is_scalar));
    dealii::DataOutBase::VtkFlags flags;
    flags.time  = time;
    flags.cycle = step;
    // zlib's fastest level: on Blankenbach 1a (Q2, 32 x 32) an output step
    // took 0.02 s against 0.12 s with deal.II's default best_compression,
    // for a file 6% larger (README.md).
    flags.compression_level = dealii::DataOutBase::VtkFlags::best_speed;
    data_out.set_flags(flags);
    const std::string fields = output_directory + "/fields";
    ensure_folder(fields, comm);
    return "fields/" + write_vtu_files(data_out,
                                       fields,
                                       "particles",
                                       step,
                                       comm,
                                       string_field_data("material_names", material_names));
  }

  template std::string
  write_particles<2>(const Swarm::ParticleSet<2> &,
                     const std::vector<std::string> &,
                     const std::string &,
                     unsigned int,
                     double,
                     MPI_Comm);
  template std::string
  write_particles<3>(const Swarm::ParticleSet<3> &,
                     const std::vector<std::string> &,
                     const std::string &,
                     unsigned int,
                     double,
                     MPI_Comm);
} // namespace strata::Output
