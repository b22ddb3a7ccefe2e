// The public API as a user sees it: only include/brdfc, only libbrdfc.
#include "brdfc/Compiler.h"
#include <catch2/catch.hpp>
#include <tuple>
#include <fstream>
#include <sstream>

using namespace brdfc;

static std::string readFile(const std::string &path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

static const char *kPhong = "@name \"Phong\"\n"
                            "param kd: color = rgb(0.5, 0.4, 0.3)\n"
                            "param ks = 0.3 in [0, 1]\n"
                            "param shininess = 20 in [1, 500]\n"
                            "kd / pi + ks * max(0, R.O)^shininess\n";

TEST_CASE("compile errors come back as data with file, line, column, range and notes") {
  Compiler compiler;
  Result<Module> r = compiler.compile("x = 1\nd = flor(2.5)\nd\n", "dir/typo.brdf");
  REQUIRE_FALSE(r);
  REQUIRE(r.diagnostics.errorCount() == 1);
  const Diagnostic &d = r.diagnostics.all().front();
  CHECK(d.severity == Severity::Error);
  CHECK(d.file == "dir/typo.brdf");
  CHECK(d.line() == 2);
  CHECK(d.column() == 5);
  CHECK(d.range.end.column == 9);
  CHECK(d.message == "unknown function 'flor'");
  REQUIRE(d.notes.size() == 1);
  CHECK(d.notes[0].severity == Severity::Note);
  CHECK(d.notes[0].message == "did you mean 'floor'?");
  CHECK(d.notes[0].file == "dir/typo.brdf");
  // The suggestion is also an edit a tool can apply (brdf-studio's fix-it).
  REQUIRE(d.fixIts.size() == 1);
  CHECK(d.fixIts[0].replacement == "floor");
  CHECK(d.fixIts[0].range.begin.column == 5);
  CHECK(d.fixIts[0].range.end.column == 9);
  CHECK(r.diagnostics.format() == "dir/typo.brdf:2:5: error: unknown function 'flor'\n"
                                  "d = flor(2.5)\n"
                                  "    ^~~~\n"
                                  "    floor\n"
                                  "dir/typo.brdf:2:5: note: did you mean 'floor'?\n"
                                  "1 error generated.\n");
}

TEST_CASE("the formatter prints a fix-it under the caret") {
  // A diagnostic built by hand, formatted against a compiled source's text.
  Compiler compiler;
  Result<Module> compiled = compiler.compile("d = flor(2.5)\n", "f.brdf");
  REQUIRE_FALSE(compiled);
  Diagnostic d;
  d.file = "f.brdf";
  d.range = SourceRange({1, 5}, {1, 9});
  d.message = "unknown function 'flor'";
  d.fixIts.push_back(FixIt{d.range, "floor"});
  Diagnostics list({d}, compiled.diagnostics.source());
  CHECK(list.format() == "f.brdf:1:5: error: unknown function 'flor'\n"
                         "d = flor(2.5)\n"
                         "    ^~~~\n"
                         "    floor\n"
                         "1 error generated.\n");
}

TEST_CASE("a file is compiled under its path, an unreadable one is an error without a place") {
  Compiler compiler;
  Result<Module> m = compiler.compileFile(BRDF_SOURCE_DIR "/examples/ggx.brdf");
  REQUIRE(m);
  CHECK(m->name() == "GGX");
  Result<Module> fromText = compiler.compile(readFile(BRDF_SOURCE_DIR "/examples/ggx.brdf"), "ggx.brdf");
  REQUIRE(fromText);
  CHECK(fromText->ir() == m->ir());
  Result<Module> missing = compiler.compileFile("/nonexistent/x.brdf");
  REQUIRE_FALSE(missing);
  CHECK(missing.diagnostics.format().rfind("error: cannot", 0) == 0);
}

TEST_CASE("optimise by level or pass list, a wrong pass name is an error") {
  Compiler compiler;
  Result<Module> m = compiler.compile(kPhong, "phong.brdf");
  REQUIRE(m);
  size_t before = m->instructionCount();
  CHECK_FALSE(compiler.optimize(*m, "-O2").hasErrors());
  CHECK(m->instructionCount() < before);
  Diagnostics wrong = compiler.optimize(*m, "constfold,nosuchpass");
  REQUIRE(wrong.hasErrors());
  CHECK(wrong.all().front().message.find("nosuchpass") != std::string::npos);
  CHECK(compiler.optimize(*m, "-O7").hasErrors());
}

TEST_CASE("a pipeline binds parameters before its passes") {
  Compiler compiler;
  Result<Module> m = compiler.compile(kPhong, "phong.brdf");
  REQUIRE(m);
  Pipeline p;
  p.level = 2;
  p.bindings = {"ks=0"};
  REQUIRE_FALSE(compiler.optimize(*m, p).hasErrors());
  Result<Reflection> r = compiler.reflect(*m, "glsl");
  REQUIRE(r);
  REQUIRE(r->parameters.size() == 1); // ks bound, shininess dead with its lobe
  CHECK(r->parameters[0].name == "kd");
  Result<Module> fresh = compiler.compile(kPhong, "phong.brdf");
  Pipeline outOfRange;
  outOfRange.bindings = {"ks=2"};
  Diagnostics range = compiler.optimize(*fresh, outOfRange);
  REQUIRE(range.hasErrors());
  CHECK(range.all().front().message.rfind("--bind: ", 0) == 0);
  Pipeline unknown;
  unknown.bindings = {"nope=1"};
  CHECK(compiler.optimize(*m, unknown).hasErrors());
}

TEST_CASE("emit returns the target's text, emitAll names every file, an unknown target lists the known") {
  Compiler compiler;
  Result<Module> m = compiler.compile(kPhong, "phong.brdf");
  REQUIRE(m);
  Result<std::string> frag = compiler.emit(*m, "glsl");
  REQUIRE(frag);
  CHECK(frag->rfind("#version 330 core", 0) == 0);
  EmitOptions vertex;
  vertex.stage = ShaderStage::Vertex;
  vertex.profile = "450";
  Result<std::vector<Output>> all = compiler.emitAll(*m, "glsl", vertex);
  REQUIRE(all);
  REQUIRE(all->size() == 2);
  CHECK((*all)[0].name == "phong.450.frag");
  CHECK((*all)[1].name == "phong.450.vert");
  CHECK((*all)[1].text == *compiler.emit(*m, "glsl", vertex));
  size_t files = 0; // a temporary Result's value outlives the loop over it
  for (const Output &o : *compiler.emitAll(*m, "glsl"))
    files += o.text.rfind("#version 330 core", 0) == 0;
  CHECK(files == 2);
  Result<std::vector<Output>> cpp = compiler.emitAll(*m, "cpp");
  REQUIRE(cpp);
  CHECK((*cpp)[0].name == "phong.h");
  // Unreal: the .ush the node includes, then the node's Code.
  Result<std::vector<Output>> unreal = compiler.emitAll(*m, "unreal");
  REQUIRE(unreal);
  REQUIRE(unreal->size() == 2);
  CHECK((*unreal)[0].name == "phong.ush");
  CHECK((*unreal)[1].name == "phong.custom-node.hlsl");
  CHECK((*unreal)[1].text.find("return brdf_phong(I, O, N") != std::string::npos);
  Result<std::vector<Output>> unity = compiler.emitAll(*m, "unity");
  REQUIRE(unity);
  CHECK((*unity)[0].name == "phong.hlsl");
  // One rule for every output name: the source file's stem, sanitised to
  // one path component; the BRDF's @name (spaces, slashes) never is one.
  for (const auto &[source, display, expected] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"@name \"../../etc/x\"\n1\n", "materials/rough metal.brdf", "rough_metal.frag"},
           {"@name \"Blinn Phong\"\n1\n", "<memory>", "Blinn_Phong.frag"},
           {"@name \"../../etc/x\"\n1\n", "<memory>", "_._.._etc_x.frag"},
           {"@name \".hidden\"\n1\n", "<memory>", "_hidden.frag"}}) {
    Result<Module> named = compiler.compile(source, display);
    REQUIRE(named);
    Result<std::vector<Output>> out = compiler.emitAll(*named, "glsl");
    REQUIRE(out);
    CHECK((*out)[0].name == expected);
    CHECK((*out)[0].name.find('/') == std::string::npos);
  }
  Result<std::string> unknown = compiler.emit(*m, "metal");
  REQUIRE_FALSE(unknown);
  std::string registered; // from the registry: a new target edits no test
  for (const auto &t : compiler.targets())
    registered += (registered.empty() ? "" : ", ") + t.name;
  CHECK(unknown.diagnostics.format() == "error: unknown target 'metal'; the targets are: " + registered + "\n");
}

