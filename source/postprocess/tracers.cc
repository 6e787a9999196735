#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/grid/grid_tools.h>
#include <iostream>
#include <limits>
#include <sstream>
#include <strata/core/component_names.h>
#include <strata/core/input_error.h>
#include <strata/fe/point_velocity.h>
#include <strata/postprocess/tracers.h>

namespace strata::Postprocess
{
  namespace
  {
    constexpr double inside_tolerance = 1e-10;

    /** The unit-cell coordinates of @p x in @p cell (not finite where the
     * mapping cannot invert). */
    template <int dim>
    dealii::Point<dim>
    unit_point(const dealii::Mapping<dim>                               &mapping,
               const typename dealii::Triangulation<dim>::cell_iterator &cell,
               const dealii::Point<dim>                                 &x)
    {
      dealii::Point<dim> xi;
      mapping.transform_points_real_to_unit_cell(cell,
                                                 dealii::ArrayView<const dealii::Point<dim>>(&x, 1),
                                                 dealii::ArrayView<dealii::Point<dim>>(&xi, 1));
      return xi;
    }

    template <int dim>
    bool
    contains(const dealii::Mapping<dim>                               &mapping,
             const typename dealii::Triangulation<dim>::cell_iterator &cell,
             const dealii::Point<dim>                                 &x)
    {
      const auto xi = unit_point(mapping, cell, x);
      return std::isfinite(xi[0]) &&
             dealii::GeometryInfo<dim>::is_inside_unit_cell(xi, inside_tolerance);
    }
  } // namespace

  template <int dim>
  Tracers<dim>::Tracers(std::vector<std::string>        names,
                        std::vector<dealii::Point<dim>> points,
                        const std::string              &filename,
                        MPI_Comm                        comm)
      : names(std::move(names))
      , initial(points)
      , position(std::move(points))
      , lost(this->names.size(), false)
      , comm(comm)
      , table(filename, comm)
  {
  }

  template <int dim>
  std::vector<typename Tracers<dim>::cell_iterator>
  Tracers<dim>::locate(const dealii::DoFHandler<dim>         &dof_handler,
                       const dealii::Mapping<dim>            &mapping,
                       const std::vector<dealii::Point<dim>> &x) const
  {
    const unsigned int         rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int         n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    std::vector<cell_iterator> cells(x.size());
    std::vector<unsigned int>  owner(x.size(), n_ranks);
    for (unsigned int i = 0; i < x.size(); ++i)
    {
      if (lost[i])
        continue;
      cell_iterator cell;
      try
      {
        cell = dealii::GridTools::find_active_cell_around_point(mapping, dof_handler, x[i]).first;
      }
      catch (...)
      {
        continue;
      }
      // Not found (an end iterator) or in an artificial cell.
      if (cell.state() != dealii::IteratorState::valid || cell->is_artificial())
        continue;
      // On a face between ranks the search may return the other rank's
      // cell: look at its owned neighbours too.
      if (!cell->is_locally_owned())
      {
        cell_iterator found;
        for (const unsigned int f : cell->face_indices())
          if (!cell->at_boundary(f) && cell->neighbor(f)->is_active() &&
              cell->neighbor(f)->is_locally_owned() &&
              contains<dim>(mapping, cell->neighbor(f), x[i]))
            found = cell->neighbor(f);
        if (found.state() != dealii::IteratorState::valid)
          continue;
        cell = found;
      }
      cells[i] = cell;
      owner[i] = rank;
    }
    dealii::Utilities::MPI::min(owner, comm, owner);
    for (unsigned int i = 0; i < x.size(); ++i)
      if (owner[i] != rank)
        cells[i] = cell_iterator();
    return cells;
  }

