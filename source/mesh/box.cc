#include <algorithm>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>
#include <limits>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/mesh/box.h>

namespace strata::Mesh
{
  void
  BoxParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Geometry");
    prm.declare_entry("Box origin",
                      "0",
                      dealii::Patterns::List(dealii::Patterns::Double(), 1, 3),
                      "Lower corner of the box: one coordinate per "
                      "dimension, or one value for all (length units of the scene, m for "
                      "dimensional scenes). The last coordinate is vertical.");
    prm.declare_entry("Box extent",
                      "1",
                      dealii::Patterns::List(dealii::Patterns::Double(0), 1, 3),
                      "Size of the box in each direction, or one value for "
                      "all (length units).");
    prm.declare_entry("Cells per direction",
                      "1",
                      dealii::Patterns::List(dealii::Patterns::Integer(1), 1, 3),
                      "Coarse cells in each direction (or one value for all) "
                      "before global refinement; use it to keep cells square in an "
                      "elongated box.");
    prm.declare_entry("Global refinement",
                      "4",
                      dealii::Patterns::Integer(0, 12),
                      "Number of times every coarse cell is split in 2^dim. "
                      "The mesh has (Cells per direction) * 2^refinement "
                      "cells per direction.");
    prm.declare_entry("Refinement regions",
                      "",
                      dealii::Patterns::Anything(),
                      "Extra refinement of the initial mesh where a condition holds: "
                      "'levels: condition' entries separated by ';', e.g. "
                      "'2: abs(y - 0.5) < 0.1; 1: abs(y - 0.5) < 0.3'. A cell is refined "
                      "until it has the most levels that a region claiming any of its "
                      "vertices or its centre asks for; neighbouring cells differ by at "
                      "most one level. The conditions are muparser expressions of x, y "
                      "(, z) and may use 'Materials/Constants'. The refinement is made "
                      "once, at the start: a moving box stretches the refined cells with "
                      "the rest, and particles move through them.");
    prm.leave_subsection();
  }

  void
  BoxParameters::parse_parameters(dealii::ParameterHandler &prm,
                                  const Core::PrmReader    &reader,
                                  const unsigned int        dim)
  {
    prm.enter_subsection("Geometry");
    auto o                    = Core::split_list(prm.get("Box origin"));
    auto e                    = Core::split_list(prm.get("Box extent"));
    auto c                    = Core::split_list(prm.get("Cells per direction"));
    global_refinement         = prm.get_integer("Global refinement");
    const std::string regions = prm.get("Refinement regions");
    prm.leave_subsection();

    refinement_regions.clear();
    for (const auto &region : Core::split_list(regions, ';'))
    {
      if (region.empty())
        continue;
      const auto colon = region.find(':');
      const auto bad   = [&](const std::string &why)
      {
        Core::throw_input_error(reader,
                                "Geometry/Refinement regions",
                                "region '" + region + "' " + why);
      };
      if (colon == std::string::npos)
        bad("needs the form 'levels: condition', e.g. '2: abs(y - 0.5) < 0.1'");
      std::string levels = region.substr(0, colon);
      levels.erase(0, levels.find_first_not_of(' '));
      levels.erase(levels.find_last_not_of(' ') + 1);
      if (levels.empty() || levels.find_first_not_of("0123456789") != std::string::npos)
        bad("needs a whole number of extra levels before ':' (got '" + levels + "')");
      const unsigned long n = levels.size() > 2 ? 99 : std::stoul(levels);
      if (n > 8)
        bad("asks for " + levels + " extra levels; at most 8 are allowed");
      std::string condition = region.substr(colon + 1);
      if (condition.find_first_not_of(' ') == std::string::npos)
        bad("has no condition after ':'");
      refinement_regions.emplace_back(static_cast<unsigned int>(n), condition);
    }

    const auto check = [&](std::vector<std::string> &v, const std::string &name)
    {
      if (v.size() == 1)
        v.resize(dim, v[0]);
      if (v.size() != dim)
        Core::throw_input_error(reader,
                                "Geometry/" + name,
                                "has " + std::to_string(v.size()) +
                                  " entries, but 'Dimension = " + std::to_string(dim) + "' needs " +
                                  std::to_string(dim) + " (or one for all)");
    };
    check(o, "Box origin");
    check(e, "Box extent");
    check(c, "Cells per direction");

    origin.clear();
    extent.clear();
    cells.clear();
    for (unsigned int d = 0; d < dim; ++d)
    {
      origin.push_back(std::stod(o[d]));
      extent.push_back(std::stod(e[d]));
      cells.push_back(std::stoul(c[d]));
      if (!(extent[d] > 0))
        Core::throw_input_error(reader,
                                "Geometry/Box extent",
                                "must be positive in every direction");
    }
  }

  unsigned int
  BoxParameters::n_cells(const unsigned int direction) const
  {
    return cells[direction] << global_refinement;
  }

  unsigned int
  BoxParameters::max_extra_levels() const
  {
    unsigned int levels = 0;
    for (const auto &region : refinement_regions)
      levels = std::max(levels, region.first);
    return levels;
  }

  double
  BoxParameters::smallest_cell_side(const unsigned int dim) const
  {
    double h = std::numeric_limits<double>::max();
    for (unsigned int d = 0; d < dim; ++d)
      h = std::min(h, extent[d] / n_cells(d));
    return h / double(1u << max_extra_levels());
  }

  std::string
  face_name(const unsigned int boundary_id, const unsigned int dim)
  {
    static const char *names2[] = {"left", "right", "bottom", "top"};
    static const char *names3[] = {"left", "right", "front", "back", "bottom", "top"};
    return dim == 2 ? names2[boundary_id] : names3[boundary_id];
  }

  std::string
  face_key(const unsigned int boundary_id, const unsigned int dim)
  {
    std::string name = face_name(boundary_id, dim);
    name[0]          = static_cast<char>(std::toupper(name[0]));
    return name;
  }

  template <int dim>
  std::pair<dealii::Point<dim>, dealii::Point<dim>>
  box_corners(const BoxParameters &parameters)
  {
    dealii::Point<dim> lower, upper;
    for (unsigned int d = 0; d < dim; ++d)
    {
      lower[d] = parameters.origin[d];
      upper[d] = parameters.origin[d] + parameters.extent[d];
    }
    return {lower, upper};
  }

  template <int dim>
  unsigned int
  region_level(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
               const unsigned int                                               global_refinement,
               const std::function<unsigned int(const dealii::Point<dim> &)>   &extra_levels)
  {
    unsigned int levels = extra_levels(cell->center());
    for (const unsigned int v : cell->vertex_indices())
      levels = std::max(levels, extra_levels(cell->vertex(v)));
    return global_refinement + levels;
  }

  template <int dim>
  void
  create_box(const BoxParameters                                           &parameters,
             dealii::parallel::distributed::Triangulation<dim>             &triangulation,
             const std::function<unsigned int(const dealii::Point<dim> &)> &extra_levels)
  {
    create_coarse_box<dim>(parameters, triangulation);
    triangulation.refine_global(parameters.global_refinement);
    if (!extra_levels)
      return;
    const unsigned int base = parameters.global_refinement;
    for (unsigned int pass = 0; pass < parameters.max_extra_levels(); ++pass)
    {
      bool any = false;
      for (const auto &cell : triangulation.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        if (static_cast<unsigned int>(cell->level()) < region_level<dim>(cell, base, extra_levels))
        {
          cell->set_refine_flag();
          any = true;
        }
      }
      if (!dealii::Utilities::MPI::logical_or(any, triangulation.get_communicator()))
        break;
      triangulation.execute_coarsening_and_refinement();
    }
  }

  template <int dim>
  void
  create_coarse_box(const BoxParameters                               &parameters,
                    dealii::parallel::distributed::Triangulation<dim> &triangulation)
  {
    const auto [lower, upper] = box_corners<dim>(parameters);
    dealii::GridGenerator::subdivided_hyper_rectangle(triangulation,
                                                      parameters.cells,
                                                      lower,
                                                      upper,
                                                      /*colorize=*/true);
  }

  template void
  create_coarse_box<2>(const BoxParameters &, dealii::parallel::distributed::Triangulation<2> &);
  template void
  create_coarse_box<3>(const BoxParameters &, dealii::parallel::distributed::Triangulation<3> &);
  template std::pair<dealii::Point<2>, dealii::Point<2>>
  box_corners<2>(const BoxParameters &);
  template std::pair<dealii::Point<3>, dealii::Point<3>>
  box_corners<3>(const BoxParameters &);
  template unsigned int
  region_level<2>(const typename dealii::Triangulation<2>::active_cell_iterator &,
                  unsigned int,
                  const std::function<unsigned int(const dealii::Point<2> &)> &);
  template unsigned int
  region_level<3>(const typename dealii::Triangulation<3>::active_cell_iterator &,
                  unsigned int,
                  const std::function<unsigned int(const dealii::Point<3> &)> &);
  template void
  create_box<2>(const BoxParameters &,
                dealii::parallel::distributed::Triangulation<2> &,
                const std::function<unsigned int(const dealii::Point<2> &)> &);
  template void
  create_box<3>(const BoxParameters &,
                dealii::parallel::distributed::Triangulation<3> &,
                const std::function<unsigned int(const dealii::Point<3> &)> &);
} // namespace strata::Mesh
