// SPDX-License-Identifier: MIT
// VectorTangentialLaw and VectorContact: a thin layer over the two-component engine (docs/vector.md, docs/python.md).
#include "vector_bindings.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <variant>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <elfric/history/vector_frame.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/models/any_vector_engine.hpp>

#include "py_law.hpp"

namespace py = pybind11;

namespace elfric::python {
namespace {

using any_vector_state = std::variant<dynamic_vector_state, fixed_vector_state<16>, fixed_vector_state<64>>;

template <class Engine>
constexpr bool two_components_ok = two_component_law<std::decay_t<decltype(std::declval<Engine>().law())>>;

any_vector_state virgin_vector_state(std::optional<int> capacity) {
  if (!capacity) return dynamic_vector_state{};
  if (*capacity == 16) return fixed_vector_state<16>{};
  if (*capacity == 64) return fixed_vector_state<64>{};
  throw invalid_parameter("VectorTangentialLaw", "capacity", *capacity, "None (exact bookkeeping), 16 or 64");
}

struct py_vector_engine {
  py_law law;
  double f, kappa;
  std::optional<int> capacity;
  any_vector_engine engine;
};

std::shared_ptr<py_vector_engine> make_vector_engine(const py_law& law, double f, std::optional<double> kappa,
                                                     std::optional<int> capacity, bool track) {
  if (!kappa) kappa = law.kappa;
  if (!kappa) throw std::invalid_argument(fmt::format("VectorTangentialLaw: kappa is required for law {} (made without a pair)", law.name));
  virgin_vector_state(capacity);  // validates the capacity
  std::optional<any_vector_engine> engine = elfric::make_vector_engine(law.law, f, *kappa, track);
  if (!engine)
    throw std::invalid_argument(fmt::format("VectorTangentialLaw: law {} is not axisymmetric (3D) with a finite "
                                            "approach; two tangential components need one", law.name));
  return std::make_shared<py_vector_engine>(py_vector_engine{law, f, *kappa, capacity, std::move(*engine)});
}

vec2 vec2_of(const py::object& xi) {
  const auto v = xi.cast<std::array<double, 2>>();
  return {v[0], v[1]};
}
py::tuple tuple_of(vec2 v) { return py::make_tuple(v.x, v.y); }
vec3 vec3_of(const py::object& v) { return v.cast<vec3>(); }
contact_frame frame_of(const py::object& f) {
  const auto rows = f.cast<std::array<py::object, 3>>();
  return {vec3_of(rows[0]), vec3_of(rows[1]), vec3_of(rows[2])};
}

/// One contact: its engine (shared) and its state.
struct py_vector_contact {
  std::shared_ptr<const py_vector_engine> engine;
  any_vector_state state;

