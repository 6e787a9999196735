#pragma once

#include <deal.II/base/parameter_handler.h>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace strata::Core
{
  /**
   * Reads a parameter file into a dealii::ParameterHandler whose entries are
   * already declared, checking every line against the declarations.
   *
   * Compared with ParameterHandler::parse_input() this reader
   * - names the file and line of every mistake, and suggests the nearest
   *   declared name for a misspelt subsection, parameter or selection value;
   * - refuses a parameter set twice in the same file (an included file may be
   *   overridden by the including file, and the command line overrides all);
   * - remembers where each parameter was set, so that later consistency checks
   *   can point at the line that caused them (see where());
   * - refuses a directory as the file or an included file, suggests the
   *   lower-case keyword for 'SET', 'Subsection', ... and Strata's name for
   *   a subsection of another code (ASPECT's 'Material model': 'Materials').
   *
   * Parameter paths are written "Subsection/Subsection/Name"; top-level
   * parameters are just "Name". All errors are thrown as Core::InputError.
   */
  class PrmReader
  {
  public:
    explicit PrmReader(dealii::ParameterHandler &prm);

    /** Read and apply a parameter file (with `include` directives). */
    void
    parse_file(const std::string &filename);

    /** Read parameter text; @p name stands for the file in messages. */
    void
    parse_string(const std::string &text, const std::string &name);

    /** Apply a command-line override "Subsection/Name=value". */
    void
    apply_override(const std::string &assignment);

    /** Whether @p path was set in a file or on the command line. */
    bool
    is_set(const std::string &path) const;

    /** How many parameters the files (not --set) set. */
    unsigned int
    n_set_in_files() const;

    /**
     * Record a warning "<where(path)>: <what>" about input that is accepted
     * but may not do what the user meant. Every rank parses the same input
     * and records the same warnings; main() prints them once (rank 0) after
     * parsing. Const because the parameter structs get a const reader.
     */
    void
    warn(const std::string &path, const std::string &what) const;

    /** Warnings without a parameter (e.g. about a file). */
    void
    warn(const std::string &message) const;

    /** The warnings recorded so far, in order. */
    const std::vector<std::string> &
    warnings() const;

    /**
     * Whether @p path was set explicitly to something other than its
     * default. Consistency checks use this, so that a resolved parameters.prm
     * (which sets everything) can be run again.
     */
    bool
    is_changed(const std::string &path) const;

    /** All paths set to a non-default value that begin with @p prefix. */
    std::vector<std::string>
    set_paths_under(const std::string &prefix) const;

    /**
     * Prefix for a message about @p path: "file.prm:12: 'path'" when it was
     * set in a file, "--set 'path'" for an override, or "file.prm: 'path'
     * (default)" otherwise.
     */
    std::string
    where(const std::string &path) const;

    /** The main parameter file (empty before parse_file()). */
    const std::string &
    main_file() const;

    /** The declared entries and subsections of @p path ("" for the top). */
    std::vector<std::string>
    declared_entries(const std::string &subsection_path) const;

  private:
    struct Node
    {
      std::set<std::string>       entries;
      std::map<std::string, Node> subsections;
    };

    struct Origin
    {
      std::string  file;
      unsigned int line;
    };

    void
    parse_stream(std::istream &in, const std::string &name, unsigned int depth);

    void
    set_value(const std::vector<std::string> &subsections,
              const std::string              &name,
              const std::string              &value,
              const std::string              &location,
              const Origin                   &origin);

    const Node *
    find_node(const std::vector<std::string> &path) const;

    dealii::ParameterHandler          &prm;
    Node                               declared;
    std::map<std::string, std::string> defaults;
    /** The description of each entry's pattern, by path. */
    std::map<std::string, std::string> patterns;
    std::string                        main_filename;
    std::map<std::string, Origin>      origins;
    std::map<std::string, std::string> values; // as set, by path
    unsigned int                       n_file_sets = 0;
    mutable std::vector<std::string>   recorded_warnings;
  };

  /** Throw an InputError "<where(path)>: <what>". */
  [[noreturn]] void
  throw_input_error(const PrmReader &reader, const std::string &path, const std::string &what);
} // namespace strata::Core
