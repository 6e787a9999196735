#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <limits>
#include <strata/core/named_list.h>
#include <strata/mesh/adaptivity.h>

namespace strata::Mesh
{
  std::string
  to_string(const RefinementCriterion criterion)
  {
    switch (criterion)
    {
      case RefinementCriterion::material_interface:
        return "material interface";
      case RefinementCriterion::viscosity:
        return "viscosity";
      case RefinementCriterion::strain_rate:
        return "strain rate";
      case RefinementCriterion::velocity:
        return "velocity";
      case RefinementCriterion::temperature:
        return "temperature";
    }
    return "";
  }

  bool
  AdaptivityParameters::uses(const RefinementCriterion criterion) const
  {
    return std::find(criteria.begin(), criteria.end(), criterion) != criteria.end();
  }

  void
  AdaptivityParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Adaptivity");
    prm.declare_entry("Interval",
                      "0",
                      dealii::Patterns::Integer(0),
                      "Adapt the mesh (refine and coarsen) after every this many time "
                      "steps; 0: never during the run. Particles, the temperature and the "
                      "Stokes solution (the next solve's initial guess) move to the new "
                      "cells; the population control then fills sparse children, thins "
                      "merged cells and fits the weights of every cell "
                      "(doc/adaptivity.md).");
    prm.declare_entry("Initial adaptation steps",
                      "0",
                      dealii::Patterns::Integer(0, 12),
                      "Adaptations of the initial mesh before the first solve, on the "
                      "criteria that need no flow (material interface, temperature).");
    prm.declare_entry("Minimum refinement level",
                      "0",
                      dealii::Patterns::Integer(0, 12),
                      "No cell is coarsened below this level (levels count like "
                      "'Geometry/Global refinement': 0 is a cell of 'Cells per "
                      "direction').");
    prm.declare_entry("Maximum refinement level",
                      "0",
                      dealii::Patterns::Integer(0, 12),
                      "No cell is refined beyond this level; at least 'Geometry/Global "
                      "refinement' when adapting.");
    prm.declare_entry("Refine fraction",
                      "0.3",
                      dealii::Patterns::Double(0, 1),
                      "Fraction of the cells, those with the largest indicator, flagged "
                      "for refinement at each adaptation (before the level limits).");
    prm.declare_entry("Coarsen fraction",
                      "0.5",
                      dealii::Patterns::Double(0, 1),
                      "Fraction of the cells, those with the smallest indicator, flagged "
                      "for coarsening (a parent is coarsened only when all its children "
                      "are).");
    prm.declare_entry("Maximum number of cells",
                      "0",
                      dealii::Patterns::Integer(0),
                      "Refine less where the mesh would exceed this many cells; 0: no "
                      "limit.");
    prm.declare_entry("Criteria",
                      "material interface",
                      dealii::Patterns::Anything(),
                      "What the indicator looks at, a comma-separated list of: 'material "
                      "interface' (cells whose particles carry more than one material, and "
                      "their face neighbours), 'viscosity' (log10 of the largest over the "
                      "smallest viscosity at the cell's integration points in the last "
                      "solve: a jump inside the cell), 'strain rate' (cell diameter times the "
                      "second invariant of the strain rate at the centre), 'velocity' "
                      "(Kelly's estimator on the velocity, an error indicator), 'temperature' "
                      "(Kelly's estimator on T). Each is divided by its largest value, "
                      "then they are summed with 'Criterion weights'.");
    prm.declare_entry("Criterion weights",
                      "",
                      dealii::Patterns::Anything(),
                      "One non-negative weight per criterion (empty: 1 each).");
    prm.leave_subsection();
  }

  void
  AdaptivityParameters::parse_parameters(dealii::ParameterHandler &prm,
                                         const Core::PrmReader    &reader,
                                         const unsigned int        global_refinement)
  {
    prm.enter_subsection("Adaptivity");
    interval                      = prm.get_integer("Interval");
    initial_steps                 = prm.get_integer("Initial adaptation steps");
    min_level                     = prm.get_integer("Minimum refinement level");
    max_level                     = prm.get_integer("Maximum refinement level");
    refine_fraction               = prm.get_double("Refine fraction");
    coarsen_fraction              = prm.get_double("Coarsen fraction");
    max_cells                     = prm.get_integer("Maximum number of cells");
    const std::string names       = prm.get("Criteria");
    const std::string weight_list = prm.get("Criterion weights");
    prm.leave_subsection();

    criteria.clear();
    for (const auto &name : Core::split_list(names))
    {
      bool found = false;
      for (const auto c : {RefinementCriterion::material_interface,
                           RefinementCriterion::viscosity,
                           RefinementCriterion::strain_rate,
                           RefinementCriterion::velocity,
                           RefinementCriterion::temperature})
        if (name == to_string(c))
        {
          if (uses(c))
            Core::throw_input_error(reader, "Adaptivity/Criteria", "names '" + name + "' twice");
          criteria.push_back(c);
          found = true;
        }
      if (!found)
        Core::throw_input_error(reader,
                                "Adaptivity/Criteria",
                                "has '" + name +
                                  "'; expected 'material interface', 'viscosity', 'strain "
                                  "rate', 'velocity' or 'temperature'");
    }
    weights.assign(criteria.size(), 1.);
    const auto w = Core::split_list(weight_list);
    if (!(w.size() == 1 && w[0].empty()) && !w.empty())
    {
      if (w.size() != criteria.size())
        Core::throw_input_error(reader,
                                "Adaptivity/Criterion weights",
                                "has " + std::to_string(w.size()) + " entries for " +
                                  std::to_string(criteria.size()) + " criteria");
      for (unsigned int i = 0; i < w.size(); ++i)
      {
        weights[i] = Core::parse_number(w[i], reader, "Adaptivity/Criterion weights");
        if (!(weights[i] >= 0))
          Core::throw_input_error(reader,
                                  "Adaptivity/Criterion weights",
                                  "has " + w[i] + "; weights must be non-negative");
      }
    }

    if (!enabled())
    {
      // Every other parameter of the subsection acts on adaptations only.
      std::vector<std::string> unused;
      for (const auto &path : reader.set_paths_under("Adaptivity/"))
        if (path != "Adaptivity/Interval" && path != "Adaptivity/Initial adaptation steps")
          unused.push_back(path);
      if (unused.empty())
        return;
      const std::string list = Core::quoted_list(unused);
      const std::string verb = unused.size() == 1 ? " has" : " have";
      if (reader.is_set("Adaptivity/Interval"))
        reader.warn("Adaptivity/Interval",
                    "is 0 and there are no initial adaptation steps: the mesh does not "
                    "adapt, so " +
                      list + verb + " no effect");
      else
        Core::throw_input_error(reader,
                                "Adaptivity/Interval",
                                "is not set (0: the mesh does not adapt), so " + list +
                                  " would have no effect; set 'Adaptivity/Interval' (e.g. 5) "
                                  "or 'Initial adaptation steps'");
      return;
    }
    if (criteria.empty())
      Core::throw_input_error(reader,
                              "Adaptivity/Criteria",
                              "is empty, but 'Adaptivity/Interval' or 'Initial adaptation "
                              "steps' asks for adaptation");
    if (max_level < global_refinement)
      Core::throw_input_error(reader,
                              "Adaptivity/Maximum refinement level",
                              "is " + std::to_string(max_level) +
                                ", below 'Geometry/Global refinement' (" +
                                std::to_string(global_refinement) +
                                "); set it to the finest level the mesh may reach");
    if (min_level > max_level)
      Core::throw_input_error(reader,
                              "Adaptivity/Minimum refinement level",
                              "is " + std::to_string(min_level) +
                                ", above 'Maximum refinement level' (" + std::to_string(max_level) +
                                ")");
    if (refine_fraction + coarsen_fraction > 1)
      Core::throw_input_error(reader,
                              "Adaptivity/Refine fraction",
                              "plus 'Coarsen fraction' is " +
                                Core::format_number(refine_fraction + coarsen_fraction) +
                                "; together they can flag at most all cells (1)");
  }

  namespace
  {
    /**
     * For a test that holds at @p lo and, once it fails, fails for every
     * larger value: the largest value in [lo, hi] where it holds, by
     * bisection to the resolution of double (the values tested are the
     * thresholds of the marking, each one MPI sum).
     */
    template <typename Test>
    double
    last_passing(double lo, double hi, const Test &passes)
    {
      for (unsigned int i = 0; i < 64 && lo < hi; ++i)
      {
        const double t = 0.5 * (lo + hi);
        if (t <= lo || t >= hi)
          break;
        (passes(t) ? lo : hi) = t;
      }
      return passes(hi) ? hi : lo;
    }
  } // namespace

  template <int dim>
  AdaptationReport
  mark_cells(dealii::parallel::distributed::Triangulation<dim>                     &triangulation,
             const dealii::Vector<float>                                           &indicator,
             const AdaptivityParameters                                            &parameters,
             const std::function<unsigned int(
               const typename dealii::Triangulation<dim>::active_cell_iterator &)> &floor_level)
  {
    AdaptationReport report;
    const MPI_Comm   comm = triangulation.get_communicator();
    const auto       n    = triangulation.n_global_active_cells();

    // The owned cells' values, and how many of all ranks' pass a test.
    std::vector<float> values;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        values.push_back(indicator[cell->active_cell_index()]);
    const auto count = [&](const auto &test)
    {
      unsigned long long k = 0;
      for (const float v : values)
        k += test(v) ? 1 : 0;
      return dealii::Utilities::MPI::sum(k, comm);
    };
    double lowest = std::numeric_limits<double>::max(), highest = -lowest;
    for (const float v : values)
    {
      lowest  = std::min(lowest, static_cast<double>(v));
      highest = std::max(highest, static_cast<double>(v));
    }
    lowest  = dealii::Utilities::MPI::min(lowest, comm);
    highest = dealii::Utilities::MPI::max(highest, comm);

    // The largest threshold that at least n_refine cells reach, and the
    // smallest that at least n_coarsen cells stay below, by bisection: cells
    // of equal value are flagged together (a material interface indicator
    // is 0 or 1).
    unsigned long long n_refine = std::llround(parameters.refine_fraction * n);
    if (parameters.max_cells > 0)
    {
      const unsigned long long room =
        parameters.max_cells > n ? (parameters.max_cells - n) / ((1u << dim) - 1) : 0;
      n_refine = std::min(n_refine, room);
    }
    const unsigned long long n_coarsen = std::llround(parameters.coarsen_fraction * n);
    double                   refine_at = std::numeric_limits<double>::max();
    if (n_refine > 0)
      refine_at = last_passing(lowest,
                               highest,
                               [&](const double t) {
                                 return count([t](const float v) { return v >= t; }) >= n_refine;
                               });
    // The same on -t: the smallest t with n_coarsen cells at or below it.
    double coarsen_at = -std::numeric_limits<double>::max();
    if (n_coarsen > 0)
      coarsen_at =
        -last_passing(-highest,
                      -lowest,
                      [&](const double t)
                      { return count([t](const float v) { return v <= -t; }) >= n_coarsen; });
    // Then the limits: a cell below its floor is refined; none above the
    // maximum level, none coarsened at or below its floor.
    for (const auto &cell : triangulation.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      cell->clear_refine_flag();
      cell->clear_coarsen_flag();
      const double       v     = indicator[cell->active_cell_index()];
      const unsigned int level = cell->level();
      const unsigned int floor =
        std::max(parameters.min_level, floor_level ? floor_level(cell) : 0u);
      // A cell with nothing to resolve (0) is refined only to its floor.
      const bool wanted = v >= refine_at && v > 0;
      if (level < std::min(floor, parameters.max_level) || (wanted && level < parameters.max_level))
        cell->set_refine_flag();
      else if (!wanted && v <= coarsen_at && level > floor)
        cell->set_coarsen_flag();
    }
    triangulation.prepare_coarsening_and_refinement();
    unsigned long long refined = 0, coarsened = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        refined += cell->refine_flag_set() ? 1 : 0;
        coarsened += cell->coarsen_flag_set() ? 1 : 0;
      }
    report.refined   = dealii::Utilities::MPI::sum(refined, comm);
    report.coarsened = dealii::Utilities::MPI::sum(coarsened, comm);
    return report;
  }

  template AdaptationReport
  mark_cells<2>(dealii::parallel::distributed::Triangulation<2> &,
                const dealii::Vector<float> &,
                const AdaptivityParameters &,
                const std::function<
                  unsigned int(const typename dealii::Triangulation<2>::active_cell_iterator &)> &);
  template AdaptationReport
  mark_cells<3>(dealii::parallel::distributed::Triangulation<3> &,
                const dealii::Vector<float> &,
                const AdaptivityParameters &,
                const std::function<
                  unsigned int(const typename dealii::Triangulation<3>::active_cell_iterator &)> &);
} // namespace strata::Mesh
