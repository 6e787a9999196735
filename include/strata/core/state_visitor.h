#pragma once

#include <string>

namespace strata::Core
{
  /**
   * Visits the named scalars of an object's state, so that one list of
   * fields serves both writing a checkpoint and reading it back: a
   * component lists its fields once, in `visit_state(StateVisitor &)`, and
   * the checkpoint's writer reads them while its reader assigns them.
   */
  class StateVisitor
  {
  public:
    virtual ~StateVisitor() = default;

    virtual void
    visit(const std::string &name, double &value) = 0;

    virtual void
    visit(const std::string &name, unsigned int &value) = 0;

    virtual void
    visit(const std::string &name, unsigned long &value) = 0;

    virtual void
    visit(const std::string &name, unsigned long long &value) = 0;

    virtual void
    visit(const std::string &name, bool &value) = 0;
  };
} // namespace strata::Core