TEST_CASE("reflection as data matches the target's JSON") {
  Compiler compiler;
  Result<Module> m = compiler.compile(kPhong, "phong.brdf");
  REQUIRE(m);
  Result<Reflection> r = compiler.reflect(*m, "hlsl");
  REQUIRE(r);
  EmitOptions json;
  json.emit = EmitKind::Reflection;
  CHECK(r->json == *compiler.emit(*m, "hlsl", json));
  CHECK(r->name == "Phong");
  CHECK(r->target == "hlsl");
  REQUIRE(r->parameters.size() == 3);
  CHECK(r->parameters[0].kind == ParamKind::Color);
  CHECK(r->parameters[0].defaultValue == std::array<double, 3>{0.5, 0.4, 0.3});
  CHECK_FALSE(r->parameters[0].range);
  CHECK(r->parameters[1].name == "ks");
  REQUIRE(r->parameters[1].range);
  CHECK(r->parameters[1].range->second == 1);
  CHECK(r->parameters[2].defaultValue[0] == 20);
  CHECK(r->builtins == std::vector<std::string>{"I", "O", "N"}); // the interface, the same at every -O level
}

TEST_CASE("evaluate: the reference interpreter on arrays of directions") {
  Compiler compiler;
  Result<Module> m = compiler.compile(kPhong, "phong.brdf");
  REQUIRE(m);
  // Mirror direction: R.O = 1, so f = kd/pi + ks.
  std::vector<double> wi = {0, 0, 1, 0.6, 0, 0.8}, wo = {0, 0, 1, -0.6, 0, 0.8};
  Result<std::vector<double>> rgb = compiler.evaluate(*m, wi, wo, {"ks=0.5"});
  REQUIRE(rgb);
  REQUIRE(rgb->size() == 6);
  const double pi = 3.14159265358979323846;
  for (size_t pair = 0; pair < 2; ++pair) {
    CHECK((*rgb)[3 * pair + 0] == Approx(0.5 / pi + 0.5).epsilon(1e-12));
    CHECK((*rgb)[3 * pair + 2] == Approx(0.3 / pi + 0.5).epsilon(1e-12));
  }
  const std::vector<double> one = {0, 0, 1};
  CHECK_FALSE(compiler.evaluate(*m, wi, one));
  Result<std::vector<double>> badParam = compiler.evaluate(*m, wi, wo, {"kss=1"});
  REQUIRE_FALSE(badParam);
  CHECK(badParam.diagnostics.all().front().message.find("did you mean 'ks'") != std::string::npos);
}

