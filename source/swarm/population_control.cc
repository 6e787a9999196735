#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/grid/grid_tools.h>
#include <limits>
#include <strata/swarm/fill_donor.h>
#include <strata/swarm/population_control.h>
#include <strata/swarm/position_order.h>
#include <strata/swarm/weight_fitting.h>

namespace strata::Swarm
{
  template <int dim>
  PopulationControl<dim>::PopulationControl(
    std::function<unsigned int(const dealii::Point<dim> &)> layout,
    std::vector<bool>                                       open_faces)
      : material_layout(std::move(layout))
      , open(std::move(open_faces))
  {
  }

  template <int dim>
  PopulationControl<dim>::~PopulationControl()
  {
    mesh_changed.disconnect();
  }

  template <int dim>
  unsigned long
  PopulationControl<dim>::split(ParticleSet<dim>         &swarm,
                                const dealii::Point<dim> &lower,
                                const dealii::Point<dim> &upper)
  {
    const auto  &layout    = swarm.layout();
    const double threshold = swarm.parameters().split_stretch;
    if (!layout.deformation.present() || threshold <= 0)
      return 0;

    struct Child
    {
      dealii::Point<dim>                                        x;
      std::vector<double>                                       properties;
      typename dealii::Triangulation<dim>::active_cell_iterator cell;
    };
    std::vector<Child> children;
    const auto         inside = [&](dealii::Point<dim> x)
    {
      for (unsigned int d = 0; d < dim; ++d)
      {
        const double margin = 1e-10 * (upper[d] - lower[d]);
        if (!open[2 * d])
          x[d] = std::max(x[d], lower[d] + margin);
        if (!open[2 * d + 1])
          x[d] = std::min(x[d], upper[d] - margin);
      }
      return x;
    };

    auto &handler = swarm.handler();
    for (auto p = handler.begin(); p != handler.end(); ++p)
    {
      auto                   props = p->get_properties();
      dealii::Tensor<2, dim> F;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          F[i][j] = props[layout.deformation.first + i * dim + j];
      // lambda_max(F F^T) <= |F|^2 (Frobenius): most particles are not
      // stretched enough to need the eigenvectors.
      if (F.norm_square() <= threshold * threshold)
        continue;
      const auto   eigen   = dealii::eigenvectors(dealii::symmetrize(F * dealii::transpose(F)));
      const double stretch = std::sqrt(eigen[0].first);
      if (!(stretch > threshold))
        continue;
      const dealii::Tensor<1, dim> e      = eigen[0].second;
      const double                 w0     = props[layout.reference_weight.first];
      const double                 offset = 0.25 * stretch * std::pow(w0, 1. / dim);

      // F' = (I - e e^T / 2) F halves the stretch along e.
      const dealii::Tensor<2, dim> G = F - 0.5 * dealii::outer_product(e, e) * F;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          props[layout.deformation.first + i * dim + j] = G[i][j];
      props[layout.reference_weight.first] = 0.5 * w0;

      const dealii::Point<dim> x = p->get_location();
      Child                    child{inside(x - offset * e),
                  std::vector<double>(props.begin(), props.end()),
                  p->get_surrounding_cell()};
      children.push_back(child);
      p->set_location(inside(x + offset * e));
    }
    for (const auto &c : children)
    {
      // The reference location is refreshed by the sort that follows.
      handler.insert_particle(c.x,
                              dealii::Point<dim>(),
                              swarm.new_particle_id(),
                              c.cell,
                              dealii::ArrayView<const double>(c.properties));
    }
    return children.size();
  }

  template <int dim>
  unsigned long
  PopulationControl<dim>::thin_out(ParticleSet<dim> &swarm)
  {
    const auto        &layout  = swarm.layout();
    const unsigned int slot    = layout.reference_weight.first;
    auto              &handler = swarm.handler();
    using Iterator = typename dealii::Particles::ParticleHandler<dim>::particle_iterator;
    std::vector<Iterator>           doomed, p;
    std::vector<dealii::Point<dim>> x;
    std::vector<double>             distance; // to the nearest living particle
    std::vector<unsigned int>       nearest;
    std::vector<bool>               alive;

    for (const auto &cell : swarm.triangulation().active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      const unsigned int maximum = swarm.max_particles(cell);
      if (handler.n_particles_in_cell(cell) <= maximum)
        continue;
      p.clear();
      const auto range = handler.particles_in_cell(cell);
      for (auto it = range.begin(); it != range.end(); ++it)
        p.push_back(it);
      std::sort(p.begin(),
                p.end(),
                [](const auto &a, const auto &b)
                { return lexicographically_before(a->get_location(), b->get_location()); });
      const unsigned int n = p.size();
      x.resize(n);
      for (unsigned int i = 0; i < n; ++i)
        x[i] = p[i]->get_location();
      alive.assign(n, true);
      distance.resize(n);
      nearest.resize(n);
      const auto find_nearest = [&](const unsigned int i)
      {
        distance[i] = std::numeric_limits<double>::max();
        for (unsigned int j = 0; j < n; ++j)
          if (j != i && alive[j] && x[i].distance_square(x[j]) < distance[i])
          {
            distance[i] = x[i].distance_square(x[j]);
            nearest[i]  = j;
          }
      };
      for (unsigned int i = 0; i < n; ++i)
        find_nearest(i);
      // The closest pair is a particle and its nearest neighbour: O(n) per
      // removal, plus a new search for the particles that lose theirs.
      for (unsigned int left = n; left > maximum; --left)
      {
        unsigned int i = n;
        for (unsigned int k = 0; k < n; ++k)
          if (alive[k] && (i == n || distance[k] < distance[i]))
            i = k;
        unsigned int j = nearest[i];
        // Remove the lighter one; its weight goes to the survivor.
        if (p[j]->get_properties()[slot] < p[i]->get_properties()[slot])
          std::swap(i, j);
        p[j]->get_properties()[slot] += p[i]->get_properties()[slot];
        alive[i] = false;
        doomed.push_back(p[i]);
        for (unsigned int k = 0; k < n; ++k)
          if (alive[k] && nearest[k] == i)
            find_nearest(k);
      }
    }
    handler.remove_particles(doomed);
    return doomed.size();
  }

