// The `brdfc` Python module: the public API (include/brdfc) for Python,
// with errors raised as brdfc.Error carrying the diagnostics as data.
#include "brdfc/Compiler.h"
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace py = pybind11;
using namespace brdfc;

namespace {

// A compiled BRDF with the warnings it compiled with.
struct PyModule {
  Module module;
  Diagnostics diagnostics;
};

// Thrown inside the bindings, raised in Python as brdfc.Error.
struct DiagnosticsError {
  Diagnostics diagnostics;
};

const char *severityName(Severity s) {
  switch (s) {
  case Severity::Note: return "note";
  case Severity::Warning: return "warning";
  case Severity::Error: return "error";
  }
  return "error";
}

template <class T> T valueOrRaise(Result<T> r) {
  if (!r)
    throw DiagnosticsError{std::move(r.diagnostics)};
  return std::move(*r.value);
}

void raiseOnError(Diagnostics d) {
  if (d.hasErrors())
    throw DiagnosticsError{std::move(d)};
}

EmitOptions emitOptions(const std::string &emit, const std::string &stage, const std::string &profile,
                        const std::string &prefix = "", const std::string &params = "uniforms") {
  return valueOrRaise(emitOptionsNamed(emit, stage, profile, prefix, params)); // brdfc.Error, as every other failure
}

// {"ks": 0.5, "kd": (1, 0.5, 0)} as brdf-eval's --param / brdf-opt's --bind
// assignments; repr() keeps every float exactly.
// A key that is not a str, or a value that is neither a number nor a
// sequence of numbers, is a TypeError naming it (as pybind11's own argument
// checks), not the RuntimeError of a failed cast.
std::vector<std::string> assignments(const py::dict &values) {
  std::vector<std::string> out;
  auto number = [](py::handle key, py::handle v) {
    if (!py::isinstance<py::float_>(v) && !py::isinstance<py::int_>(v))
      throw py::type_error("the value of '" + py::str(key).cast<std::string>() +
                           "' must be a number or a sequence of numbers, not " +
                           py::str(py::type::of(v).attr("__name__")).cast<std::string>());
    return py::repr(py::float_(v.cast<double>())).cast<std::string>();
  };
  for (auto [key, value] : values) {
    if (!py::isinstance<py::str>(key))
      throw py::type_error("parameter names must be str, not " +
                           py::str(py::type::of(key).attr("__name__")).cast<std::string>());
    std::string text = key.cast<std::string>() + "=";
    if (py::isinstance<py::sequence>(value) && !py::isinstance<py::str>(value)) {
      std::string sep;
      for (py::handle component : value.cast<py::sequence>()) {
        text += sep + number(key, component);
        sep = ",";
      }
    } else {
      text += number(key, value);
    }
    out.push_back(text);
  }
  return out;
}

std::vector<double> flatten(const std::vector<std::array<double, 3>> &directions) {
  std::vector<double> flat;
  flat.reserve(3 * directions.size());
  for (const auto &d : directions)
    flat.insert(flat.end(), d.begin(), d.end());
  return flat;
}

py::handle errorType;

} // namespace

