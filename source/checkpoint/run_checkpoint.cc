// Checkpoints of a run: what is written, and how a run resumes from it
// (doc/restart.md).

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <cstdio>
#include <cstdlib>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/solution_transfer.h>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <strata/checkpoint/resume_parameters.h>
#include <strata/checkpoint/run_checkpoint.h>
#include <strata/core/input_error.h>
#include <strata/core/parameter_printer.h>
#include <type_traits>

namespace strata::Checkpoint
{
  namespace
  {
    /**
     * The rank-independent state as lines "key = value"; numbers in C99
     * hexadecimal notation, so that they read back bit for bit.
     */
    class Record
    {
    public:
      void
      set(const std::string &key, const double value)
      {
        char text[64];
        std::snprintf(text, sizeof(text), "%a", value);
        values[key] = text;
      }

      void
      set_text(const std::string &key, const std::string &value)
      {
        values[key] = value;
      }

      double
      number(const std::string &key) const
      {
        return std::strtod(text(key).c_str(), nullptr);
      }

      std::string
      text(const std::string &key) const
      {
        const auto it = values.find(key);
        if (it == values.end())
          throw Core::RunError("the checkpoint's state.txt lacks '" + key + "'");
        return it->second;
      }

      const std::map<std::string, std::string> &
      entries() const
      {
        return values;
      }

      std::string
      str() const
      {
        std::ostringstream out;
        for (const auto &[key, value] : values)
          out << key << " = " << value << '\n';
        return out.str();
      }

      static Record
      parse(const std::string &text)
      {
        Record             r;
        std::istringstream in(text);
        std::string        line;
        while (std::getline(in, line))
        {
          const auto eq = line.find(" = ");
          if (eq != std::string::npos)
            r.values[line.substr(0, eq)] = line.substr(eq + 3);
        }
        return r;
      }

    private:
      std::map<std::string, std::string> values;
    };

    /** What only this rank knows: its local mesh, the exact vertices of
     * every active cell (artificial ones included) by CellId. Read back only
     * on the same number of ranks. (The weights that population control
     * fitted and the next assembly reuses need not be kept: refitting the
     * same particles gives the same weights, measured bit for bit.) */
    struct RankState
    {
      std::vector<std::string> cells;
      std::vector<double>      vertices;

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int)
      {
        archive &cells;
        archive &vertices;
      }
    };

    std::string
    read_file(const std::string &name)
    {
      std::ifstream in(name, std::ios::binary);
      if (!in)
        throw Core::RunError("cannot read " + name);
      std::ostringstream s;
      s << in.rdbuf();
      return s.str();
    }

    /** "" or what went wrong. */
    std::string
    write_file(const std::string &name, const std::string &contents)
    {
      std::ofstream out(name, std::ios::binary);
      out << contents;
      out.close();
      return out ? "" : "cannot write " + name + " (disk full?)";
    }

    void
    throw_if_any(const std::string &problem, MPI_Comm comm)
    {
      for (const auto &p : dealii::Utilities::MPI::all_gather(comm, problem))
        if (!p.empty())
          throw Core::RunError("the checkpoint could not be written: " + p);
    }

    std::string
    rank_file(const std::string &folder, const unsigned int rank)
    {
      std::ostringstream s;
      s << folder << "/rank-" << std::setw(4) << std::setfill('0') << rank << ".bin";
      return s.str();
    }

    /** A Core::StateVisitor that calls @p visit(name, member). */
    template <typename Visit>
    struct VisitorOf : public Core::StateVisitor
    {
      explicit VisitorOf(Visit &visit)
          : f(visit)
      {
      }
      void
      visit(const std::string &name, double &value) override
      {
        f(name, value);
      }
      void
      visit(const std::string &name, unsigned int &value) override
      {
        f(name, value);
      }
      void
      visit(const std::string &name, unsigned long &value) override
      {
        f(name, value);
      }
      void
      visit(const std::string &name, unsigned long long &value) override
      {
        f(name, value);
      }
      void
      visit(const std::string &name, bool &value) override
      {
        f(name, value);
      }
      Visit &f;
    };