  template <int dim>
  std::vector<dealii::Tensor<1, dim>>
  Tracers<dim>::velocity(const dealii::DoFHandler<dim>                    &dof_handler,
                         const dealii::Mapping<dim>                       &mapping,
                         const std::vector<cell_iterator>                 &cells,
                         const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                         const std::vector<dealii::Point<dim>>            &x)
  {
    std::vector<double>    u(dim * x.size() + x.size(), 0.);
    FE::PointVelocity<dim> velocity(mapping, dof_handler.get_fe());
    for (unsigned int i = 0; i < x.size(); ++i)
      if (cells[i].state() == dealii::IteratorState::valid)
      {
        // locate() found the cell, so the mapping inverts there.
        const auto xi = unit_point(mapping, cells[i], x[i]);
        velocity.evaluate(cells[i],
                          dealii::ArrayView<const dealii::Point<dim>>(&xi, 1),
                          solution,
                          false);
        const auto v = velocity.value(0);
        for (unsigned int d = 0; d < dim; ++d)
          u[dim * i + d] = v[d];
        u[dim * x.size() + i] = 1;
      }
    dealii::Utilities::MPI::sum(u, comm, u);
    std::vector<dealii::Tensor<1, dim>> result(x.size());
    for (unsigned int i = 0; i < x.size(); ++i)
    {
      if (u[dim * x.size() + i] == 0 && !lost[i])
      {
        lost[i] = true;
        if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
          std::cout << "Note: tracer '" << names[i] << "' left the mesh near " << x[i]
                    << "; it is no longer followed." << std::endl;
      }
      for (unsigned int d = 0; d < dim; ++d)
        result[i][d] = u[dim * i + d];
    }
    return result;
  }

  template <int dim>
  void
  Tracers<dim>::advance(const dealii::DoFHandler<dim>                    &dof_handler,
                        const dealii::Mapping<dim>                       &mapping,
                        const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                        const double                                      dt)
  {
    if (names.empty())
      return;
    // The midpoint rule, as for the particles.
    const auto u0 =
      velocity(dof_handler, mapping, locate(dof_handler, mapping, position), solution, position);
    auto mid = position;
    for (unsigned int i = 0; i < mid.size(); ++i)
      mid[i] += 0.5 * dt * u0[i];
    const auto u1 =
      velocity(dof_handler, mapping, locate(dof_handler, mapping, mid), solution, mid);
    for (unsigned int i = 0; i < position.size(); ++i)
      if (!lost[i])
        position[i] += dt * u1[i];
  }

  template <int dim>
  void
  Tracers<dim>::write(const unsigned int                                step,
                      const double                                      time,
                      const dealii::DoFHandler<dim>                    &dof_handler,
                      const dealii::Mapping<dim>                       &mapping,
                      const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                      const Swarm::ParticleSet<dim>                    *swarm,
                      const FE::FieldAt<dim>                           &temperature)
  {
    if (names.empty())
      return;
    const auto cells = locate(dof_handler, mapping, position);
    const auto u     = velocity(dof_handler, mapping, cells, solution, position);
    // The temperature at the tracers (each found on one rank).
    std::vector<double> T(names.size(), 0.);
    if (temperature)
    {
      std::vector<double> value(1);
      for (unsigned int i = 0; i < names.size(); ++i)
        if (cells[i].state() == dealii::IteratorState::valid)
        {
          temperature(cells[i], {unit_point(mapping, cells[i], position[i])}, value);
          T[i] = value[0];
        }
      dealii::Utilities::MPI::sum(T, comm, T);
    }
    constexpr unsigned int n_stress = dealii::SymmetricTensor<2, dim>::n_independent_components;
    Swarm::Slot            stress, plastic, yielding;
    if (swarm)
    {
      stress   = swarm->layout().find("stress");
      plastic  = swarm->layout().find("plastic_strain");
      yielding = swarm->layout().find("yielding");
    }
    // Per tracer: found flag, stress components, plastic strain, yield flag.
    const unsigned int  width = 3 + n_stress;
    std::vector<double> data(width * names.size(), 0.);
    for (unsigned int i = 0; i < names.size(); ++i)
      if (cells[i].state() == dealii::IteratorState::valid && swarm)
      {
        const auto range = swarm->handler().particles_in_cell(cells[i]);
        double     best  = std::numeric_limits<double>::max();
        for (auto p = range.begin(); p != range.end(); ++p)
        {
          const double r = p->get_location().distance_square(position[i]);
          if (r >= best)
            continue;
          best             = r;
          const auto props = p->get_properties();
          double    *row   = &data[width * i];
          row[0]           = 1;
          for (unsigned int k = 0; stress.present() && k < n_stress; ++k)
            row[1 + k] = props[stress.first + k];
          row[1 + n_stress] = plastic.present() ? props[plastic.first] : 0.;
          row[2 + n_stress] = yielding.present() ? props[yielding.first] : 0.;
        }
      }
    dealii::Utilities::MPI::sum(data, comm, data);

    static const char *axes       = "xyz";
    const auto         components = Core::symmetric_tensor_components(dim);
    table.set("step", step);
    table.set("time", time);
    for (unsigned int i = 0; i < names.size(); ++i)
    {
      if (lost[i])
        continue;
      const std::string &n = names[i];
      for (unsigned int d = 0; d < dim; ++d)
        table.set(n + "_" + axes[d], position[i][d]);
      for (unsigned int d = 0; d < dim; ++d)
        table.set(n + "_displacement_" + axes[d], position[i][d] - initial[i][d]);
      for (unsigned int d = 0; d < dim; ++d)
        table.set(n + "_velocity_" + axes[d], u[i][d]);
      if (temperature)
        table.set(n + "_temperature", T[i]);
      const double *row = &data[width * i];
      if (!stress.present() || row[0] == 0)
        continue;
      dealii::SymmetricTensor<2, dim> tau;
      for (unsigned int k = 0; k < n_stress; ++k)
      {
        tau[tau.unrolled_to_component_indices(k)] = row[1 + k];
        table.set(n + "_stress_" + components[k], row[1 + k]);
      }
      table.set(n + "_stress_II", std::sqrt(0.5 * (tau * tau)));
      if (plastic.present())
        table.set(n + "_plastic_strain", row[1 + n_stress]);
      if (yielding.present())
        table.set(n + "_yielding", row[2 + n_stress]);
    }
    table.write_row();
  }

