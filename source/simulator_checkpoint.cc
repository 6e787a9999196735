// The Simulator's checkpoints: what is written, and how a run resumes from
// it (doc/restart.md).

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
#include <type_traits>
#include <strata/checkpoint/resume_parameters.h>
#include <strata/core/input_error.h>
#include <strata/core/parameter_printer.h>
#include <strata/mesh/box.h>
#include <strata/simulator.h>

namespace strata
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
          throw Core::RunError("the checkpoint's state.txt lacks '" + key +
                               "'");
        return it->second;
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
      s << folder << "/rank-" << std::setw(4) << std::setfill('0') << rank
        << ".bin";
      return s.str();
    }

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
      visit("census_advect_seconds", c.advect_seconds);
      visit("census_sort_seconds", c.sort_seconds);
      visit("census_control_seconds", c.control_seconds);
    }
  } // namespace

  template <int dim>
  template <typename Visit>
  void
  Simulator<dim>::visit_time_state(Visit &&visit)
  {
    visit("last_crossing_time", last_crossing_time);
    visit("last_max_speed", last_max_speed);
    visit("last_speed_step", last_speed_step);
    visit("capped_steps", capped_steps);
    visit("next_change", next_change);
    visit("last_vrms", last_vrms);
    visit("last_nusselt", last_nusselt);
    visit("current_nusselt", current_nusselt);
    visit("steady_steps", steady_steps);
  }

  template <int dim>
  void
  Simulator<dim>::write_checkpoint(const unsigned int step,
                                   const double       time,
                                   const double       dt)
  {
    dealii::Timer      timer;
    const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const std::string  folder  = checkpoints.begin(step);

    // Data attached to the cells, read back in the same order by resume().
    if (lagrangian)
      lagrangian->swarm().handler().prepare_for_serialization();
    dealii::parallel::distributed::
      SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::BlockVector>
        stokes(dofs.dof_handler());
    stokes.prepare_for_serialization(ghosted_solution);
    if (temperature)
      temperature->prepare_for_serialization();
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
                                       lagrangian ?
                                         lagrangian->swarm().id_counter() :
                                         0),
                                     0);
    std::string problem;
    if (rank == 0)
    {
      Record r;
      r.set("dimension", dim);
      r.set_text("element", FE::to_string(dofs.element()));
      r.set("ranks", n_ranks);
      r.set("step", step);
      r.set("time", time);
      r.set("dt", dt);
      const auto save = [&r](const std::string &name, const auto &value) {
        r.set(name, static_cast<double>(value));
      };
      visit_time_state(save);
      r.set("wall_seconds", wall_clock.wall_time() + wall_offset);
      for (unsigned int d = 0; d < dim; ++d)
      {
        r.set("box_lower_" + std::to_string(d), box->lower()[d]);
        r.set("box_upper_" + std::to_string(d), box->upper()[d]);
      }
      visit_census(census, save);
      for (unsigned int p = 0; p < n_ranks; ++p)
        r.set("particle_id_counter_" + std::to_string(p), id_counters[p]);
      if (temperature)
      {
        r.set("temperature_last_dt", temperature->last_time_step());
        r.set("temperature_iterations", temperature_report.iterations);
        r.set("temperature_seconds", temperature_report.seconds);
      }
      std::ostringstream prm;
      Core::print_documented_parameters(resolved, prm);
      for (const auto &[name, contents] :
           std::vector<std::pair<std::string, std::string>>{
             {"state.txt", r.str()},
             {"statistics.csv", statistics.save()},
             {"pvd.txt", pvd.save()},
             {"parameters.txt",
              Checkpoint::to_text(Checkpoint::flatten_parameters(resolved))},
             {"parameters.prm", prm.str()}})
        if (problem.empty())
          problem = write_file(folder + "/" + name, contents);
    }
    // Tracers are followed on every rank alike; rank 0 writes them.
    if (rank == 0 && tracers && problem.empty())
      problem = write_file(folder + "/tracers.txt", tracers->save());
    throw_if_any(problem, comm);

    const std::uint64_t bytes = checkpoints.commit(step);
    pcout << "Checkpoint of step " << step << " (t = " << time
          << ") written: " << std::setprecision(3) << bytes / 1e6 << " MB in "
          << timer.wall_time() << " s" << std::setprecision(6) << std::endl;
  }

  template <int dim>
  void
  Simulator<dim>::resume(unsigned int &step, double &time, double &dt)
  {
    dealii::Timer      timer;
    const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);

    std::ostringstream log;
    const std::string  slot = checkpoints.newest_valid(log);
    pcout << log.str();

    // Every rank reads the small files (the checkpoint folder is shared, as
    // the mesh file must be).
    const auto saved =
      Checkpoint::from_text(read_file(slot + "/parameters.txt"));
    const std::string mismatch =
      Checkpoint::check_resume_parameters(saved,
                                          Checkpoint::flatten_parameters(
                                            resolved));
    if (!mismatch.empty())
      throw Core::InputError("--resume: the checkpoint " + slot +
                             " cannot continue this run: " + mismatch);
    const Record r = Record::parse(read_file(slot + "/state.txt"));
    if (static_cast<int>(r.number("dimension")) != dim ||
        r.text("element") != FE::to_string(dofs.element()))
      throw Core::InputError(
        "--resume: the checkpoint " + slot + " is of a " +
        std::to_string(static_cast<int>(r.number("dimension"))) + "D " +
        r.text("element") + " run, this run is " + std::to_string(dim) + "D " +
        FE::to_string(dofs.element()));
    const unsigned int saved_ranks = r.number("ranks");
    const bool         same_ranks  = saved_ranks == n_ranks;

    // Accepted: only now is anything written into the output directory.
    prepare_output(true);

    step               = r.number("step");
    time               = r.number("time");
    dt                 = r.number("dt");
    const auto load = [&r](const std::string &name, auto &value) {
      value = static_cast<std::remove_reference_t<decltype(value)>>(r.number(name));
    };
    visit_time_state(load);
    visit_census(census, load);
    wall_offset = r.number("wall_seconds");
    if (next_change > 0)
      scene.material_model = Scenes::make_material_model<dim>(
        parameters.scene.timed.changes[next_change - 1].materials,
        parameters.swarm.enabled() ? &properties : nullptr);

    // The mesh: p4est keeps the refinement of the coarse mesh, not the
    // vertices, so the box motion is applied again; on the same number of
    // ranks the saved vertices then replace the moved ones bit for bit.
    Mesh::create_coarse_box<dim>(parameters.scene.box, triangulation);
    triangulation.load(slot + "/mesh");
    dealii::Point<dim> lower, upper;
    for (unsigned int d = 0; d < dim; ++d)
    {
      lower[d] = r.number("box_lower_" + std::to_string(d));
      upper[d] = r.number("box_upper_" + std::to_string(d));
    }
    if (box->moves())
      box->move_to(triangulation, lower, upper);
    RankState local;
    if (same_ranks)
    {
      std::istringstream              bytes(read_file(rank_file(slot, rank)));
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
            cell->vertex(v)[d] =
              local.vertices[(it->second * n_v + v) * dim + d];
      }
    }

    setup_modules(false);

    // The cell data, in the order of write_checkpoint().
    if (lagrangian)
    {
      auto &handler = lagrangian->swarm().handler();
      handler.deserialize();
      handler.update_cached_numbers();
      if (same_ranks)
        lagrangian->swarm().set_id_counter(
          r.number("particle_id_counter_" + std::to_string(rank)));
      else
      {
        // New ids above every id in use.
        unsigned long long top = 0;
        for (unsigned int p = 0; p < saved_ranks; ++p)
          top = std::max<unsigned long long>(
            top,
            r.number("particle_id_counter_" + std::to_string(p)) * saved_ranks +
              p);
        lagrangian->swarm().set_id_counter((top + n_ranks) / n_ranks);
      }
    }
    dealii::parallel::distributed::
      SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::BlockVector>
        stokes(dofs.dof_handler());
    stokes.deserialize(solution);
    ghosted_solution = solution;
    if (temperature)
    {
      temperature->deserialize(r.number("temperature_last_dt"));
      temperature_report.iterations = r.number("temperature_iterations");
      temperature_report.seconds    = r.number("temperature_seconds");
    }

    // The series continue; rows and entries after the checkpoint are dropped.
    statistics.load(read_file(slot + "/statistics.csv"));
    pvd.load(read_file(slot + "/pvd.txt"));
    if (parameters.output.write_fields)
      {
        std::string problem;
        if (rank == 0)
          try
            {
              pvd.write();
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
    if (tracers)
      tracers->load(read_file(slot + "/tracers.txt"));

    pcout << "Resumed from " << slot << " (step " << step << ", t = " << time
          << ", written on " << saved_ranks << " rank(s)) in "
          << timer.wall_time() << " s" << std::endl;
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata
