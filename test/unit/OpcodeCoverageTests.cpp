// Every opcode of Opcodes.def, one at a time, through everything that must
// know it: the .bir parser and verifier, the interpreter, constant folding,
// the range analysis and every registered target (GLSL and HLSL shaders
// through glslang). A row added to Opcodes.def that one of them forgets
// fails here, by name, even where no switch warns (a `default:` hides it).
// And the exercise-every-operation input uses every opcode the language
// can call, so the target tests that run it see each one.
#include "ShaderValidation.h"
#include "TestHelpers.h"
#include "brdf/InstructionMap.h"
#include "brdf/Diagnostic.h"
#include "brdf/IRParser.h"
#include "brdf/IRPrinter.h"
#include "brdf/IRVerifier.h"
#include "brdf/Interpreter.h"
#include "brdf/PassManager.h"
#include "brdf/RangeAnalysis.h"
#include "brdf/Target.h"
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <sstream>

using namespace brdf;

namespace {

// One instruction of `op` on operands of the right types: floats from the
// directions and a parameter (inside every function's domain at the
// directions below: dot products in (0, 1)), vec3s from I and O (and a
// colour parameter for extract), and its
// value as the BRDF. With `constants`, the operands are constants instead,
// so that constant folding and the range analysis see a point.
std::string oneOperation(Opcode op, bool constants) {
  const std::string name(opcodeName(op));
  std::ostringstream b;
  b << "brdf \"op-" << name << "\" {\n  param @k: float = 0.375 in [0, 1]\n  param @c: color = (0.25, 0.5, 0.75)\n";
  if (constants)
    b << "  %x = const float 0.25\n  %y = const float 0.5\n  %z = const float 0.375\n"
         "  %u = const vec3 (0.25, 0.5, 0.75)\n  %v = const vec3 (0.5, -0.25, 0.625)\n"
         "  %w = const vec3 (0.25, 0.5, 0.75)\n";
  else
    b << "  %N = input vec3 N\n  %I = input vec3 I\n  %O = input vec3 O\n"
         "  %x = dot float %N, %I\n  %y = dot float %N, %O\n  %z = param float @k\n  %u = add vec3 %I, %O\n"
         "  %v = sub vec3 %O, %I\n  %w = param vec3 @c\n";
  std::string result = "%r", type = "float", line;
  switch (opcodeKind(op)) {
  case OpcodeKind::Leaf:
    return ""; // every function above has one of each
  case OpcodeKind::Elementwise:
  case OpcodeKind::Logic: {
    const char *operands[] = {"%x", "%y", "%z"};
    line = "%r = " + name + " float ";
    for (unsigned k = 0; k < opcodeOperandCount(op); ++k)
      line += std::string(k ? ", " : "") + operands[k];
    if (hasIndexImmediate(op))
      line += ", 3"; // an approximation's degree
    break;
  }
  case OpcodeKind::Special:
    if (op == Opcode::Select)
      line = "%c = gt float %x, %y\n  %r = select float %c, %x, %z";
    else if (op == Opcode::Splat)
      line = "%r = splat vec3 %x", type = "vec3";
    else if (op == Opcode::Extract)
      line = "%r = extract float %w, 1"; // a colour's: a direction's component needs the frame
    else if (op == Opcode::MakeVec3)
      line = "%r = vec3 vec3 %x, %y, %z", type = "vec3";
    else if (op == Opcode::Dot)
      line = "%r = dot float %u, %v";
    else if (op == Opcode::Cross)
      line = "%r = cross vec3 %u, %v", type = "vec3";
    else if (op == Opcode::Length)
      line = "%r = length float %u";
    else if (op == Opcode::Normalize)
      line = "%r = normalize vec3 %u", type = "vec3";
    else if (op == Opcode::Reflect)
      line = "%r = reflect vec3 %u, %v", type = "vec3";
    else if (op == Opcode::Fresnel)
      line = "%r = fresnel float %z, %x";
    else if (op == Opcode::Hemisphere)
      line = "%r = hemisphere float %z, %x, %y";
    else
      FAIL("a Special opcode this test does not know how to build: " << name << " (add it here)");
    break;
  }
  b << "  " << line << "\n";
  if (type == "float")
    b << "  %s = splat vec3 %r\n", result = "%s";
  b << "  ret " << result << "\n}\n";
  return b.str();
}

std::unique_ptr<Function> parsed(const std::string &text) {
  SourceBuffer buffer("op.bir", text);
  DiagnosticEngine diags(&buffer);
  std::unique_ptr<Function> f = parseIR(buffer, diags);
  INFO(text << diags.str());
  REQUIRE(f);
  REQUIRE(!diags.hasErrors());
  REQUIRE(verifyFunction(*f).empty());
  return f;
}

const Instruction *instructionOf(const Function &f, Opcode op) {
  for (const auto &inst : f.body)
    if (inst->op == op)
      return inst;
  return nullptr;
}

} // namespace