TEST_CASE("gradient: the value's partial derivatives, as brdf-eval --gradient") {
  Compiler compiler;
  Result<Module> m = compiler.compile(kPhong, "phong.brdf");
  REQUIRE(m);
  // At the mirror direction R.O = 1: d/d ks = 1, d/d kd = 1/pi per channel.
  std::vector<double> wi = {0.6, 0, 0.8}, wo = {-0.6, 0, 0.8};
  Result<GradientValues> g = compiler.gradient(*m, wi, wo, {"ks=0.5"}, {"kd", "ks"});
  REQUIRE(g);
  REQUIRE(g->names == std::vector<std::string>{"kd.r", "kd.g", "kd.b", "ks"});
  REQUIRE(g->values.size() == 3 * 5);
  const double pi = 3.14159265358979323846;
  CHECK(g->values[3] == Approx(1 / pi).epsilon(1e-12)); // d r / d kd.r
  CHECK(g->values[4] == 0);                             // d g / d kd.r
  CHECK(g->values[12] == Approx(1).epsilon(1e-12));      // d r / d ks
  Result<GradientValues> wrong = compiler.gradient(*m, wi, wo, {}, {"kss"});
  REQUIRE_FALSE(wrong);
  CHECK(wrong.diagnostics.all().front().message.find("did you mean 'ks'") != std::string::npos);
}

TEST_CASE("sample and pdf: the importance sampler on arrays") {
  Compiler compiler;
  Result<Module> m = compiler.compile(kPhong, "phong.brdf");
  REQUIRE(m);
  CHECK(compiler.samplingStrategy(*m) == "cosine+phong");
  std::vector<double> u = {0.25, 0.0, 0.999, 0.5}, wo = {0, 0, 1, -0.6, 0, 0.8};
  Result<std::vector<SampleValue>> drawn = compiler.sample(*m, u, wo);
  REQUIRE(drawn);
  REQUIRE(drawn->size() == 2);
  for (size_t k = 0; k < 2; ++k) {
    const SampleValue &s = (*drawn)[k];
    INFO("sample " << k);
    REQUIRE(s.pdf > 0);
    std::vector<double> wi(s.wi.begin(), s.wi.end()), o(wo.begin() + 3 * k, wo.begin() + 3 * k + 3);
    Result<std::vector<double>> density = compiler.pdf(*m, wi, o, {}, EvaluateOptions{true});
    REQUIRE(density);
    CHECK((*density)[0] == Approx(s.pdf).epsilon(1e-12));
    Result<std::vector<double>> rgb = compiler.evaluate(*m, wi, o, {}, EvaluateOptions{true});
    REQUIRE(rgb);
    CHECK((*rgb)[0] == Approx(s.value[0]).epsilon(1e-12));
  }
  const std::vector<double> bad = {1.5, 0.5};
  Result<std::vector<SampleValue>> outside = compiler.sample(*m, bad, std::vector<double>{0, 0, 1});
  REQUIRE_FALSE(outside);
  CHECK(outside.diagnostics.all().front().message == "u[0] = (1.5, 0.5) is not in [0, 1)^2");
  CHECK_FALSE(compiler.sample(*m, u, std::vector<double>{0, 0, 1}));
  CHECK_FALSE(compiler.pdf(*m, wo, std::vector<double>{0, 0, 1}));
}

// The targets the registry's source lists (targets/Targets.def), so that a
// new target needs no edit here.
static const std::vector<std::string> kRegisteredTargets = {
#define BRDF_TARGET(Name, Factory, Description) Name,
#include "../../targets/Targets.def"
};

TEST_CASE("the registries are listed") {
  Compiler compiler;
  REQUIRE(compiler.targets().size() == kRegisteredTargets.size());
  for (size_t i = 0; i < kRegisteredTargets.size(); ++i)
    CHECK(compiler.targets()[i].name == kRegisteredTargets[i]);
  bool hasCse = false;
  for (const RegistryEntry &p : compiler.passes())
    hasCse |= p.name == "cse";
  CHECK(hasCse);
}
