# lit configuration for the BRDF compiler's tests. ctest runs each folder
# with --param build_dir=BUILD; by hand, with lit.py from LLVM:
#   lit.py -sv --param build_dir=build test
# Where FileCheck lives and which optional components were built come from
# BUILD/test/lit.site.cfg.py, which CMake writes.
import os
import lit.formats

config.name = 'brdf'
config.test_format = lit.formats.ShTest(execute_external=True)
config.suffixes = ['.brdf', '.bir', '.test']
config.excludes = ['Inputs', 'golden', 'support', 'unit', 'cpp', 'CMakeLists.txt', 'lit.cfg.py']
config.test_source_root = os.path.dirname(os.path.abspath(__file__))

build_dir = lit_config.params.get('build_dir')
if not build_dir:
    lit_config.fatal('run lit with --param build_dir=PATH_TO_BUILD')
build_dir = os.path.abspath(build_dir)
site_config = os.path.join(build_dir, 'test', 'lit.site.cfg.py')
if not os.path.exists(site_config):
    lit_config.fatal(f'{site_config} is missing: configure the build with CMake first')
exec(open(site_config).read())
llvm_tools_dir = lit_config.params.get('llvm_tools_dir', config.brdf_llvm_tools_dir)
for feature in config.brdf_features:
    config.available_features.add(feature)
config.test_exec_root = os.path.join(build_dir, 'test')

source_root = os.path.dirname(config.test_source_root)
config.environment['PATH'] = os.pathsep.join(
    [os.path.join(build_dir, 'bin'), os.path.join(build_dir, 'test'), llvm_tools_dir,
     config.environment.get('PATH', os.environ.get('PATH', ''))])
# The C++ target's headers include <brdfc/runtime/cpp.h>: on the compilers'
# include path here as it is for a user with brdfc installed in /usr (the
# build tree has it in include/). A test of --runtime=inline unsets it.
config.environment['CPLUS_INCLUDE_PATH'] = os.pathsep.join(
    [os.path.join(build_dir, 'include')] +
    ([os.environ['CPLUS_INCLUDE_PATH']] if os.environ.get('CPLUS_INCLUDE_PATH') else []))
config.substitutions.append(('%examples', os.path.join(source_root, 'examples')))
config.substitutions.append(('%python', 'python3'))
config.substitutions.append(('%build_dir', build_dir))