    /** Call @p visit(name, member) for every field of @p c a checkpoint
     * keeps (one list for writing and reading). */
    template <typename Census, typename Visit>
    void
    visit_census(Census &c, Visit &&visit)
    {
      visit("census_particles", c.n_particles);
      visit("census_min_per_cell", c.min_per_cell);
      visit("census_max_per_cell", c.max_per_cell);
      visit("census_mean_per_cell", c.mean_per_cell);
      visit("census_added", c.added);
      visit("census_split", c.split);
      visit("census_removed", c.removed);
      visit("census_lost", c.lost);
      visit("census_from_layout", c.from_layout);
      visit("census_mixed_cells", c.mixed_cells);
      visit("census_particles_in_mixed_cells", c.particles_in_mixed_cells);
      visit("census_advect_seconds", c.advect_seconds);
      visit("census_sort_seconds", c.sort_seconds);
      visit("census_control_seconds", c.control_seconds);
    }

    /** Call @p visit(name, member) for every scalar of the time state a
     * checkpoint keeps (the stepper's and the steady-state test's own
     * lists), so that writing and reading share one list. */
    template <int dim, typename Visit>
    void
    visit_time_state(const RunState<dim> &state, Visit &visit)
    {
      VisitorOf<Visit> adapter{visit};
      state.time_stepper->visit_state(adapter);
      state.steady_state->visit_state(adapter);
    }
  } // namespace

  template <int dim>
  void
  write_checkpoint(CheckpointStore                  &store,
                   const RunState<dim>              &state,
                   const unsigned int                step,
                   const double                      time,
                   const double                      dt,
                   const double                      wall_seconds,
                   MPI_Comm                          comm,
                   const dealii::ConditionalOStream &out)
  {
    dealii::Timer      timer;
    const unsigned int rank          = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks       = dealii::Utilities::MPI::n_mpi_processes(comm);
    const std::string  folder        = store.begin(step);
    auto              &triangulation = *state.triangulation;

    // Data attached to the cells, read back in the same order by
    // Resume::restore_fields().
    if (state.swarm)
      state.swarm->handler().prepare_for_serialization();
    dealii::parallel::distributed::SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::BlockVector>
      stokes(*state.stokes_dofs);
    stokes.prepare_for_serialization(*state.ghosted_solution);
    if (state.temperature)
      state.temperature->prepare_for_serialization();
    if (state.free_surface)
      state.free_surface->prepare_for_serialization();
    triangulation.save(folder + "/mesh");

    RankState local;
    for (const auto &cell : triangulation.active_cell_iterators())
    {
      local.cells.push_back(cell->id().to_string());
      for (unsigned int v = 0; v < cell->n_vertices(); ++v)
        for (unsigned int d = 0; d < dim; ++d)
          local.vertices.push_back(cell->vertex(v)[d]);
    }
    {
      std::ostringstream              bytes;
      boost::archive::binary_oarchive archive(bytes);
      archive << local;
      throw_if_any(write_file(rank_file(folder, rank), bytes.str()), comm);
    }

    // The rank-independent state, written by rank 0.
    std::vector<unsigned long long> id_counters =
      dealii::Utilities::MPI::gather(comm,
                                     static_cast<unsigned long long>(
                                       state.swarm ? state.swarm->id_counter() : 0),
                                     0);
    std::string problem;
    if (rank == 0)
    {
      Record r;
      r.set("dimension", dim);
      r.set_text("element", state.element);
      r.set("ranks", n_ranks);
      r.set("step", step);
      r.set("time", time);
      r.set("dt", dt);
      const auto save = [&r](const std::string &name, const auto &value)
      { r.set(name, static_cast<double>(value)); };
      visit_time_state(state, save);
      r.set("wall_seconds", wall_seconds);
      for (unsigned int d = 0; d < dim; ++d)
      {
        r.set("box_lower_" + std::to_string(d), state.box->lower()[d]);
        r.set("box_upper_" + std::to_string(d), state.box->upper()[d]);
      }
      visit_census(*state.census, save);
      if (state.free_surface)
        r.set("free_surface_positions", 1.);
      for (unsigned int p = 0; p < n_ranks; ++p)
        r.set("particle_id_counter_" + std::to_string(p), id_counters[p]);
      if (state.temperature)
      {
        r.set("temperature_last_dt", state.temperature->last_time_step());
        r.set("temperature_previous_dt", state.temperature->previous_time_step());
        r.set("temperature_iterations", state.temperature_report->iterations);
        r.set("temperature_seconds", state.temperature_report->seconds);
        r.set("temperature_artificial_viscosity",
              state.temperature_report->max_artificial_viscosity);
        r.set("coupling_iterations", state.temperature_report->coupling_iterations);
        r.set("coupling_change", state.temperature_report->coupling_change);
      }
      std::ostringstream prm;
      Core::print_documented_parameters(*state.resolved, prm);
      for (const auto &[name, contents] : std::vector<std::pair<std::string, std::string>>{
             {"state.txt", r.str()},
             {"statistics.csv", state.statistics->save()},
             {"pvd.txt", state.pvd->save()},
             {"parameters.txt", to_text(flatten_parameters(*state.resolved))},
             {"parameters.prm", prm.str()}})
        if (problem.empty())
          problem = write_file(folder + "/" + name, contents);
    }
    // Tracers are followed on every rank alike; rank 0 writes them.
    if (rank == 0 && state.tracers && problem.empty())
      problem = write_file(folder + "/tracers.txt", state.tracers->save());
    throw_if_any(problem, comm);

    const std::uint64_t bytes = store.commit(step);
    out << "Checkpoint of step " << step << " (t = " << time
        << ") written: " << std::setprecision(3) << bytes / 1e6 << " MB in " << timer.wall_time()
        << " s" << std::setprecision(6) << std::endl;
  }

  template <int dim>
  Resume<dim>::Resume(const CheckpointStore            &store,
                      const dealii::ParameterHandler   &resolved,
                      const std::string                &element,
                      MPI_Comm                          comm,
                      const dealii::ConditionalOStream &out)
      : comm(comm)
  {
    std::ostringstream log;
    slot = store.newest_valid(log);
    out << log.str();

    // Every rank reads the small files (the checkpoint folder is shared, as
    // the mesh file must be).
    const auto        saved    = from_text(read_file(slot + "/parameters.txt"));
    const std::string mismatch = check_resume_parameters(saved, flatten_parameters(resolved));
    if (!mismatch.empty())
      throw Core::InputError("--resume: the checkpoint " + slot +
                             " cannot continue this run: " + mismatch);
    const Record r = Record::parse(read_file(slot + "/state.txt"));
    record         = r.entries();
    if (static_cast<int>(number("dimension")) != dim || r.text("element") != element)
      throw Core::InputError("--resume: the checkpoint " + slot + " is of a " +
                             std::to_string(static_cast<int>(number("dimension"))) + "D " +
                             r.text("element") + " run, this run is " + std::to_string(dim) + "D " +
                             element);
    saved_ranks  = number("ranks");
    step         = number("step");
    time         = number("time");
    dt           = number("dt");
    wall_seconds = number("wall_seconds");
  }

  template <int dim>
  double
  Resume<dim>::number(const std::string &key) const
  {
    const auto it = record.find(key);
    if (it == record.end())
      throw Core::RunError("the checkpoint's state.txt lacks '" + key + "'");
    return std::strtod(it->second.c_str(), nullptr);
  }

  template <int dim>
  void
  Resume<dim>::restore_time_state(const RunState<dim> &state) const
  {
    const auto load = [this](const std::string &name, auto &value)
    { value = static_cast<std::remove_reference_t<decltype(value)>>(number(name)); };
    visit_time_state(state, load);
    visit_census(*state.census, load);
  }

  template <int dim>
  void
  Resume<dim>::restore_mesh(const Mesh::BoxParameters &box, const RunState<dim> &state) const
  {
    // p4est keeps the refinement of the coarse mesh, not the vertices, so
    // the box motion is applied again; on the same number of ranks the
    // saved vertices then replace the moved ones bit for bit.
    auto &triangulation = *state.triangulation;
    Mesh::create_coarse_box<dim>(box, triangulation);
    triangulation.load(slot + "/mesh");
    dealii::Point<dim> lower, upper;
    for (unsigned int d = 0; d < dim; ++d)
    {
      lower[d] = number("box_lower_" + std::to_string(d));
      upper[d] = number("box_upper_" + std::to_string(d));
    }
    if (state.box->moves())
      state.box->move_to(triangulation, lower, upper);
    if (saved_ranks != dealii::Utilities::MPI::n_mpi_processes(comm))
      return;
    RankState          local;
    std::istringstream bytes(
      read_file(rank_file(slot, dealii::Utilities::MPI::this_mpi_process(comm))));
    boost::archive::binary_iarchive archive(bytes);
    archive >> local;
    std::map<std::string, unsigned int> index;
    for (unsigned int i = 0; i < local.cells.size(); ++i)
      index[local.cells[i]] = i;
    const unsigned int n_v = dealii::GeometryInfo<dim>::vertices_per_cell;
    for (const auto &cell : triangulation.active_cell_iterators())
    {
      const auto it = index.find(cell->id().to_string());
      if (it == index.end())
        continue;
      for (unsigned int v = 0; v < n_v; ++v)
        for (unsigned int d = 0; d < dim; ++d)
          cell->vertex(v)[d] = local.vertices[(it->second * n_v + v) * dim + d];
    }
  }

  template <int dim>
  void
  Resume<dim>::restore_fields(const RunState<dim> &state, const bool write_pvd) const
  {
    const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    // The cell data, in the order of write_checkpoint().
    if (state.swarm)
    {
      auto &handler = state.swarm->handler();
      handler.deserialize();
      handler.update_cached_numbers();
      if (saved_ranks == n_ranks)
        state.swarm->set_id_counter(number("particle_id_counter_" + std::to_string(rank)));
      else
      {
        // New ids above every id in use.
        unsigned long long top = 0;
        for (unsigned int p = 0; p < saved_ranks; ++p)
          top = std::max<unsigned long long>(top,
                                             number("particle_id_counter_" + std::to_string(p)) *
                                                 saved_ranks +
                                               p);
        state.swarm->set_id_counter((top + n_ranks) / n_ranks);
      }
    }
    dealii::parallel::distributed::SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::BlockVector>
      stokes(*state.stokes_dofs);
    stokes.deserialize(*state.solution);
    *state.ghosted_solution = *state.solution;
    if (state.temperature)
    {
      state.temperature->deserialize(number("temperature_last_dt"),
                                     number("temperature_previous_dt"));
      state.temperature_report->iterations = number("temperature_iterations");
      state.temperature_report->seconds    = number("temperature_seconds");
      state.temperature_report->max_artificial_viscosity =
        number("temperature_artificial_viscosity");
      state.temperature_report->coupling_iterations = number("coupling_iterations");
      state.temperature_report->coupling_change     = number("coupling_change");
    }
    // Last, as written; on the same ranks it repeats restore_mesh()'s
    // vertices bit for bit.
    if (state.free_surface && keeps_free_surface())
      state.free_surface->deserialize();

    // The series continue; rows and entries after the checkpoint are dropped.
    state.statistics->load(read_file(slot + "/statistics.csv"));
    state.pvd->load(read_file(slot + "/pvd.txt"));
    if (write_pvd)
    {
      std::string problem;
      if (rank == 0)
        try
        {
          state.pvd->write();
        }
        catch (const Core::RunError &e)
        {
          problem = e.what();
        }
      // Every rank stops alike, not only the one that writes.
      problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
      if (!problem.empty())
        throw Core::RunError(problem);
    }
    if (state.tracers)
      state.tracers->load(read_file(slot + "/tracers.txt"));
  }

  template <int dim>
  std::string
  Resume<dim>::summary(const double seconds) const
  {
    std::ostringstream s;
    s << "Resumed from " << slot << " (step " << step << ", t = " << time << ", written on "
      << saved_ranks << " rank(s)) in " << seconds << " s";
    return s.str();
  }

  template void
  write_checkpoint<2>(CheckpointStore &,
                      const RunState<2> &,
                      unsigned int,
                      double,
                      double,
                      double,
                      MPI_Comm,
                      const dealii::ConditionalOStream &);
  template void
  write_checkpoint<3>(CheckpointStore &,
                      const RunState<3> &,
                      unsigned int,
                      double,
                      double,
                      double,
                      MPI_Comm,
                      const dealii::ConditionalOStream &);
  template class Resume<2>;
  template class Resume<3>;
} // namespace strata::Checkpoint