PYBIND11_MODULE(brdfc, m) {
  m.doc() = "brdfc: compile analytic BRDFs to GLSL, HLSL and C++, optimise and evaluate them";
  m.attr("__version__") = BRDFC_VERSION;

  py::class_<FixIt>(m, "FixIt")
      .def_property_readonly("line", [](const FixIt &f) { return f.range.begin.line; })
      .def_property_readonly("column", [](const FixIt &f) { return f.range.begin.column; })
      .def_property_readonly("end_line", [](const FixIt &f) { return f.range.end.line; })
      .def_property_readonly("end_column", [](const FixIt &f) { return f.range.end.column; })
      .def_readonly("replacement", &FixIt::replacement);

  py::class_<Diagnostic>(m, "Diagnostic")
      .def_property_readonly("severity", [](const Diagnostic &d) { return severityName(d.severity); })
      .def_readonly("file", &Diagnostic::file)
      .def_property_readonly("line", &Diagnostic::line)
      .def_property_readonly("column", &Diagnostic::column)
      .def_property_readonly("end_line", [](const Diagnostic &d) { return d.range.end.line; })
      .def_property_readonly("end_column", [](const Diagnostic &d) { return d.range.end.column; })
      .def_property_readonly("warning",
                             [](const Diagnostic &d) -> py::object {
                               if (d.warning.empty())
                                 return py::none();
                               return py::str(d.warning);
                             })
      .def_readonly("message", &Diagnostic::message)
      .def_readonly("notes", &Diagnostic::notes)
      .def_readonly("fixits", &Diagnostic::fixIts)
      .def("__repr__", [](const Diagnostic &d) {
        return "<Diagnostic " + d.file + ":" + std::to_string(d.line()) + ":" + std::to_string(d.column()) + " " +
               severityName(d.severity) + ": " + d.message + ">";
      });

  py::class_<ParameterReflection>(m, "Parameter")
      .def_readonly("name", &ParameterReflection::name)
      .def_readonly("uniform", &ParameterReflection::uniform)
      .def_property_readonly("type",
                             [](const ParameterReflection &p) {
                               return p.kind == ParamKind::Color ? "color" : p.kind == ParamKind::Bool ? "bool" : "float";
                             })
      .def_property_readonly("default",
                             [](const ParameterReflection &p) -> py::object {
                               if (p.kind == ParamKind::Color)
                                 return py::make_tuple(p.defaultValue[0], p.defaultValue[1], p.defaultValue[2]);
                               if (p.kind == ParamKind::Bool)
                                 return py::bool_(p.defaultValue[0] != 0);
                               return py::float_(p.defaultValue[0]);
                             })
      .def_readonly("range", &ParameterReflection::range)
      .def_readonly("implicit", &ParameterReflection::implicit)
      .def_readonly("doc", &ParameterReflection::doc)
      .def_readonly("widget", &ParameterReflection::widget)
      .def_property_readonly("scale",
                             [](const ParameterReflection &p) -> py::object {
                               if (p.kind != ParamKind::Float)
                                 return py::none();
                               return py::str(p.logScale ? "log" : "linear");
                             })
      .def_readonly("offset", &ParameterReflection::offset);

  py::class_<ParameterBufferReflection>(m, "ParameterBuffer")
      .def_readonly("name", &ParameterBufferReflection::name)
      .def_readonly("layout", &ParameterBufferReflection::layout)
      .def_property_readonly("binding",
                             [](const ParameterBufferReflection &b) -> py::object {
                               if (b.binding.empty())
                                 return py::none();
                               return py::str(b.binding);
                             })
      .def_readonly("size", &ParameterBufferReflection::size);

  py::class_<Reflection>(m, "Reflection")
      .def_readonly("name", &Reflection::name)
      .def_readonly("target", &Reflection::target)
      .def_readonly("function", &Reflection::function)
      .def_readonly("cosine_included", &Reflection::cosineIncluded)
      .def_readonly("parameters", &Reflection::parameters)
      .def_readonly("buffer", &Reflection::buffer)
      .def_readonly("builtins", &Reflection::builtins)
      .def_readonly("json", &Reflection::json);

  py::class_<PyModule>(m, "Module")
      .def_property_readonly("name", [](const PyModule &p) { return p.module.name(); })
      .def_property_readonly("ir", [](const PyModule &p) { return p.module.ir(); })
      .def_property_readonly("instruction_count", [](const PyModule &p) { return p.module.instructionCount(); })
      .def_property_readonly("warnings", [](const PyModule &p) { return p.diagnostics.all(); });

  static py::exception<DiagnosticsError> error(m, "Error");
  errorType = error;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p)
        std::rethrow_exception(p);
    } catch (const DiagnosticsError &e) {
      py::object exception = py::reinterpret_borrow<py::object>(errorType)(e.diagnostics.format());
      exception.attr("diagnostics") = py::cast(e.diagnostics.all());
      PyErr_SetObject(errorType.ptr(), exception.ptr());
    }
  });

  py::class_<Compiler>(m, "Compiler")
      .def(py::init<>())
      .def(
          "compile",
          [](const Compiler &c, const std::string &source, const std::string &name,
             const std::vector<std::string> &warnings) {
            Result<Module> r = c.compile(source, name, CompileOptions{warnings});
            Diagnostics d = r.diagnostics;
            return PyModule{valueOrRaise(std::move(r)), std::move(d)};
          },
          py::arg("source"), py::arg("name") = "<memory>", py::arg("warnings") = std::vector<std::string>(),
          "Compiles a .brdf source (or .bir IR) held in a string; raises brdfc.Error. warnings=['no-shadow-builtin', "
          "'error'] are the tools' -W options without '-W'.")
      .def(
          "compile_file",
          [](const Compiler &c, const std::string &path, const std::vector<std::string> &warnings) {
            Result<Module> r = c.compileFile(path, CompileOptions{warnings});
            Diagnostics d = r.diagnostics;
            return PyModule{valueOrRaise(std::move(r)), std::move(d)};
          },
          py::arg("path"), py::arg("warnings") = std::vector<std::string>())
      .def(
          "optimize",
          [](const Compiler &c, PyModule &p, const std::string &pipeline, const py::dict &bind, bool fastMath,
             bool guard, bool preciseMath) {
            Pipeline spec = valueOrRaise(parsePipeline(pipeline));
            spec.bindings = assignments(bind);
            spec.passOptions.fastMath = fastMath;
            spec.passOptions.guard = guard;
            spec.preciseMath = preciseMath;
            raiseOnError(c.optimize(p.module, spec));
          },
          py::arg("module"), py::arg("pipeline") = "-O2", py::arg("bind") = py::dict(), py::arg("fast_math") = false,
          py::arg("guard") = true, py::arg("precise_math") = false,
          "Runs '-O0'..'-O3' or a pass list 'constfold,cse' on the module in place; bind={'ks': 0} specialises.")
      .def(
          "emit",
          [](const Compiler &c, const PyModule &p, const std::string &target, const std::string &emit,
             const std::string &stage, const std::string &profile, const std::string &prefix,
             const std::string &params) {
            return valueOrRaise(c.emit(p.module, target, emitOptions(emit, stage, profile, prefix, params)));
          },
          py::arg("module"), py::arg("target") = "glsl", py::arg("emit") = "shader", py::arg("stage") = "fragment",
          py::arg("profile") = "", py::arg("prefix") = "", py::arg("params") = "uniforms")
      .def(
          "emit_all",
          [](const Compiler &c, const PyModule &p, const std::string &target, const std::string &profile) {
            py::dict files;
            for (Output &o : valueOrRaise(c.emitAll(p.module, target, emitOptions("shader", "fragment", profile))))
              files[py::str(o.name)] = o.text;
            return files;
          },
          py::arg("module"), py::arg("target") = "glsl", py::arg("profile") = "",
          "Every file the target writes for the module: {file name: text}.")
      .def(
          "reflect",
          [](const Compiler &c, const PyModule &p, const std::string &target, const std::string &prefix,
             const std::string &params) {
            return valueOrRaise(c.reflect(p.module, target, emitOptions("reflection", "fragment", "", prefix, params)));
          },
          py::arg("module"), py::arg("target") = "glsl", py::arg("prefix") = "", py::arg("params") = "uniforms",
          "The target's reflection: parameters with names, doc, widget, scale and buffer offsets.")
      .def(
          "evaluate",
          [](const Compiler &c, const PyModule &p, const std::vector<std::array<double, 3>> &wi,
             const std::vector<std::array<double, 3>> &wo, const py::dict &params, bool normalize) {
            std::vector<double> rgb = valueOrRaise(
                c.evaluate(p.module, flatten(wi), flatten(wo), assignments(params), EvaluateOptions{normalize}));
            py::list out;
            for (size_t i = 0; i < rgb.size(); i += 3)
              out.append(py::make_tuple(rgb[i], rgb[i + 1], rgb[i + 2]));
            return out;
          },
          py::arg("module"), py::arg("wi"), py::arg("wo"), py::arg("params") = py::dict(), py::arg("normalize") = false,
          "The reference interpreter (double) at pairs of unit directions in the local frame: a list of (r, g, b); "
          "normalize=True scales other lengths to 1, as brdf-eval --normalize.")
      .def(
          "sample",
          [](const Compiler &c, const PyModule &p, const std::vector<std::array<double, 2>> &u,
             const std::vector<std::array<double, 3>> &wo, const py::dict &params, bool normalize) {
            std::vector<double> flatU;
            for (const auto &pair : u)
              flatU.insert(flatU.end(), pair.begin(), pair.end());
            std::vector<SampleValue> drawn = valueOrRaise(
                c.sample(p.module, flatU, flatten(wo), assignments(params), EvaluateOptions{normalize}));
            py::list out;
            for (const SampleValue &s : drawn)
              out.append(py::make_tuple(py::make_tuple(s.wi[0], s.wi[1], s.wi[2]), s.pdf,
                                        py::make_tuple(s.value[0], s.value[1], s.value[2])));
            return out;
          },
          py::arg("module"), py::arg("u"), py::arg("wo"), py::arg("params") = py::dict(), py::arg("normalize") = false,
          "The importance sampler (docs/sampling.md) as brdf-eval --sample: for each (u1, u2) in [0, 1)^2 and "
          "outgoing direction, a tuple (wi, pdf, value); wi below the surface has pdf 0 and value (0, 0, 0).")
      .def(
          "pdf",
          [](const Compiler &c, const PyModule &p, const std::vector<std::array<double, 3>> &wi,
             const std::vector<std::array<double, 3>> &wo, const py::dict &params, bool normalize) {
            return valueOrRaise(
                c.pdf(p.module, flatten(wi), flatten(wo), assignments(params), EvaluateOptions{normalize}));
          },
          py::arg("module"), py::arg("wi"), py::arg("wo"), py::arg("params") = py::dict(), py::arg("normalize") = false,
          "The density per unit solid angle with which sample() draws each wi given its wo (brdf-eval --pdf).")
      .def(
          "gradient",
          [](const Compiler &c, const PyModule &p, const std::vector<std::array<double, 3>> &wi,
             const std::vector<std::array<double, 3>> &wo, const py::dict &params,
             const std::vector<std::string> &wrt, bool normalize) {
            GradientValues g = valueOrRaise(
                c.gradient(p.module, flatten(wi), flatten(wo), assignments(params), wrt, EvaluateOptions{normalize}));
            const size_t stride = 3 * (g.names.size() + 1);
            py::list values, partials;
            for (size_t i = 0; i < g.values.size(); i += stride) {
              values.append(py::make_tuple(g.values[i], g.values[i + 1], g.values[i + 2]));
              py::dict d;
              for (size_t k = 0; k < g.names.size(); ++k) {
                const double *x = &g.values[i + 3 * (k + 1)];
                d[py::str(g.names[k])] = py::make_tuple(x[0], x[1], x[2]);
              }
              partials.append(d);
            }
            return py::make_tuple(values, partials);
          },
          py::arg("module"), py::arg("wi"), py::arg("wo"), py::arg("params") = py::dict(),
          py::arg("wrt") = std::vector<std::string>{}, py::arg("normalize") = false,
          "The value and its derivatives (docs/derivatives.md), as brdf-eval --gradient: a tuple (values, partials), "
          "values a list of (r, g, b), partials a list of {name: (dr, dg, db)} per pair ('kd.r' for a colour's); "
          "wrt names the parameters (default: every float and colour one).")
      .def(
          "sampling_strategy", [](const Compiler &c, const PyModule &p) { return c.samplingStrategy(p.module); },
          py::arg("module"),
           "The sampler's lobes joined by '+', e.g. 'cosine+ggx' (brdf-opt --remarks=sampling says why).")
      .def("targets", [](const Compiler &c) {
        std::vector<std::string> names;
        for (const RegistryEntry &t : c.targets())
          names.push_back(t.name);
        return names;
      })
      .def("passes", [](const Compiler &c) {
        std::vector<std::string> names;
        for (const RegistryEntry &t : c.passes())
          names.push_back(t.name);
        return names;
      });
}
