#include <algorithm>
#include <boost/container/small_vector.hpp>
#include <chrono>
#include <cmath>
#include <deal.II/base/timer.h>
#include <limits>
#include <strata/swarm/particle_points.h>
#include <strata/swarm/position_order.h>

namespace strata::Swarm
{
  namespace
  {
    /** Centre c and scale h of a cell for local coordinates (x - c) / h:
     * h is half the edge of a square or cube of the cell's diameter, so
     * such a cell maps to [-1, 1]^dim, where the Legendre basis of the
     * moments is well conditioned. */
    template <int dim>
    std::pair<dealii::Point<dim>, double>
    local_frame(const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
    {
      return {cell->center(), cell->diameter() / (2 * std::sqrt(static_cast<double>(dim)))};
    }
  } // namespace

  namespace
  {
    /**
     * Gauss points per direction that integrate every moment exactly on any
     * cell of a multilinear mesh: in reference coordinates x^a has degree
     * |a| in each direction and det J degree dim - 1, so the integrand has
     * degree max|a| + dim - 1 per direction.
     */
    template <int dim>
    unsigned int
    moment_gauss_points(const std::vector<std::array<unsigned int, dim>> &exponents)
    {
      unsigned int degree = 0;
      for (const auto &e : exponents)
      {
        unsigned int total = 0;
        for (const unsigned int k : e)
          total += k;
        degree = std::max(degree, total);
      }
      degree += dim - 1;
      return std::max(2u, (degree + 2) / 2); // 2n - 1 >= degree
    }
  } // namespace

  template <int dim>
  ParticlePoints<dim>::ParticlePoints(
    ParticleSet<dim>                                       &swarm,
    const WeightScheme                                      scheme,
    const unsigned int                                      n_gauss_1d,
    std::function<unsigned int(const dealii::Point<dim> &)> layout,
    const WeightScheme                                      mixed_scheme)
      : swarm(swarm)
      , scheme(scheme)
      , exponents{{moment_exponents<dim>(scheme),
                   mixed_scheme == scheme ? std::vector<std::array<unsigned int, dim>>() :
                                            moment_exponents<dim>(mixed_scheme)}}
      , gauss(swarm.mapping(), n_gauss_1d, std::move(layout))
      , moment_quadrature(
          std::max(moment_gauss_points<dim>(exponents[0]), moment_gauss_points<dim>(exponents[1])))
      , geometry_fe(1)
  {
    geometry_changed();
  }

  template <int dim>
  void
  ParticlePoints<dim>::geometry_changed()
  {
    for (auto &m : moments)
      m.clear();
    fits.clear();
    // FEValues reuses the geometry of a translated cell (cell similarity),
    // wrong once vertices moved: rebuild it.
    geometry = std::make_unique<dealii::FEValues<dim>>(swarm.mapping(),
                                                       geometry_fe,
                                                       moment_quadrature,
                                                       dealii::update_quadrature_points |
                                                         dealii::update_JxW_values);
    gauss.geometry_changed();
  }

  template <int dim>
  void
  ParticlePoints<dim>::particles_changed()
  {
    fits.clear();
  }

  template <int dim>
  void
  ParticlePoints<dim>::reset_counters()
  {
    fitting_time = 0;
  }

  template <int dim>
  const std::vector<double> &
  ParticlePoints<dim>::cell_moments(
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
    const unsigned int                                               set)
  {
    const auto        &exponents = this->exponents[set];
    const unsigned int n_cells   = cell->get_triangulation().n_active_cells();
    if (moments[set].size() != n_cells)
      moments[set].assign(n_cells, {});
    auto &m = moments[set][cell->active_cell_index()];
    if (!m.empty())
      return m;
    const auto [c, h] = local_frame<dim>(cell);
    geometry->reinit(cell);
    m.assign(exponents.size(), 0.);
    double volume = 0;
    for (unsigned int q = 0; q < moment_quadrature.size(); ++q)
    {
      const dealii::Point<dim> xi((geometry->quadrature_point(q) - c) / h);
      volume += geometry->JxW(q);
      for (unsigned int k = 0; k < exponents.size(); ++k)
        m[k] += basis_function<dim>(xi, exponents[k]) * geometry->JxW(q);
    }
    for (double &v : m)
      v /= volume;
    return m;
  }

  namespace
  {
    /**
     * The particles of @p range with their positions, in the lexicographic
     * order of the positions (ties: never, for distinct particles), into
     * @p out: the same order on any number of ranks.
     */
    template <int dim, typename Range, typename Container>
    void
    sort_by_position(const Range &range, Container &out)
    {
      out.clear();
      for (auto p = range.begin(); p != range.end(); ++p)
        out.emplace_back(p->get_location(), p);
      std::sort(out.begin(),
                out.end(),
                [](const auto &a, const auto &b)
                { return lexicographically_before<dim>(a.first, b.first); });
    }
  } // namespace

  template <int dim>
  unsigned int
  ParticlePoints<dim>::moment_set(
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell) const
  {
    return !exponents[1].empty() && swarm.mixed_materials(cell) ? 1 : 0;
  }

