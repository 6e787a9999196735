#include <strata/core/named_list.h>
#include <strata/mesh/box.h>
#include <strata/scenes/boundary_parameters.h>

namespace strata::Scenes
{
  namespace
  {
    const char *face_keys[] = {"Left", "Right", "Bottom", "Top", "Front", "Back"};

    /** Boundary id of a face key in dimension dim. */
    unsigned int
    boundary_id(const std::string &key, const unsigned int dim)
    {
      for (unsigned int id = 0; id < 2 * dim; ++id)
        if (Mesh::face_key(id, dim) == key)
          return id;
      return dealii::numbers::invalid_unsigned_int;
    }

    FE::BoundaryKind
    parse_kind(const std::string &s)
    {
      if (s == "no slip")
        return FE::BoundaryKind::no_slip;
      if (s == "velocity")
        return FE::BoundaryKind::velocity;
      if (s == "normal velocity")
        return FE::BoundaryKind::normal_velocity;
      if (s == "open")
        return FE::BoundaryKind::open;
      if (s == "free surface")
        return FE::BoundaryKind::free_surface;
      return FE::BoundaryKind::free_slip;
    }
  } // namespace

  void
  BoundaryParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    for (const char *key : face_keys)
    {
      const std::string face(key);
      prm.declare_entry(face,
                        "free slip",
                        dealii::Patterns::Selection("free slip|no slip|velocity|normal "
                                                    "velocity|open|free surface"),
                        "Velocity condition on the " + face +
                          " face of the box (Front and Back exist in 3D only; the last "
                          "coordinate is vertical). free slip: zero normal velocity and "
                          "tangential traction; no slip: zero velocity; velocity: the "
                          "velocity given by '" +
                          face +
                          " velocity'; normal velocity: the outward normal velocity "
                          "given by '" +
                          face +
                          " velocity', tangential traction free; open: zero traction (particles "
                          "may leave); free surface: zero traction, and the face moves with "
                          "the flow (Top only; subsection 'Free surface', "
                          "doc/free-surface.md).");
      prm.declare_entry(face + " velocity",
                        "",
                        dealii::Patterns::Anything(),
                        "For 'velocity': one muparser expression per velocity component, "
                        "separated by ';' (m/s); for 'normal velocity': one expression, "
                        "positive outward. Variables x, y, (z,) t; constants from "
                        "'Materials/Constants'.");
      prm.declare_entry(face + " velocity region",
                        "",
                        dealii::Patterns::Anything(),
                        "For 'velocity' only: a muparser condition of x, y, (z,) t. The "
                        "velocity is prescribed where it is nonzero; the rest of the face is "
                        "free slip (the driven-cavity lid of Moresi et al. 2003: a velocity "
                        "over part of the top). Empty: the whole face.");
    }
    prm.leave_subsection();
  }

  void
  BoundaryParameters::parse_parameters(dealii::ParameterHandler &prm,
                                       const Core::PrmReader    &reader,
                                       const unsigned int        dim)
  {
    kind.assign(2 * dim, FE::BoundaryKind::free_slip);
    expression.assign(2 * dim, "");
    region.assign(2 * dim, "");
    prm.enter_subsection("Boundary conditions");
    for (const char *key : face_keys)
    {
      const std::string  face(key);
      const std::string  path = "Boundary conditions/" + face;
      const unsigned int id   = boundary_id(face, dim);
      if (id == dealii::numbers::invalid_unsigned_int)
      {
        for (const std::string &key : {path, path + " velocity", path + " velocity region"})
          if (reader.is_changed(key))
            Core::throw_input_error(reader,
                                    key,
                                    "there is no " + face +
                                      " face in 2D "
                                      "(faces: Left, Right, Bottom, Top)");
        continue;
      }
      kind[id] = parse_kind(prm.get(face));
      if (kind[id] == FE::BoundaryKind::free_surface && id != 2 * dim - 1)
        Core::throw_input_error(reader,
                                path,
                                "is 'free surface', but only the Top face can be one (its "
                                "vertices move vertically or along the normal, the other "
                                "faces' vertices along their faces)");
      expression[id] = prm.get(face + " velocity");
      region[id]     = prm.get(face + " velocity region");
      if (!region[id].empty() && kind[id] != FE::BoundaryKind::velocity)
        Core::throw_input_error(reader,
                                path + " velocity region",
                                "only applies to '" + face + " = velocity' (here '" +
                                  FE::to_string(kind[id]) + "')");

      const bool needs =
        kind[id] == FE::BoundaryKind::velocity || kind[id] == FE::BoundaryKind::normal_velocity;
      const auto n_expressions = Core::split_list(expression[id], ';').size();
      if (needs && kind[id] == FE::BoundaryKind::velocity && n_expressions != dim)
        Core::throw_input_error(reader,
                                path + " velocity",
                                "needs " + std::to_string(dim) +
                                  " expressions separated by ';' for '" + face +
                                  " = velocity', found " + std::to_string(n_expressions));
      if (needs && kind[id] == FE::BoundaryKind::normal_velocity && n_expressions != 1)
        Core::throw_input_error(reader,
                                path + " velocity",
                                "needs one expression (the outward normal "
                                "velocity) for '" +
                                  face + " = normal velocity', found " +
                                  std::to_string(n_expressions));
      if (!needs && reader.is_changed(path + " velocity"))
        Core::throw_input_error(reader,
                                path + " velocity",
                                "is set, but '" + face + " = " + FE::to_string(kind[id]) +
                                  "' prescribes no velocity; set '" + face +
                                  " = velocity' or 'normal velocity', or "
                                  "remove this line");
    }
    prm.leave_subsection();
  }

  void
  GravityParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Gravity");
    prm.declare_entry("Magnitude",
                      "1",
                      dealii::Patterns::Double(0),
                      "Gravitational acceleration (m/s^2), pointing along the "
                      "negative vertical coordinate (-y in 2D, -z in 3D). The "
                      "body force is density * gravity (Boussinesq).");
    prm.leave_subsection();
  }

  void
  GravityParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Gravity");
    magnitude = prm.get_double("Magnitude");
    prm.leave_subsection();
  }
} // namespace strata::Scenes
