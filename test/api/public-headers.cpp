// Every installed header of the public API, compiled with nothing but
// include/brdfc/ on the include path (test/api/CMakeLists.txt copies it
// alone): the API must not reach into the compiler's own headers.
#include <brdfc/Compiler.h>
#include <brdfc/Diagnostics.h>
#include <brdfc/Module.h>
#include <brdfc/Reflection.h>

int main() {
  brdfc::EmitOptions options;
  options.emit = brdfc::EmitKind::Function;
  brdfc::Pipeline pipeline;
  pipeline.level = 2;
  pipeline.passOptions.fresnel = brdfc::FresnelExpansion::Exact;
  brdfc::Diagnostic d;
  d.range = {{1, 2}, {1, 3}};
  brdfc::ParameterReflection p;
  p.kind = brdfc::ParamKind::Color;
  return options.emit == brdfc::EmitKind::Function && d.line() == 1 && p.kind == brdfc::ParamKind::Color ? 0 : 1;
}