  template <int dim>
  double
  ParticlePoints<dim>::collect(
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
  {
    const auto &layout = swarm.layout();
    const auto  range  = swarm.handler().particles_in_cell(cell);
    const auto [c, h]  = local_frame<dim>(cell);

    // In the order of their positions, so that the arithmetic (and any
    // borderline decision) does not depend on how particles are stored,
    // which differs with the number of MPI ranks.
    sort_by_position<dim>(range, order);

    local.clear();
    w0.clear();
    double sum0 = 0;
    for (const auto &[x, particle] : order)
    {
      w0.push_back(particle->get_properties()[layout.reference_weight.first]);
      local.emplace_back((x - c) / h);
      sum0 += w0.back();
    }
    return sum0;
  }

  template <int dim>
  void
  ParticlePoints<dim>::store_weights(const std::vector<double> &weights, const double scale)
  {
    const unsigned int slot = swarm.layout().weight.first;
    for (unsigned int i = 0; i < order.size(); ++i)
      order[i].second->get_properties()[slot] = weights[i] * scale;
  }

  template <int dim>
  bool
  ParticlePoints<dim>::weights_feasible(
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
  {
    if (swarm.handler().n_particles_in_cell(cell) == 0)
      return false;
    if (scheme == WeightScheme::fixed || scheme == WeightScheme::constant ||
        scheme == WeightScheme::gauss)
      return true;
    const auto   start = std::chrono::steady_clock::now();
    const double sum0  = collect(cell);
    for (double &v : w0)
      v /= sum0;
    const unsigned int set = moment_set(cell);
    const bool         feasible =
      fit_weights<dim>(local, w0, exponents[set], cell_moments(cell, set), w, false);
    if (feasible)
    {
      // Keep the weights for the assembly that follows.
      store_weights(w, cell->measure());
      const unsigned int n_cells = cell->get_triangulation().n_active_cells();
      if (fits.size() != n_cells)
        fits.assign(n_cells, Fit::stale);
      fits[cell->active_cell_index()] = Fit::exact;
    }
    fitting_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return feasible;
  }

  template <int dim>
  void
  ParticlePoints<dim>::fit_all()
  {
    dealii::Timer      timer;
    const auto        &triangulation = swarm.triangulation();
    const unsigned int n_cells       = triangulation.n_active_cells();
    if (fits.size() != n_cells)
      fits.assign(n_cells, Fit::stale);
    inexact = 0;
    fallback_centres.clear();
    for (const auto &cell : triangulation.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      Fit &fit = fits[cell->active_cell_index()];
      if (swarm.handler().n_particles_in_cell(cell) == 0)
      {
        fallback_centres.push_back(cell->center());
        fit = Fit::stale;
        continue;
      }
      if (fit == Fit::stale && scheme != WeightScheme::gauss)
      {
        const double sum0   = collect(cell);
        const double volume = cell->measure();
        switch (scheme)
        {
          case WeightScheme::fixed:
            store_weights(w0, 1.);
            fit = Fit::exact;
            break;
          case WeightScheme::constant:
            w.resize(w0.size());
            for (unsigned int i = 0; i < w0.size(); ++i)
              w[i] = w0[i] * volume / sum0;
            store_weights(w, 1.);
            fit = Fit::exact;
            break;
          default:
          {
            for (double &v : w0)
              v /= sum0;
            const unsigned int set = moment_set(cell);
            fit = fit_weights<dim>(local, w0, exponents[set], cell_moments(cell, set), w) ?
                    Fit::exact :
                    Fit::inexact;
            store_weights(w, volume);
          }
        }
      }
      if (fit == Fit::inexact)
        ++inexact;
    }
    fitting_time += timer.wall_time();
  }

  template <int dim>
  void
  ParticlePoints<dim>::fill(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
                            FE::CellIntegrationPoints<dim> &points) const
  {
    const auto &handler = swarm.handler();
    const auto &layout  = swarm.layout();
    const auto  range   = handler.particles_in_cell(cell);
    const auto  n       = static_cast<unsigned int>(std::distance(range.begin(), range.end()));

    if (n == 0)
    {
      // Recorded by fit_all() (fallback_cells()).
      gauss.fill(cell, points);
      return;
    }

    if (scheme == WeightScheme::gauss)
    {
      // Gauss points, each with the material and history of the nearest
      // particle of the cell.
      gauss.fill(cell, points);
      for (unsigned int q = 0; q < points.size(); ++q)
      {
        double best = std::numeric_limits<double>::max();
        for (const auto &particle : range)
        {
          const double d = particle.get_location().distance_square(points.position[q]);
          if (d < best)
          {
            best                 = d;
            const auto props     = particle.get_properties();
            points.material[q]   = static_cast<unsigned int>(props[layout.material.first]);
            points.properties[q] = props.data();
          }
        }
      }
      return;
    }

    const unsigned int c = cell->active_cell_index();
    AssertThrow(c < fits.size() && fits[c] != Fit::stale,
                dealii::ExcMessage("ParticlePoints::fill() on a cell whose weights were not "
                                   "fitted: call fit_all() after the particles or the mesh "
                                   "change"));
    // The sorted order, without allocation for the usual counts.
    using Iterator = typename dealii::Particles::ParticleHandler<dim>::particle_iterator;
    boost::container::small_vector<std::pair<dealii::Point<dim>, Iterator>, 128> sorted;
    sort_by_position<dim>(range, sorted);
    points.resize(n);
    for (unsigned int i = 0; i < n; ++i)
    {
      const auto props     = sorted[i].second->get_properties();
      points.reference[i]  = sorted[i].second->get_reference_location();
      points.position[i]   = sorted[i].first;
      points.material[i]   = static_cast<unsigned int>(props[layout.material.first]);
      points.properties[i] = props.data();
      points.JxW[i]        = props[layout.weight.first];
    }
    points.reconstruction_degree = swarm.parameters().reconstruction_degree;
  }

  template class ParticlePoints<2>;
  template class ParticlePoints<3>;
} // namespace strata::Swarm
