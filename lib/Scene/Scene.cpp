#include "brdf/Scene.h"
#include "brdf/JsonText.h"
#include "ShaderInterface.h"
#include "brdf/IRPrinter.h"
#include "brdf/ModuleLoader.h"
#include "brdf/OutputFile.h"
#include "brdf/PassManager.h"
#include "brdf/Specialization.h"
#include "brdf/Spelling.h"
#include "brdf/Target.h"
#include "brdf/TargetOutputs.h"
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace brdf {
namespace {

using Json = nlohmann::ordered_json;

struct TargetChoice {
  std::string target, profile, spelling; // spelling as the scene wrote it
};

// The files one target writes for one material, by suffix.
std::vector<TargetOutput> outputsFor(const TargetChoice &t) { return targetOutputs(t.target, t.profile); }

unsigned varyingCount(const Function &f) {
  return unsigned(ShaderInterface::stagesOf(f).varyings.size());
}

class SceneBuilder {
public:
  SceneBuilder(const std::string &path, const SceneBuildOptions &options, std::ostream &diagnostics)
      : path_(path), name_(std::filesystem::path(path).filename().string()), options_(options),
        diagnostics_(diagnostics) {}

  SceneBuildResult run() {
    Json scene;
    if (!load(scene))
      return std::move(result_);
    std::vector<TargetChoice> targets = readTargets(scene);
    if (!scene.contains("materials") || !scene["materials"].is_array() || scene["materials"].empty()) {
      fail("materials", "a scene needs a non-empty array \"materials\"");
      return std::move(result_);
    }
    std::set<std::string> used = usedMaterials(scene);
    Json manifest;
    manifest["scene"] = name_;
    Json targetList = Json::array();
    for (const TargetChoice &t : targets)
      targetList.push_back(t.spelling);
    manifest["targets"] = targetList;
    Json materials = Json::array();
    std::map<std::string, std::string> outputOf; // specialised IR -> first material's file stem
    std::set<std::string> names;
    std::ostringstream report;
    if (options_.report)
      report << "material             brdf                                instructions  uniforms  varyings  builtins\n";
    for (size_t i = 0; i < scene["materials"].size(); ++i) {
      const Json &m = scene["materials"][i];
      std::string where = "materials[" + std::to_string(i) + "]";
      if (!m.is_object()) {
        fail(where, "a material is an object with \"name\" and \"brdf\"");
        continue;
      }
      std::string name = stringField(m, "name", where);
      std::string brdf = stringField(m, "brdf", where);
      if (name.empty() || brdf.empty())
        continue;
      if (!std::all_of(name.begin(), name.end(),
                       [](char c) { return std::isalnum((unsigned char)c) || c == '-' || c == '_'; })) {
        fail(where + ".name", "'" + name + "' is not a file name: use letters, digits, '-' and '_'");
        continue;
      }
      if (!names.insert(name).second) {
        fail(where + ".name", "two materials are named '" + name + "'");
        continue;
      }
      if (!used.count(name)) {
        Json skipped;
        skipped["name"] = name;
        skipped["skipped"] = "no object uses it";
        materials.push_back(skipped);
        continue;
      }
      Json entry = buildMaterial(m, where, name, brdf, targets, outputOf, report);
      if (!entry.is_null())
        materials.push_back(entry);
    }
    for (const std::string &u : used)
      if (!names.count(u))
        fail("objects", "an object uses material '" + u + "', which the scene does not define");
    if (!result_.errors.empty()) {
      result_.files.clear();
      return std::move(result_);
    }
    manifest["materials"] = materials;
    result_.files["manifest.json"] = jsonText(manifest);
    result_.report = report.str();
    return std::move(result_);
  }

private:
  void fail(const std::string &where, const std::string &message) {
    result_.errors.push_back(name_ + ": " + where + ": " + message);
  }

  bool load(Json &scene) {
    Expected<std::string> read = readWholeFile(path_);
    if (!read) {
      result_.errors.push_back(read.error());
      return false;
    }
    const std::string &text = *read;
    try {
      scene = Json::parse(text);
    } catch (const Json::parse_error &e) {
      // nlohmann gives a byte offset: say line and column as elsewhere.
      size_t offset = std::min<size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
      unsigned line = 1, column = 1;
      for (size_t k = 0; k < offset; ++k) {
        if (text[k] == '\n') {
          ++line;
          column = 1;
        } else {
          ++column;
        }
      }
      std::string what = e.what();
      size_t colon = what.find("syntax error");
      result_.errors.push_back(name_ + ":" + std::to_string(line) + ":" + std::to_string(column) +
                               ": error: " + (colon == std::string::npos ? what : what.substr(colon)));
      return false;
    } catch (const Json::exception &e) {
      // A number beyond double ("alpha": 1e400) is out_of_range.406, with
      // no position: say what nlohmann says without its tag.
      std::string what = e.what();
      size_t tag = what.find("] ");
      fail("(top level)", tag == std::string::npos ? what : what.substr(tag + 2));
      return false;
    }
    if (!scene.is_object()) {
      fail("(top level)", "a scene is a JSON object with \"materials\"");
      return false;
    }
    return true;
  }

  std::string stringField(const Json &object, const char *key, const std::string &where) {
    if (!object.contains(key)) {
      fail(where, std::string("missing \"") + key + "\"");
      return "";
    }
    if (!object[key].is_string()) {
      fail(where + "." + key, "must be a string");
      return "";
    }
    return object[key].get<std::string>();
  }

  std::vector<TargetChoice> readTargets(const Json &scene) {
    std::vector<TargetChoice> targets;
    if (!scene.contains("targets")) {
      targets.push_back({"glsl", "", "glsl"});
      return targets;
    }
    if (!scene["targets"].is_array()) {
      fail("targets", "an array of target names such as \"glsl:es300\", \"hlsl\", \"cpp\"");
      return targets;
    }
    for (size_t i = 0; i < scene["targets"].size(); ++i) {
      const Json &t = scene["targets"][i];
      std::string where = "targets[" + std::to_string(i) + "]";
      if (!t.is_string()) {
        fail(where, "a target is a string such as \"glsl:es300\"");
        continue;
      }
      std::string s = t.get<std::string>();
      size_t colon = s.find(':');
      TargetChoice c{s.substr(0, colon), colon == std::string::npos ? "" : s.substr(colon + 1), s};
      if (!createTarget(c.target)) {
        fail(where, "unknown target '" + c.target + "'; the targets are: " + knownTargetList());
        continue;
      }
      // Two targets that write a file of the same name (the same target
      // twice, or "cpp" and "cpp:include") would leave one of them behind.
      bool clash = false;
      for (const TargetOutput &o : outputsFor(c))
        for (size_t j = 0; j < targets.size() && !clash; ++j)
          for (const TargetOutput &earlier : outputsFor(targets[j]))
            if (earlier.suffix == o.suffix && !clash) {
              fail(where, "'" + c.spelling + "' writes the same files (NAME" + o.suffix + ") as '" +
                              targets[j].spelling + "'; list one of them");
              clash = true;
            }
      if (!clash)
        targets.push_back(c);
    }
    return targets;
  }

  std::set<std::string> usedMaterials(const Json &scene) {
    std::set<std::string> used;
    if (!scene.contains("objects")) {
      for (const Json &m : scene["materials"])
        if (m.is_object() && m.contains("name") && m["name"].is_string())
          used.insert(m["name"].get<std::string>());
      return used;
    }
    if (!scene["objects"].is_array()) {
      fail("objects", "an array of objects, each with a \"material\"");
      return used;
    }
    for (size_t i = 0; i < scene["objects"].size(); ++i) {
      const Json &o = scene["objects"][i];
      std::string where = "objects[" + std::to_string(i) + "]";
      if (!o.is_object() || !o.contains("material") || !o["material"].is_string())
        fail(where, "an object needs a \"material\" naming one of the scene's materials");
      else
        used.insert(o["material"].get<std::string>());
    }
    return used;
  }

  // The value a JSON item gives a parameter, or an error.
  std::string jsonValue(const Json &v, const Parameter &p, std::array<double, 3> &out) {
    if (p.kind == ParamKind::Bool && v.is_boolean()) {
      out = {v.get<bool>() ? 1.0 : 0.0, 0, 0};
      return "";
    }
    if (v.is_number()) {
      double x = v.get<double>();
      out = {x, x, x};
      return "";
    }
    if (p.kind == ParamKind::Color && v.is_array() && v.size() == 3 &&
        std::all_of(v.begin(), v.end(), [](const Json &c) { return c.is_number(); })) {
      out = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
      return "";
    }
    const char *want = p.kind == ParamKind::Color ? "a colour: [r, g, b] or one number"
                       : p.kind == ParamKind::Bool ? "a bool: true or false"
                                                   : "a number";
    return "parameter '" + p.name + "' is " + want + ", not " + v.dump(-1, ' ', false, Json::error_handler_t::replace);
  }

  Json buildMaterial(const Json &m, const std::string &where, const std::string &name, const std::string &brdf,
                     const std::vector<TargetChoice> &targets, std::map<std::string, std::string> &outputOf,
                     std::ostringstream &report) {
    size_t errorsBefore = result_.errors.size();
    std::filesystem::path source = std::filesystem::path(path_).parent_path() / brdf;
    // Read once: the source may be a pipe or a device that a second read
    // would find empty (or wait on for ever).
    Expected<std::string> text = readWholeFile(source.string());
    if (!text) {
      std::error_code ec;
      bool missing = std::filesystem::symlink_status(source, ec).type() == std::filesystem::file_type::not_found;
      fail(where + ".brdf", missing ? "no such file '" + source.string() + "'" : text.error());
      return nullptr;
    }
    LoadedModule module = loadModuleFromText(source.string(), *text, diagnostics_);
    if (!module.function) {
      fail(where + ".brdf", "'" + brdf + "' does not compile (see the diagnostics above)");
      return nullptr;
    }
    Function &f = *module.function;
    std::vector<std::string> paramNames;
    for (const Parameter &p : f.params)
      paramNames.push_back(p.name);
    auto unknown = [&](const std::string &key, const std::string &field) {
      std::string near = closestMatch(key, paramNames);
      fail(where + "." + field, "'" + brdf + "' has no parameter '" + key + "'" +
                                    (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    };
    std::set<std::string> live;
    if (m.contains("live")) {
      if (!m["live"].is_array()) {
        fail(where + ".live", "an array of parameter names");
        return nullptr;
      }
      for (size_t k = 0; k < m["live"].size(); ++k) {
        const Json &l = m["live"][k];
        if (!l.is_string()) {
          fail(where + ".live[" + std::to_string(k) + "]", "a parameter name");
          continue;
        }
        if (f.findParam(l.get<std::string>()) < 0)
          unknown(l.get<std::string>(), "live[" + std::to_string(k) + "]");
        live.insert(l.get<std::string>());
      }
    }
    // Every parameter that is not live is bound: to the scene's value, or
    // to its default.
    std::vector<ParameterBinding> bindings;
    std::set<std::string> given;
    if (m.contains("bind") && !m["bind"].is_object()) {
      fail(where + ".bind", "an object of parameter values");
      return nullptr;
    }
    Json bound = Json::object();
    if (m.contains("bind"))
      for (auto it = m["bind"].begin(); it != m["bind"].end(); ++it) {
        std::string key = it.key(), field = "bind." + key;
        int index = f.findParam(key);
        if (index < 0) {
          unknown(key, field);
          continue;
        }
        if (live.count(key)) {
          fail(where + "." + field, "'" + key + "' is both bound and live");
          continue;
        }
        ParameterBinding b{unsigned(index), {}};
        std::string error = jsonValue(it.value(), f.params[size_t(index)], b.value);
        if (error.empty())
          error = checkParameterRange(f, b).error();
        if (!error.empty()) {
          fail(where + "." + field, error);
          continue;
        }
        given.insert(key);
        bindings.push_back(b);
      }
    for (size_t k = 0; k < f.params.size(); ++k) {
      const Parameter &p = f.params[k];
      if (!live.count(p.name) && !given.count(p.name))
        bindings.push_back({unsigned(k), p.defaultValue});
    }
    for (const ParameterBinding &b : bindings) {
      const Parameter &p = f.params[b.index];
      bound[p.name] = p.kind == ParamKind::Color ? Json::array({b.value[0], b.value[1], b.value[2]})
                      : p.kind == ParamKind::Bool ? Json(b.value[0] != 0)
                                                  : Json(b.value[0]);
    }
    if (result_.errors.size() != errorsBefore)
      return nullptr;

    // Before: the generic program at the same level.
    {
      std::ostringstream quiet; // its diagnostics were printed once already
      LoadedModule again = loadModuleFromText(source.string(), *text, quiet);
      PassManager pm;
      pm.addOptimizationLevel(options_.optimizationLevel);
      pm.run(*again.function);
      before_ = {again.function->body.size(), again.function->params.size(), varyingCount(*again.function),
                 again.function->usedBuiltins().size()};
    }
    bindParameters(f, bindings);
    PassManager pm;
    PassOptions passOptions;
    passOptions.assumeFinite = true; // a bound 0 switches its lobe off (docs/scenes.md)
    pm.setPassOptions(passOptions);
    pm.addOptimizationLevel(options_.optimizationLevel);
    if (Status added = pm.addPipeline("prune-interface"); !added) { // specialisation: unread parameters go
      fail(where, "internal error: " + added.error());
      return nullptr;
    }
    if (auto failures = pm.run(f); !failures.empty()) {
      fail(where, "internal error: " + failures.front());
      return nullptr;
    }
    std::string key = printFunction(f);
    Json entry;
    entry["name"] = name;
    entry["brdf"] = brdf;
    entry["bound"] = bound;
    Json uniforms = Json::array();
    for (const Parameter &p : f.params)
      uniforms.push_back(p.name);
    entry["uniforms"] = uniforms;
    Json builtins = Json::array();
    for (Builtin b : f.usedBuiltins())
      builtins.push_back(std::string(1, builtinName(b)));
    entry["builtins"] = builtins;
    entry["instructions"] = {{"generic", before_[0]}, {"specialised", f.body.size()}};
    if (options_.report) {
      char line[256];
      std::snprintf(line, sizeof line, "%-20s %-34s %5zu -> %-4zu %4zu -> %-3zu %4zu -> %-3zu %4zu -> %zu\n",
                    name.c_str(), brdf.c_str(), before_[0], f.body.size(), before_[1], f.params.size(), before_[2],
                    size_t(varyingCount(f)), before_[3], f.usedBuiltins().size());
      report << line;
    }
    auto shared = outputOf.find(key);
    if (shared != outputOf.end()) {
      entry["shares_output_of"] = shared->second;
      entry["files"] = filesOf(shared->second, targets);
      return entry;
    }
    outputOf[key] = name;
    f.name = name; // names the C++ namespace and the shader function after the material
    for (const TargetChoice &t : targets) {
      auto target = createTarget(t.target);
      for (const TargetOutput &o : outputsFor(t)) {
        Expected<std::string> text = target->emit(f, o.options);
        if (!text) {
          fail(where, "target " + t.spelling + ": " + text.error());
          return nullptr;
        }
        result_.files[name + o.suffix] = std::move(*text);
      }
    }
    entry["files"] = filesOf(name, targets);
    return entry;
  }

  static Json filesOf(const std::string &stem, const std::vector<TargetChoice> &targets) {
    Json files = Json::object();
    for (const TargetChoice &t : targets) {
      Json list = Json::array();
      for (const TargetOutput &o : outputsFor(t))
        list.push_back(stem + o.suffix);
      files[t.spelling] = list;
    }
    return files;
  }

  std::string path_, name_;
  SceneBuildOptions options_;
  std::ostream &diagnostics_;
  SceneBuildResult result_;
  std::array<size_t, 4> before_{};
};

} // namespace

SceneBuildResult buildScene(const std::string &scenePath, const SceneBuildOptions &options, std::ostream &diagnostics) {
  return SceneBuilder(scenePath, options, diagnostics).run();
}

size_t writeScene(const std::string &scenePath, const std::string &outDir, const SceneBuildOptions &options,
                  std::ostream &diagnostics, SceneBuildResult &result) {
  result = buildScene(scenePath, options, diagnostics);
  if (!result.errors.empty())
    return 0;
  // The files land all at once, the manifest last.
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto &[name, text] : result.files)
    if (name != "manifest.json")
      files.emplace_back(name, text);
  files.emplace_back("manifest.json", result.files.at("manifest.json"));
  if (Status e = writeFilesAtomically(outDir, files); !e) {
    result.errors.push_back(e.error());
    return 0;
  }
  return files.size();
}

} // namespace brdf
