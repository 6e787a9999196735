#include <strata/core/input_error.h>
#include <strata/scenes/material_layout.h>

#include <deal.II/base/exceptions.h>

#include <cctype>
#include <iostream>
#include <map>
#include <sstream>

namespace strata::Scenes
{
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  make_parsed_function(const std::string &expression,
                       const unsigned int n_components,
                       const std::vector<std::pair<std::string, double>> &constants,
                       const Core::PrmReader                             &reader,
                       const std::string                                 &path,
                       const dealii::Point<dim>                          &probe)
  {
    std::map<std::string, double> c(constants.begin(), constants.end());
    c.emplace("pi", dealii::numbers::PI);
    const std::string variables = dim == 2 ? "x,y,t" : "x,y,z,t";
    auto              f = std::make_unique<dealii::FunctionParser<dim>>(n_components);
    // muparser reports parse errors on std::cerr as well; keep them for the
    // one message of rank 0.
    std::ostringstream parser_output;
    std::streambuf    *cerr_buffer = std::cerr.rdbuf(parser_output.rdbuf());
    try
      {
        f->initialize(variables, expression, c, /*time_dependent=*/true);
        for (unsigned int k = 0; k < n_components; ++k)
          f->value(probe, k);
        std::cerr.rdbuf(cerr_buffer);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::cerr.rdbuf(cerr_buffer);
        std::ostringstream info;
        e.print_info(info);
        std::string message = info.str();
        const auto  said    = message.find("The parser said:");
        if (said != std::string::npos)
          message = message.substr(said + 16);
        std::string clean;
        for (const char ch : message)
          if (!(std::isspace(static_cast<unsigned char>(ch)) &&
                (clean.empty() || clean.back() == ' ')))
            clean.push_back(std::isspace(static_cast<unsigned char>(ch)) ? ' ' : ch);
        while (!clean.empty() && clean.back() == ' ')
          clean.pop_back();
        message = clean;
        Core::throw_input_error(reader,
                                path,
                                "cannot evaluate '" + expression +
                                  "' (variables " + variables + "): " + message);
      }
    return f;
  }

  template <int dim>
  MaterialLayout<dim>::MaterialLayout(const Rheology::MaterialParameters &parameters,
                                      const Core::PrmReader              &reader,
                                      const dealii::Point<dim>           &probe)
  {
    for (const auto &[m, text] : parameters.layout)
      {
        material.push_back(m);
        condition.push_back(make_parsed_function<dim>(
          text, 1, parameters.constants, reader, "Materials/Layout", probe));
      }
  }

  template <int dim>
  unsigned int
  MaterialLayout<dim>::material_at(const dealii::Point<dim> &p) const
  {
    for (std::size_t r = condition.size(); r-- > 0;)
      if (condition[r]->value(p) != 0.)
        return material[r];
    return 0;
  }

  template class MaterialLayout<2>;
  template class MaterialLayout<3>;
  template std::unique_ptr<dealii::FunctionParser<2>>
  make_parsed_function<2>(const std::string &,
                          unsigned int,
                          const std::vector<std::pair<std::string, double>> &,
                          const Core::PrmReader &,
                          const std::string &,
                          const dealii::Point<2> &);
  template std::unique_ptr<dealii::FunctionParser<3>>
  make_parsed_function<3>(const std::string &,
                          unsigned int,
                          const std::vector<std::pair<std::string, double>> &,
                          const Core::PrmReader &,
                          const std::string &,
                          const dealii::Point<3> &);
} // namespace strata::Scenes
