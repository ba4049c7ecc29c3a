// vppsim._core: the pybind11 binding of libvppsim's embedding interface
// (app/embed.h). It only converts: C++ tables to numpy arrays, InputError to
// vppsim.ScenarioError with .file and .line. The Python API users call, with
// its docstrings, is python/vppsim/__init__.py.
//
// Every call into the library runs without the GIL (py::gil_scoped_release),
// so other Python threads go on while a run, a hop or a sweep computes; the
// results are converted to Python objects after the GIL is taken back.
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "app/embed.h"

namespace py = pybind11;
using namespace vppsim::embed;

namespace {

py::array_t<double> arrayOf(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<double> matrixOf(const std::vector<double>& row_major, std::size_t n) {
  py::array_t<double> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(n)});
  std::copy(row_major.begin(), row_major.end(), a.mutable_data());
  return a;
}

// {name: numpy array of float} for number columns, {name: list of str} for
// text columns (__init__.py makes those numpy arrays of str), in column order.
py::dict dictOf(const Table& table) {
  py::dict d;
  for (const Column& c : table) {
    if (c.text)
      d[py::str(c.name)] = py::cast(c.texts);
    else
      d[py::str(c.name)] = arrayOf(c.numbers);
  }
  return d;
}

py::dict runDict(const RunTables& r) {
  py::dict d;
  d["name"] = r.name;
  d["outcome"] = r.outcome;
  d["reason"] = r.reason;
  d["apex"] = dictOf(r.apex);
  d["events"] = dictOf(r.events);
  d["trajectory"] = dictOf(r.trajectory);
  return d;
}

py::dict stepDict(const ReturnMap::Step& s) {
  py::dict d;
  d["ok"] = s.ok;
  d["next"] = s.ok ? py::object(arrayOf(s.next)) : py::object(py::none());
  d["hop_time"] = s.hop_time;
  d["outcome"] = s.outcome;
  d["reason"] = s.reason;
  return d;
}

std::vector<double> apexOf(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 1) throw std::invalid_argument("the apex vector must be one-dimensional");
  return {a.data(), a.data() + a.size()};
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "The binding of libvppsim (app/embed.h); use the vppsim package, not this module.";

  // A ValueError, as bad input is; .file and .line say where (None when the
  // message names none).
  static py::handle scenario_error = PyErr_NewExceptionWithDoc(
      "vppsim.ScenarioError", "Bad input, with the CLI's message: .file and .line say where (or None).",
      PyExc_ValueError, nullptr);
  m.attr("ScenarioError") = scenario_error;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object error = py::reinterpret_borrow<py::object>(scenario_error)(e.what());
      error.attr("file") = e.file().empty() ? py::object(py::none()) : py::object(py::str(e.file()));
      error.attr("line") = e.line() ? py::object(py::int_(e.line())) : py::object(py::none());
      PyErr_SetObject(scenario_error.ptr(), error.ptr());
    }
  });

  py::class_<ScenarioRef>(m, "Scenario")
      .def_property_readonly("name", &ScenarioRef::name)
      .def_property_readonly("description", &ScenarioRef::description)
      .def_property_readonly("file", &ScenarioRef::file)
      .def_property_readonly("model", &ScenarioRef::model)
      .def_property_readonly("apex_names", &ScenarioRef::apexNames)
      .def_property_readonly("variants", &ScenarioRef::variants)
      .def_property_readonly("has_sweep", &ScenarioRef::hasSweep)
      .def("__repr__",
           [](const ScenarioRef& s) { return "<vppsim.Scenario " + s.name() + " from " + s.file() + ">"; });

  m.def("read_scenario", &readScenario, py::arg("path"), py::arg("sets"),
        py::call_guard<py::gil_scoped_release>());

  m.def(
      "run",
      [](const ScenarioRef& s, const std::string& out, bool force) {
        RunOutput r;
        {
          py::gil_scoped_release release;
          r = run(s, out, force);
        }
        py::list runs;
        for (const RunTables& t : r.runs) runs.append(runDict(t));
        py::dict d;
        d["runs"] = runs;
        d["summary_json"] = r.summary_json;
        d["exit_status"] = r.exit_status;
        return d;
      },
      py::arg("scenario"), py::arg("out"), py::arg("force"));

  py::class_<ReturnMap>(m, "ReturnMap")
      .def(py::init<const ScenarioRef&>(), py::call_guard<py::gil_scoped_release>())
      .def("hop",
           [](const ReturnMap& f, const py::array_t<double, py::array::c_style | py::array::forcecast>& s) {
             const std::vector<double> apex = apexOf(s);
             ReturnMap::Step step;
             {
               py::gil_scoped_release release;
               step = f(apex);
             }
             return stepDict(step);
           })
      .def("jacobian",
           [](const ReturnMap& f, const py::array_t<double, py::array::c_style | py::array::forcecast>& s) {
             const std::vector<double> apex = apexOf(s);
             std::vector<double> j;
             {
               py::gil_scoped_release release;
               j = f.jacobian(apex);
             }
             return matrixOf(j, f.size());
           })
      .def("fixed_point",
           [](const ReturnMap& f) {
             ReturnMap::FixedPoint r;
             {
               py::gil_scoped_release release;
               r = f.fixedPoint();
             }
             py::dict d;
             d["ok"] = r.ok;
             d["failure"] = r.failure;
             if (r.ok) {
               d["point"] = arrayOf(r.point);
               d["jacobian"] = matrixOf(r.jacobian, f.size());
               d["eigen_real"] = arrayOf(r.eigen_real);
               d["eigen_imag"] = arrayOf(r.eigen_imag);
               d["lambda_max"] = r.lambda_max;
               d["residual"] = r.residual;
             }
             return d;
           })
      .def_property_readonly("start", [](const ReturnMap& f) { return arrayOf(f.start()); })
      .def_property_readonly("size", &ReturnMap::size)
      .def_property_readonly("hops", &ReturnMap::hops);

  m.def(
      "sweep",
      [](const ScenarioRef& s, unsigned threads) {
        SweepOutput r;
        {
          py::gil_scoped_release release;
          r = sweep(s, threads);
        }
        py::dict d;
        d["table"] = dictOf(r.table);
        d["threads"] = r.threads;
        d["seconds"] = r.seconds;
        return d;
      },
      py::arg("scenario"), py::arg("threads"));

  m.def("load_plugins", &loadPlugins, py::arg("paths"), py::arg("search_path"));
  m.def("catalogue_json", &catalogueJson);
}
