#include <algorithm>
#include <cmath>
#include <deal.II/base/exceptions.h>
#include <strata/rheology/averaging.h>

namespace strata::Rheology
{
  Averaging
  parse_averaging(const std::string &name)
  {
    if (name == "arithmetic")
      return Averaging::arithmetic;
    if (name == "harmonic")
      return Averaging::harmonic;
    if (name == "geometric")
      return Averaging::geometric;
    Assert(name == "none", dealii::ExcMessage("unknown averaging " + name));
    return Averaging::none;
  }

  std::string
  to_string(const Averaging averaging)
  {
    switch (averaging)
    {
      case Averaging::arithmetic:
        return "arithmetic";
      case Averaging::harmonic:
        return "harmonic";
      case Averaging::geometric:
        return "geometric";
      default:
        return "none";
    }
  }

  double
  weighted_mean(const Averaging            averaging,
                const std::vector<double> &weights,
                const std::vector<double> &values)
  {
    AssertDimension(weights.size(), values.size());
    double sum_w = 0, sum = 0;
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      sum_w += weights[i];
      switch (averaging)
      {
        case Averaging::harmonic:
          sum += weights[i] / values[i];
          break;
        case Averaging::geometric:
          sum += weights[i] * std::log(values[i]);
          break;
        default:
          sum += weights[i] * values[i];
      }
    }
    Assert(sum_w > 0, dealii::ExcMessage("weights must have a positive sum"));
    switch (averaging)
    {
      case Averaging::harmonic:
        return sum_w / sum;
      case Averaging::geometric:
        return std::exp(sum / sum_w);
      default:
        return sum / sum_w;
    }
  }

  void
  average_in_place(const Averaging            averaging,
                   const std::vector<double> &weights,
                   std::vector<double>       &values)
  {
    if (averaging == Averaging::none || values.empty())
      return;
    const double mean = weighted_mean(averaging, weights, values);
    std::fill(values.begin(), values.end(), mean);
  }

  template <int dim>
  void
  average_law_in_place(const Averaging                               averaging,
                       const std::vector<double>                    &weights,
                       std::vector<double>                          &viscosity,
                       std::vector<dealii::SymmetricTensor<2, dim>> &memory)
  {
    if (averaging == Averaging::none || viscosity.empty())
      return;
    AssertDimension(weights.size(), viscosity.size());
    const double eta = weighted_mean(averaging, weights, viscosity);
    if (!memory.empty())
    {
      AssertDimension(memory.size(), viscosity.size());
      dealii::SymmetricTensor<2, dim> sum;
      double                          sum_w = 0;
      for (std::size_t q = 0; q < memory.size(); ++q)
      {
        sum_w += weights[q];
        sum += averaging == Averaging::arithmetic ? weights[q] * memory[q] :
                                                    (weights[q] / viscosity[q]) * memory[q];
      }
      const dealii::SymmetricTensor<2, dim> S =
        averaging == Averaging::arithmetic ? sum / sum_w : (eta / sum_w) * sum;
      std::fill(memory.begin(), memory.end(), S);
    }
    std::fill(viscosity.begin(), viscosity.end(), eta);
  }

  template void
  average_law_in_place<2>(Averaging,
                          const std::vector<double> &,
                          std::vector<double> &,
                          std::vector<dealii::SymmetricTensor<2, 2>> &);
  template void
  average_law_in_place<3>(Averaging,
                          const std::vector<double> &,
                          std::vector<double> &,
                          std::vector<dealii::SymmetricTensor<2, 3>> &);
} // namespace strata::Rheology
