#include <strata/stokes/cell_block_inverse.h>

namespace strata::Stokes
{
  void
  CellBlockInverse::reinit(const dealii::IndexSet &owned_set)
  {
    owned = owned_set;
    local_index.clear();
    offset.assign(1, 0);
    entries.clear();
  }

  void
  CellBlockInverse::add_inverse_of(const std::vector<dealii::types::global_dof_index> &dofs,
                                   dealii::FullMatrix<double>                          block)
  {
    const unsigned int n = dofs.size();
    AssertDimension(block.m(), n);
    block.gauss_jordan();
    for (const auto i : dofs)
      local_index.push_back(owned.index_within_set(i));
    offset.push_back(local_index.size());
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        entries.push_back(block(i, j));
  }

  void
  CellBlockInverse::vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
                          const dealii::TrilinosWrappers::MPI::Vector &src) const
  {
    const double *in  = src.begin();
    double       *out = dst.begin();
    std::size_t   e   = 0;
    for (std::size_t b = 0; b + 1 < offset.size(); ++b)
    {
      const unsigned int begin = offset[b], n = offset[b + 1] - begin;
      for (unsigned int i = 0; i < n; ++i)
      {
        double sum = 0;
        for (unsigned int j = 0; j < n; ++j)
          sum += entries[e + i * n + j] * in[local_index[begin + j]];
        out[local_index[begin + i]] = sum;
      }
      e += n * n;
    }
  }
} // namespace strata::Stokes