  template <int dim>
  unsigned long
  PopulationControl<dim>::fill(ParticleSet<dim>  &swarm,
                               const Feasibility &feasible,
                               unsigned long     &from_layout)
  {
    const unsigned int minimum = swarm.parameters().min_per_cell;
    auto              &handler = swarm.handler();
    const auto        &tria    = swarm.triangulation();
    const MPI_Comm     comm    = tria.get_communicator();

    // Empty cells take properties from neighbours, which may be ghosts.
    bool any_empty = false;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned() && handler.n_particles_in_cell(cell) == 0)
        any_empty = true;
    any_empty = dealii::Utilities::MPI::logical_or(any_empty, comm);
    if (any_empty)
    {
      handler.exchange_ghost_particles();
      if (vertex_cells.empty())
      {
        vertex_cells = dealii::GridTools::vertex_to_cell_map(tria);
        if (!mesh_changed.connected())
          mesh_changed = tria.signals.any_change.connect([this]() { vertex_cells.clear(); });
      }
    }

    const unsigned int n_candidates_1d =
      std::max(4u, static_cast<unsigned int>(std::ceil(std::pow(4. * minimum, 1. / dim))));
    const unsigned int extra   = std::max(required_particles(swarm.parameters().weights, dim),
                                        required_particles(swarm.parameters().mixed_weights, dim));
    unsigned long      n_added = 0;

