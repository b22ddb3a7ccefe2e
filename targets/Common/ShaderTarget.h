// A target whose output is a shading language's text around the shared
// printer (GLSL, HLSL, WGSL, three.js, Godot). Its emission runs in one
// order, here, for all of them: the target's printer is configured, the
// parameters get their names in this target, the interface is described
// once (ShaderInterface.h), and the target prints from that description
// alone. A parameter's path thus goes through targets/Common once and then
// into the target's folder, never back (docs/design.md).
#pragma once
#include "CLikeEmitter.h"
#include "ParameterLayout.h"
#include "ShaderInterface.h"
#include "brdf/Target.h"
#include <optional>

namespace brdf {

template <class Emitter> class ShaderTarget : public Target {
public:
  // The table the printer spells with, so that what Target::emit expands
  // (and what the opcode tests check) is what the printer prints.
  const OperationTable &operations() const final { return Emitter().operationTable(); }

protected:
  // Reserves the names the target's own declarations take (a block's, a
  // struct's, the glue's), before the parameters are named.
  virtual void reserveNames(Emitter &emitter, const TargetOptions &options) const {
    (void)emitter, (void)options;
  }
  // The buffer the target keeps the parameters in, where it has one, for
  // their offsets.
  virtual std::optional<BufferLayout> parameterBuffer(const TargetOptions &options) const {
    (void)options;
    return std::nullopt;
  }
  // The output, from the description; `emitter` prints the function.
  virtual Expected<std::string> print(const Function &f, ShaderInterface &s, Emitter &emitter,
                                      const TargetOptions &options) const = 0;

private:
  Expected<std::string> generate(const Function &f, const TargetOptions &options) const final {
    Emitter emitter;
    emitter.configure(options);
    reserveNames(emitter, options);
    std::vector<std::string> names = emitter.assignParamNames(f);
    std::optional<ParameterBufferLayout> placement;
    if (std::optional<BufferLayout> layout = parameterBuffer(options))
      placement = layoutParameters(f, *layout);
    ShaderInterface s = ShaderInterface::describe(f, names, emitter.entryName(f), placement);
    return print(f, s, emitter, options);
  }
};

} // namespace brdf