TEST_CASE("opcodes: each one through the interpreter, constfold, the range analysis and every target",
          "[ir][opcodes][targets]") {
  const Vec3d wi = {0.3, 0.2, std::sqrt(1 - 0.13)}, wo = {-0.4, 0.1, std::sqrt(1 - 0.17)};
  unsigned covered = 0;
  for (unsigned i = 0; i < kOpcodeCount; ++i) {
    Opcode op = Opcode(i);
    if (opcodeKind(op) == OpcodeKind::Leaf)
      continue;
    INFO("opcode " << opcodeName(op));
    std::unique_ptr<Function> f = parsed(oneOperation(op, false));
    std::unique_ptr<Function> c = parsed(oneOperation(op, true));
    // The interpreter gives it a value.
    Vec3d value = Interpreter<double>(*f).evaluate(wi, wo, defaultParamValues(*f));
    CHECK(std::isfinite(value[0]));
    Vec3d point = Interpreter<double>(*c).evaluate(wi, wo, defaultParamValues(*c));
    REQUIRE(std::isfinite(point[0]));
    // The range analysis holds the value it takes at constant operands.
    InstructionMap<ValueRange> ranges = computeRanges(*c);
    const Instruction *inst = instructionOf(*c, op);
    REQUIRE(inst);
    Vec3d at = Interpreter<double>(*c).evaluate(wi, wo, defaultParamValues(*c));
    if (inst->type == Type::Float || op == Opcode::Splat) {
      INFO("range [" << ranges[inst].value.lo << ", " << ranges[inst].value.hi << "], value " << at[0]);
      CHECK(ranges[inst].value.contains(at[0]));
      CHECK(ranges[inst].value.lo <= ranges[inst].value.hi);
    }
    // Constant folding folds it, to the interpreter's value.
    PassManager fold;
    REQUIRE(fold.addPipeline("constfold,dce").ok());
    REQUIRE(fold.run(*c).empty());
    INFO(printFunction(*c));
    CHECK(instructionOf(*c, op) == nullptr);
    Vec3d folded = Interpreter<double>(*c).evaluate(wi, wo, defaultParamValues(*c));
    for (int k = 0; k < 3; ++k)
      CHECK(folded[size_t(k)] == Approx(point[size_t(k)]).epsilon(1e-12));
    // Every target writes it, in every kind it supports; glslang takes the
    // GLSL and HLSL shaders.
    for (const TargetInfo &info : registeredTargets()) {
      auto target = info.create();
      for (EmitKind kind : {EmitKind::Shader, EmitKind::Function}) {
        if (!target->supports(kind))
          continue;
        TargetOptions options;
        options.emit = kind;
        Expected<std::string> text = target->emit(*f, options);
        INFO("--target=" << info.name << (text ? "" : ": " + text.error()));
        REQUIRE(text);
        if (kind == EmitKind::Shader && (info.name == "glsl" || info.name == "hlsl")) {
          test::ValidationResult r = test::validateShader(
              *text, info.name == "glsl" ? test::ShaderLanguage::GLSL : test::ShaderLanguage::HLSL,
              test::ShaderKind::Fragment);
          INFO(*text << r.log);
          CHECK(r.ok);
        }
      }
    }
    ++covered;
  }
  CHECK(covered + 3 == kOpcodeCount); // all but the three leaves
}

TEST_CASE("opcodes: the exercise-every-operation input uses every opcode the language can call", "[ir][opcodes]") {
  test::Compiled c =
      test::compile(test::readFile(BRDF_SOURCE_DIR "/test/Targets/GLSL/Inputs/every-operation.brdf"), "every-operation.brdf");
  REQUIRE(c.function);
  std::set<Opcode> used;
  for (const auto &inst : c.function->body)
    used.insert(inst->op);
  for (unsigned i = 0; i < kOpcodeCount; ++i) {
    Opcode op = Opcode(i);
    // The approximations come from the approx pass, never from a source;
    // hemisphere from @hemisphere, which would zero the file's values below
    // the horizon (test/Transforms/guard/hemisphere.brdf has it).
    if (op == Opcode::ApproxExp2 || op == Opcode::ApproxLog2 || op == Opcode::Hemisphere)
      continue;
    INFO("every-operation.brdf at -O0 has no " << opcodeName(op) << ": add a use of it");
    CHECK(used.count(op) == 1);
  }
}