    for (const auto &cell : tria.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      // Up to the minimum, then while the moments cannot be met with
      // w >= 0: one particle, then twice as many each round (up to the
      // maximum, beyond it one), so that a cell far from feasible costs a
      // few fits, not one per particle.
      unsigned int batch = 1;
      for (unsigned int round = 0; round < 2 * extra + 1; ++round)
      {
        const unsigned int n     = handler.n_particles_in_cell(cell);
        unsigned int       n_new = 0;
        if (n < minimum)
          n_new = minimum - n;
        else if (!feasible(cell))
        {
          const unsigned int maximum = swarm.max_particles(cell);
          n_new = n + batch <= maximum ? batch : std::max(1u, maximum > n ? maximum - n : 1u);
          batch *= 2;
        }
        if (n_new == 0)
          break;
        n_added += n_new;
        add_particles(swarm, cell, n_new, n_candidates_1d, from_layout);
      }
    }
    return n_added;
  }

  template <int dim>
  void
  PopulationControl<dim>::add_particles(
    ParticleSet<dim>                                                &swarm,
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
    const unsigned int                                               n_new,
    const unsigned int                                               n_candidates_1d,
    unsigned long                                                   &from_layout)
  {
    const auto &layout  = swarm.layout();
    auto       &handler = swarm.handler();

    std::vector<dealii::Point<dim>> reference;
    double                          w0_sum = 0;
    for (const auto &p : handler.particles_in_cell(cell))
    {
      reference.push_back(p.get_reference_location());
      w0_sum += p.get_properties()[layout.reference_weight.first];
    }
    const unsigned int n      = reference.size();
    const double       volume = cell->measure();
    // New particles share the volume the cell's particles do not cover.
    const double new_w0 = w0_sum < volume ? (volume - w0_sum) / n_new : volume / (n + n_new);

    struct NewParticle
    {
      dealii::Point<dim>  x, reference;
      std::vector<double> properties;
    };
    std::vector<NewParticle> added;
    for (unsigned int k = 0; k < n_new; ++k)
    {
      // The candidate point farthest from the particles already there.
      dealii::Point<dim> best_point;
      double             best         = -1;
      const auto         n_candidates = static_cast<unsigned int>(std::pow(n_candidates_1d, dim));
      for (unsigned int c = 0; c < n_candidates; ++c)
      {
        dealii::Point<dim> xi;
        unsigned int       index = c;
        for (unsigned int d = 0; d < dim; ++d)
        {
          xi[d] = (index % n_candidates_1d + 0.5) / n_candidates_1d;
          index /= n_candidates_1d;
        }
        double nearest = std::numeric_limits<double>::max();
        for (const auto &r : reference)
          nearest = std::min(nearest, xi.distance_square(r));
        // Candidates of a regular grid are often equally far (a symmetric
        // layout): a tie up to round-off in the particles' positions (which
        // differs with the number of ranks) goes to the first candidate.
        if (nearest > best * (1 + 1e-9))
        {
          best       = nearest;
          best_point = xi;
        }
      }
      reference.push_back(best_point);
      const dealii::Point<dim> x = swarm.mapping().transform_unit_to_real_cell(cell, best_point);

      // Properties of a particle of this cell or, if it is empty, of the
      // cells around it: the nearest, or of the material most of the
      // nearest 'Fill voters' carry, the nearest (fill_donor).
      donor_distance.clear();
      donor_material.clear();
      donor_properties.clear();
      const auto search = [&](const auto &c)
      {
        for (const auto &p : handler.particles_in_cell(c))
        {
          donor_distance.push_back(p.get_location().distance_square(x));
          donor_material.push_back(p.get_properties()[layout.material.first]);
          donor_properties.push_back(p.get_properties());
        }
      };
      search(cell);
      if (donor_distance.empty() && !vertex_cells.empty())
      {
        // Each cell around the vertices once (a face neighbour shares
        // several), so that no particle votes twice.
        std::set<typename dealii::Triangulation<dim>::active_cell_iterator> around;
        for (unsigned int v = 0; v < cell->n_vertices(); ++v)
          for (const auto &neighbour : vertex_cells[cell->vertex_index(v)])
            if (!neighbour->is_artificial())
              around.insert(neighbour);
        for (const auto &neighbour : around)
          search(neighbour);
      }
      std::vector<double> properties;
      if (!donor_distance.empty())
      {
        const auto &donor = donor_properties[fill_donor(donor_distance,
                                                        donor_material,
                                                        swarm.parameters().fill_voters)];
        properties.assign(donor.begin(), donor.end());
      }
      if (properties.empty())
      {
        properties.assign(layout.n_properties(), 0.);
        properties[layout.material.first] = material_layout(x);
        ++from_layout;
      }
      properties[layout.reference_weight.first] = new_w0;
      if (layout.deformation.present())
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            properties[layout.deformation.first + i * dim + j] = (i == j);
      added.push_back({x, best_point, properties});
    }
    for (const auto &a : added)
      handler.insert_particle(a.x,
                              a.reference,
                              swarm.new_particle_id(),
                              cell,
                              dealii::ArrayView<const double>(a.properties));
  }

  template <int dim>
  Census
  PopulationControl<dim>::apply(ParticleSet<dim>         &swarm,
                                const Feasibility        &feasible,
                                const dealii::Point<dim> &lower,
                                const dealii::Point<dim> &upper)
  {
    const MPI_Comm      comm        = swarm.triangulation().get_communicator();
    unsigned long       from_layout = 0;
    const unsigned long n_split     = split(swarm, lower, upper);
    if (dealii::Utilities::MPI::sum(n_split, comm) > 0)
      swarm.sort();
    const unsigned long n_removed = thin_out(swarm);
    const unsigned long n_added   = fill(swarm, feasible, from_layout);
    swarm.handler().update_cached_numbers();

    Census c      = count(swarm);
    c.split       = dealii::Utilities::MPI::sum(n_split, comm);
    c.removed     = dealii::Utilities::MPI::sum(n_removed, comm);
    c.added       = dealii::Utilities::MPI::sum(n_added, comm);
    c.from_layout = dealii::Utilities::MPI::sum(from_layout, comm);
    c.lost        = dealii::Utilities::MPI::sum(swarm.take_lost(), comm);
    return c;
  }

  template <int dim>
  Census
  PopulationControl<dim>::count(const ParticleSet<dim> &swarm)
  {
    const auto        &handler = swarm.handler();
    const auto        &tria    = swarm.triangulation();
    const MPI_Comm     comm    = tria.get_communicator();
    unsigned int       lo = std::numeric_limits<unsigned int>::max(), hi = 0;
    unsigned long long mixed = 0, in_mixed = 0;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const unsigned int n = handler.n_particles_in_cell(cell);
        lo                   = std::min(lo, n);
        hi                   = std::max(hi, n);
        if (swarm.mixed_materials(cell))
        {
          ++mixed;
          in_mixed += n;
        }
      }
    Census c;
    c.mixed_cells              = dealii::Utilities::MPI::sum(mixed, comm);
    c.particles_in_mixed_cells = dealii::Utilities::MPI::sum(in_mixed, comm);
    c.n_particles              = handler.n_global_particles();
    c.min_per_cell             = dealii::Utilities::MPI::min(lo, comm);
    c.max_per_cell             = dealii::Utilities::MPI::max(hi, comm);
    c.mean_per_cell            = static_cast<double>(c.n_particles) / tria.n_global_active_cells();
    return c;
  }

  template class PopulationControl<2>;
  template class PopulationControl<3>;
} // namespace strata::Swarm