  template <class Run>
  decltype(auto) with(Run&& run) {
    return std::visit([&](const auto& e) -> decltype(auto) {
      return std::visit([&](auto& st) -> decltype(auto) { return run(e, st); }, state);
    }, engine->engine);
  }
  template <class Read>
  decltype(auto) read(Read&& read) const {
    return std::visit([&](const auto& st) -> decltype(auto) { return read(st); }, state);
  }
};

/// Steps along the vertices (zeta[i], xi[i, :]), or under force control (Fz[i], F[i, :]); the
/// outputs per vertex as a dict of ndarrays. A refused force step names its index.
py::dict run_vector_path(py_vector_contact& c, const array& zeta, const array& xi, bool force_control = false) {
  if (zeta.ndim() != 1 || xi.ndim() != 2 || xi.shape(1) != 2 || xi.shape(0) != zeta.shape(0))
    throw std::invalid_argument(fmt::format("{} must be a 1-D array of n values and {} an n x 2 array (got {} values "
                                            "and shape {}-D)", force_control ? "Fz" : "zeta", force_control ? "F" : "xi", zeta.size(),
                                            xi.ndim()));
  const py::ssize_t n = zeta.shape(0);
  array zeta_out(n), fz(n), dissipation(n), bands(n), xi_out({n, py::ssize_t{2}}), force({n, py::ssize_t{2}});
  const double *z = zeta.data(), *x = xi.data();
  c.with([&](const auto& e, auto& st) {
    if constexpr (two_components_ok<decltype(e)>) {
      for (py::ssize_t i = 0; i < n; ++i) {
        if (!force_control) {
          e.step(st, z[i], vec2{x[2 * i], x[2 * i + 1]});
        } else {
          try {
            e.step_force(st, z[i], vec2{x[2 * i], x[2 * i + 1]});
          } catch (const model_error& err) {
            throw model_error(fmt::format("step {}: {}", i, err.what()));
          }
        }
        zeta_out.mutable_data()[i] = st.lambda;
        fz.mutable_data()[i] = e.normal_force(st);
        dissipation.mutable_data()[i] = st.dissipation;
        bands.mutable_data()[i] = static_cast<double>(st.bands.size());
        xi_out.mutable_data()[2 * i] = st.xi.x, xi_out.mutable_data()[2 * i + 1] = st.xi.y;
        force.mutable_data()[2 * i] = st.tangential_force.x, force.mutable_data()[2 * i + 1] = st.tangential_force.y;
      }
    }
  });
  py::dict d;
  d["zeta"] = zeta_out, d["xi"] = xi_out, d["Fz"] = fz, d["F"] = force, d["dissipation"] = dissipation,
  d["bands"] = bands;
  return d;
}

}  // namespace

void add_vector_bindings(py::module_& m) {
  py::class_<py_vector_engine, std::shared_ptr<py_vector_engine>>(m, "VectorTangentialLaw",
      "The two-component tangential law with memory of an axisymmetric (3D) law (docs/vector.md, 'the fast\n"
      "engine'): exact on collinear paths (the scalar engine's digits) and in Walton's no-slip regime, a model\n"
      "with large errors when the load turns (circular orbits dissipate ~98 % too little).\n"
      "f: Coulomb coefficient; kappa: compliance ratio (default: the law's pair);\n"
      "capacity: None (exact bookkeeping), 16 or 64 bands (merging). Units are the caller's.")
      .def(py::init(&make_vector_engine), py::arg("law"), py::arg("f"), py::arg("kappa") = py::none(),
           py::arg("capacity") = py::none(), py::arg("track_dissipation") = true)
      .def_property_readonly("law", [](const py_vector_engine& e) { return e.law; })
      .def_property_readonly("f", [](const py_vector_engine& e) { return e.f; })
      .def_property_readonly("kappa", [](const py_vector_engine& e) { return e.kappa; })
      .def_property_readonly("capacity", [](const py_vector_engine& e) { return e.capacity; })
      .def("contact", [](const std::shared_ptr<py_vector_engine>& e) {
             return py_vector_contact{e, virgin_vector_state(e->capacity)};
           }, "A virgin contact (zeta = 0, xi = (0, 0), no memory).")
      .def("run", [](const std::shared_ptr<py_vector_engine>& e, const array& zeta, const array& xi) {
             py_vector_contact c{e, virgin_vector_state(e->capacity)};
             return run_vector_path(c, zeta, xi);
           }, py::arg("zeta"), py::arg("xi"),
           "Displacement control along the vertices (zeta[i], xi[i, :]) from a virgin contact, looping in C++.\n"
           "xi: an n x 2 array. Returns a dict of ndarrays per vertex: zeta, xi (n x 2), Fz, F (n x 2),\n"
           "dissipation, bands.")
      .def("run_force", [](const std::shared_ptr<py_vector_engine>& e, const array& fz, const array& force) {
             py_vector_contact c{e, virgin_vector_state(e->capacity)};
             return run_vector_path(c, fz, force, true);
           }, py::arg("Fz"), py::arg("F"),
           "Force control along (Fz[i], F[i, :]) from a virgin contact (F: n x 2); ModelError naming the step\n"
           "when |F| >= f Fz. The same dict as run().");

  py::class_<py_vector_contact>(m, "VectorContact",
                                "The state of one contact of a VectorTangentialLaw (made by VectorTangentialLaw.contact()).")
      .def("step", [](py_vector_contact& c, double zeta, const py::object& xi) {
             const vec2 target = vec2_of(xi);
             c.with([&](const auto& e, auto& st) {
               if constexpr (two_components_ok<decltype(e)>) e.step(st, zeta, target);
             });
             return tuple_of(c.read([](const auto& st) { return st.tangential_force; }));
           }, py::arg("zeta"), py::arg("xi"),
           "The straight segment to (zeta, xi = (xi_x, xi_y)); returns F = (Fx, Fy). ValueError for non-finite\n"
           "input (the state is then unchanged).")
      .def("step_force", [](py_vector_contact& c, double fz, double fx, double fy) {
             c.with([&](const auto& e, auto& st) {
               if constexpr (two_components_ok<decltype(e)>) e.step_force(st, fz, vec2{fx, fy});
             });
             return tuple_of(c.read([](const auto& st) { return st.tangential_force; }));
           }, py::arg("Fz"), py::arg("Fx"), py::arg("Fy"),
           "Force control to (Fz, F = (Fx, Fy)): the straight segment whose end force is F (docs/vector.md,\n"
           "'Force control'); returns F. ModelError at or beyond sliding (|F| >= f Fz) or F != 0 at Fz = 0,\n"
           "ValueError for non-finite or negative input; the state is then unchanged.")
      .def("run", [](py_vector_contact& c, const array& zeta, const array& xi) { return run_vector_path(c, zeta, xi); },
           py::arg("zeta"), py::arg("xi"), "As VectorTangentialLaw.run, from this state on.")
      .def("run_force", [](py_vector_contact& c, const array& fz, const array& force) {
             return run_vector_path(c, fz, force, true);
           }, py::arg("Fz"), py::arg("F"), "As VectorTangentialLaw.run_force, from this state on.")
      .def("twist", [](py_vector_contact& c, double angle) {
             c.with([&](const auto&, auto& st) { twist_memory(st, angle); });
           }, py::arg("angle"),
           "The pair spun by angle (radians, from t1 towards t2) about the normal: the whole memory turns.")
      .def("tilt", [](py_vector_contact& c, const py::object& from, const py::object& to) {
             const contact_frame a = frame_of(from), b = frame_of(to);
             c.with([&](const auto&, auto& st) { tilt_memory(st, a, b); });
           }, py::arg("from_frame"), py::arg("to_frame"),
           "The contact normal moved: each frame is (t1, t2, n), orthonormal and right-handed; the memory is\n"
           "re-expressed in the new frame by the minimal rotation taking n to n'.")
      .def_property_readonly("zeta", [](const py_vector_contact& c) { return c.read([](const auto& st) { return st.lambda; }); })
      .def_property_readonly("xi", [](const py_vector_contact& c) { return tuple_of(c.read([](const auto& st) { return st.xi; })); })
      .def_property_readonly("F", [](const py_vector_contact& c) {
        return tuple_of(c.read([](const auto& st) { return st.tangential_force; }));
      })
      .def_property_readonly("Fz", [](py_vector_contact& c) {
        return c.with([](const auto& e, const auto& st) { return e.normal_force(st); });
      })
      .def_property_readonly("dissipation", [](const py_vector_contact& c) {
        return c.read([](const auto& st) { return st.dissipation; });
      })
      .def_property_readonly("bands", [](const py_vector_contact& c) {
        return c.read([](const auto& st) { return st.bands.size(); });
      })
      .def("copy", [](const py_vector_contact& c) { return c; });
}

}  // namespace elfric::python
