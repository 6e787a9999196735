#include <deal.II/base/exceptions.h>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/core/parsed_function.h>

#if __has_include(<muParserError.h>)
#  include <muParserError.h>
#  define STRATA_HAVE_MUPARSER_ERROR
#endif

#include <cctype>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

namespace strata::Core
{
  namespace
  {
    /** Sends std::cerr into a buffer while alive (muparser's and deal.II's
     * own messages on parse errors), also when an exception leaves. */
    class CerrCapture
    {
    public:
      CerrCapture()
          : saved(std::cerr.rdbuf(buffer.rdbuf()))
      {
      }
      ~CerrCapture()
      {
        std::cerr.rdbuf(saved);
      }
      CerrCapture(const CerrCapture &) = delete;
      CerrCapture &
      operator=(const CerrCapture &) = delete;

    private:
      std::ostringstream buffer;
      std::streambuf    *saved;
    };

    /** @p message on one line, with runs of blanks collapsed. */
    std::string
    one_line(const std::string &message)
    {
      std::string clean;
      for (const char ch : message)
      {
        const bool blank = std::isspace(static_cast<unsigned char>(ch));
        if (blank && (clean.empty() || clean.back() == ' '))
          continue;
        clean.push_back(blank ? ' ' : ch);
      }
      while (!clean.empty() && clean.back() == ' ')
        clean.pop_back();
      return clean;
    }
  } // namespace

  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  make_parsed_function(const std::string                                 &expression,
                       const unsigned int                                 n_components,
                       const std::vector<std::pair<std::string, double>> &constants,
                       const PrmReader                                   &reader,
                       const std::string                                 &path,
                       const dealii::Point<dim>                          &probe)
  {
    std::map<std::string, double> c(constants.begin(), constants.end());
    c.emplace("pi", dealii::numbers::PI);
    const std::string variables = dim == 2 ? "x,y,t" : "x,y,z,t";
    const auto        fail      = [&](const std::string &why)
    {
      throw_input_error(reader,
                        path,
                        "cannot evaluate '" + abbreviate(expression, 200) + "' (variables " +
                          variables + "): " + why);
    };
    // deal.II separates the components by ';'; a ',' outside parentheses
    // in one of them would make muparser drop what comes before it.
    for (const auto &component : split_list(expression, ';'))
      if (find_top_level(component, ',') != std::string::npos)
        fail("'" + abbreviate(component, 80) +
             "' has a ',' outside parentheses, and muparser would keep only "
             "what follows "
             "it; separate components and entries with ';'");

    auto f = std::make_unique<dealii::FunctionParser<dim>>(n_components);
    try
    {
      // muparser and deal.II report parse errors on std::cerr as well;
      // keep them out of the one message of rank 0.
      const CerrCapture capture;
      f->initialize(variables, expression, c, /*time_dependent=*/true);
      for (unsigned int k = 0; k < n_components; ++k)
        f->value(probe, k);
    }
    catch (const dealii::ExceptionBase &e)
    {
      std::ostringstream info;
      e.print_info(info);
      std::string message = info.str();
      const auto  said    = message.find("The parser said:");
      if (said != std::string::npos)
        message = message.substr(said + 16);
      fail(abbreviate(one_line(message), 300));
    }
#ifdef STRATA_HAVE_MUPARSER_ERROR
    catch (const mu::ParserError &e)
    {
      // deal.II 9.4 defines the constants outside its own try block.
      fail(abbreviate(one_line(e.GetMsg()), 300));
    }
#endif
    catch (const std::exception &e)
    {
      fail(abbreviate(one_line(e.what()), 300));
    }
    catch (...)
    {
      // mu::ParserError is not a std::exception.
      fail("the expression parser refused it");
    }
    return f;
  }

  template <int dim>
  void
  check_finite_over_box(const dealii::Function<dim> &f,
                        const std::string           &expression,
                        const dealii::Point<dim>    &lower,
                        const dealii::Point<dim>    &upper,
                        const PrmReader             &reader,
                        const std::string           &path)
  {
    constexpr unsigned int n     = 9;
    unsigned int           total = 1;
    for (unsigned int d = 0; d < dim; ++d)
      total *= n;
    for (unsigned int i = 0; i < total; ++i)
    {
      dealii::Point<dim> p;
      for (unsigned int d = 0, rest = i; d < dim; ++d, rest /= n)
        p[d] = lower[d] + (upper[d] - lower[d]) * (rest % n) / (n - 1.);
      const double v = f.value(p);
      if (!std::isfinite(v))
      {
        std::ostringstream where;
        where << "(";
        for (unsigned int d = 0; d < dim; ++d)
          where << (d ? ", " : "") << p[d];
        where << ")";
        throw_input_error(reader,
                          path,
                          "'" + abbreviate(expression, 200) + "' is " +
                            (std::isnan(v) ? "NaN" : "infinite") + " at " + where.str() +
                            "; a condition must be a number everywhere in the box "
                            "(nonzero where it holds, e.g. 'y > 0.5')");
      }
    }
  }

  template std::unique_ptr<dealii::FunctionParser<2>>
  make_parsed_function<2>(const std::string &,
                          unsigned int,
                          const std::vector<std::pair<std::string, double>> &,
                          const PrmReader &,
                          const std::string &,
                          const dealii::Point<2> &);
  template void
  check_finite_over_box<2>(const dealii::Function<2> &,
                           const std::string &,
                           const dealii::Point<2> &,
                           const dealii::Point<2> &,
                           const PrmReader &,
                           const std::string &);
  template void
  check_finite_over_box<3>(const dealii::Function<3> &,
                           const std::string &,
                           const dealii::Point<3> &,
                           const dealii::Point<3> &,
                           const PrmReader &,
                           const std::string &);
  template std::unique_ptr<dealii::FunctionParser<3>>
  make_parsed_function<3>(const std::string &,
                          unsigned int,
                          const std::vector<std::pair<std::string, double>> &,
                          const PrmReader &,
                          const std::string &,
                          const dealii::Point<3> &);
} // namespace strata::Core
