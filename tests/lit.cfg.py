# lit.cfg.py: the golden-test suite (lit + FileCheck from llvm-14-tools).
import os
import lit.formats

config.name = "fxscale"
config.test_format = lit.formats.ShTest(execute_external=False)
config.suffixes = [".cpp", ".c", ".fxir"]
config.test_source_root = os.path.dirname(__file__)
config.test_exec_root = os.path.join(config.fx_obj_root, "tests", "lit")
config.excludes = ["algorithm", "unit", "tools", "inputs", "runtime", "corpus", "emit_main.c", "CMakeLists.txt"]

config.substitutions.append(("%clangxx", config.fx_clangxx))
config.substitutions.append(("%fx_include", os.path.join(config.fx_src_root, "annotations")))
config.substitutions.append(("FileCheck", config.fx_filecheck))
config.substitutions.append(("split-file", config.fx_split_file))
config.substitutions.append(("%fxscale", config.fx_fxscale))
config.substitutions.append(("%exitcode", os.path.join(config.test_source_root, "tools", "exitcode.sh")))
config.substitutions.append(("%inputs", os.path.join(config.test_source_root, "inputs")))
config.substitutions.append(("%runtime", os.path.join(config.fx_src_root, "runtime")))
config.substitutions.append(("%render_dom", os.path.join(config.test_source_root, "tools", "render_dom.sh")))

# Temporary files of the tools under test (fxscale verify's build directory) stay inside the
# build tree.
_tmp = os.path.join(config.test_exec_root, "tmp")
os.makedirs(_tmp, exist_ok=True)
config.environment["TMPDIR"] = _tmp
