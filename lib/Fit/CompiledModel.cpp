#include "CompiledModel.h"
#include "brdf/Expansions.h"
#include "brdf/Target.h"
#include "brdf/OutputFile.h"
#include <fmt/format.h>
#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace brdf {

namespace {

// A temporary directory, removed with everything in it when it goes.
struct ScratchDirectory {
  std::string path;
  ScratchDirectory() {
    std::error_code unusable;
    std::filesystem::path tmp = std::filesystem::temp_directory_path(unusable);
    std::string pattern = ((unusable ? std::filesystem::path("/tmp") : tmp) / "brdf-fit-XXXXXX").string();
    if (mkdtemp(pattern.data()))
      path = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    if (!path.empty())
      std::filesystem::remove_all(path, ignored);
  }
};

std::string shellQuoted(const std::string &s) {
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

} // namespace

Expected<std::unique_ptr<CompiledModel>> CompiledModel::compile(const Function &source, const std::string &compiler) {
  // A fixed name: the header's namespace is then brdf::fit_model.
  Function f = cloneFunction(source);
  f.name = "fit_model";
  TargetOptions options;
  options.emit = EmitKind::Gradient;
  Expected<std::string> header = createTarget("cpp")->emit(f, options);
  if (!header)
    return failure("the C++ target: " + header.error());
  // Samples are MeasuredSample: wi, wo, rgb, nine doubles.
  static_assert(sizeof(MeasuredSample) == 9 * sizeof(double));
  std::string setters;
  for (size_t i = 0; i < f.params.size(); ++i)
    setters += fmt::format("  brdf::fit_model::set_param(p, \"{}\", values + {});\n", f.params[i].name, 3 * i);
  std::string wrapper = fmt::format(R"(#include "model.h"
extern "C" void brdfc_fit_evaluate(const double *values, const double *samples, std::size_t n, double *rgb,
                                   double *grad) {{
  brdf::fit_model::Params p;
{0}  (void)values;
  constexpr std::size_t k = brdf::fit_model::gradient_size;
  for (std::size_t i = 0; i < n; ++i)
    brdf::fit_model::eval_grad<double>(samples + 9 * i, samples + 9 * i + 3, p, rgb + 3 * i,
                                       reinterpret_cast<double (*)[3]>(grad + 3 * k * i));
}}
)",
                                    setters);
  ScratchDirectory dir;
  if (dir.path.empty())
    return failure("cannot make a temporary directory for the generated code");
  {
    std::ofstream(dir.path + "/model.h") << *header;
    std::ofstream(dir.path + "/wrapper.cpp") << wrapper;
  }
  const std::string flags = "-std=c++20 -O2 -march=native -shared -fPIC";
  std::string command = compiler + " " + flags + " " + shellQuoted(dir.path + "/wrapper.cpp") + " -o " +
                        shellQuoted(dir.path + "/model.so") + " > " + shellQuoted(dir.path + "/log.txt") + " 2>&1";
  int status = std::system(command.c_str());
  if (status != 0) {
    std::ifstream log(dir.path + "/log.txt");
    std::string first;
    std::getline(log, first);
    return failure("'" + compiler + "' failed to compile the model" + (first.empty() ? "" : ": " + first));
  }
  std::unique_ptr<CompiledModel> model(new CompiledModel());
  model->handle_ = dlopen((dir.path + "/model.so").c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!model->handle_)
    return failure(std::string("cannot load the compiled model: ") + dlerror());
  model->function_ = reinterpret_cast<EvaluateFunction>(dlsym(model->handle_, "brdfc_fit_evaluate"));
  if (!model->function_)
    return failure("the compiled model has no brdfc_fit_evaluate");
  model->description_ = "generated C++ (eval_grad), " + compiler + " " + flags;
  return model;
}

CompiledModel::~CompiledModel() {
  if (handle_)
    dlclose(handle_);
}

} // namespace brdf