  template <int dim>
  std::string
  Tracers<dim>::save() const
  {
    std::ostringstream out;
    out << names.size() << '\n';
    for (unsigned int i = 0; i < names.size(); ++i)
    {
      out << (lost[i] ? 1 : 0);
      for (unsigned int d = 0; d < dim; ++d)
      {
        char x[64];
        std::snprintf(x, sizeof(x), "%a", position[i][d]);
        out << ' ' << x;
      }
      out << '\n';
    }
    return out.str() + table.save();
  }

  template <int dim>
  void
  Tracers<dim>::load(const std::string &text)
  {
    std::istringstream in(text);
    std::size_t        n = 0;
    in >> n;
    AssertThrow(n == names.size(), dealii::ExcMessage("tracer count differs"));
    for (unsigned int i = 0; i < n; ++i)
    {
      int flag = 0;
      in >> flag;
      lost[i] = flag != 0;
      for (unsigned int d = 0; d < dim; ++d)
      {
        std::string x;
        in >> x;
        position[i][d] = std::strtod(x.c_str(), nullptr);
      }
    }
    std::string rest;
    std::getline(in, rest);
    std::ostringstream csv;
    csv << in.rdbuf();
    table.load(csv.str());
  }

  template <int dim>
  std::unique_ptr<Tracers<dim>>
  make_tracers(const PostprocessParameters &parameters,
               const Mesh::BoxParameters   &box,
               const std::string           &filename,
               const Core::PrmReader       &reader,
               MPI_Comm                     comm)
  {
    if (parameters.tracer_names.empty())
      return nullptr;
    std::vector<dealii::Point<dim>> points;
    for (const auto &x : parameters.tracer_points)
    {
      dealii::Point<dim> p;
      for (unsigned int d = 0; d < dim; ++d)
      {
        p[d] = x[d];
        if (!(x[d] >= box.origin[d] && x[d] <= box.origin[d] + box.extent[d]))
          Core::throw_input_error(reader,
                                  "Postprocess/Tracer points",
                                  "has a point outside the box (coordinate " + std::to_string(d) +
                                    " = " + std::to_string(x[d]) + ")");
      }
      points.push_back(p);
    }
    return std::make_unique<Tracers<dim>>(parameters.tracer_names, points, filename, comm);
  }

  template class Tracers<2>;
  template class Tracers<3>;
  template std::unique_ptr<Tracers<2>>
  make_tracers<2>(const PostprocessParameters &,
                  const Mesh::BoxParameters &,
                  const std::string &,
                  const Core::PrmReader &,
                  MPI_Comm);
  template std::unique_ptr<Tracers<3>>
  make_tracers<3>(const PostprocessParameters &,
                  const Mesh::BoxParameters &,
                  const std::string &,
                  const Core::PrmReader &,
                  MPI_Comm);
} // namespace strata::Postprocess
