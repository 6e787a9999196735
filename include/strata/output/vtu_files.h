#pragma once

#include <deal.II/base/data_out_base.h>
#include <mpi.h>
#include <string>
#include <vector>

namespace strata::Output
{
  /**
   * Write a VTU piece per rank and the PVTU record that lists them
   * (`DIRECTORY/BASE_SSSSS.R.vtu` and `DIRECTORY/BASE_SSSSS.pvtu`, the names
   * of DataOutInterface::write_vtu_with_pvtu_record) so that each file is
   * complete or absent: every file is written under a temporary name,
   * checked and renamed, and the record only after all pieces are in place.
   * A failed write (full disk) throws Core::RunError naming the file, on
   * every rank. Returns the record's file name (without the directory).
   * @p field_data (XML arrays, see string_field_data()) is added to the
   * FieldData of every piece, next to deal.II's TIME and CYCLE.
   */
  template <int patch_dim, int spacedim>
  std::string
  write_vtu_files(const dealii::DataOutInterface<patch_dim, spacedim> &data_out,
                  const std::string                                   &directory,
                  const std::string                                   &base,
                  unsigned int                                         step,
                  MPI_Comm                                             comm,
                  const std::string                                   &field_data = "");

  /**
   * A VTK XML field-data array of strings called @p name (ASCII, each string
   * written as its character codes and a terminating 0, as VTK writes a
   * vtkStringArray), e.g. the material names, so that ParaView shows which
   * number of the 'material' field is which material.
   */
  std::string
  string_field_data(const std::string &name, const std::vector<std::string> &values);
} // namespace strata::Output
