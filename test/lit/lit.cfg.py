# lit configuration for Fastpow's IR and end-to-end tests.
import os

import lit.formats

config.name = "Fastpow"
config.test_format = lit.formats.ShTest(not config.use_lit_shell_false)
config.suffixes = [".ll", ".c", ".cpp", ".cu", ".cl", ".f90"]
config.excludes = ["Inputs"]
config.test_source_root = os.path.dirname(__file__)
config.test_exec_root = config.fastpow_lit_obj_root

config.environment["PATH"] = os.pathsep.join(
    [config.llvm_tools_dir, config.environment.get("PATH", "")])
for assignment in config.tool_env:
    key, value = assignment.split("=", 1)
    config.environment[key] = value

config.substitutions.append(
    ("%fastpow-opt", f"opt -load-pass-plugin={config.plugin}"))
config.substitutions.append(
    ("%clang-fastpow", f"clang {config.clang_plugin_flags}"))
config.substitutions.append(("%plugin", config.plugin))
if config.flang and not config.flang.endswith("NOTFOUND"):
    config.available_features.add("flang")
    config.substitutions.append(
        ("%flang-fastpow", f"{config.flang} -fpass-plugin={config.plugin}"))
# lli as on every CPU (CMakeLists.txt: FASTPOW_LLI_FLAGS).
config.substitutions.append(("%lli", config.lli))
config.substitutions.append(("%fastpow-include", config.fastpow_include))
config.available_features.add(f"llvm{config.llvm_major}")
import platform
if platform.machine() in ("x86_64", "AMD64"):
    config.available_features.add("x86_64")
# The targets this LLVM was built with (Debian's: all of them).
import subprocess
try:
    targets = subprocess.run([os.path.join(config.llvm_tools_dir, "llvm-config"), "--targets-built"],
                             capture_output=True, text=True).stdout.split()
except OSError:
    targets = []
for target in targets:
    config.available_features.add(target.lower() + "-registered-target")
# CUDA's own headers and libdevice, where the toolkit is installed (the
# CUDA tests also run without it, on declarations of their own).
if os.path.exists("/usr/local/cuda/nvvm/libdevice/libdevice.10.bc"):
    config.available_features.add("cuda-toolkit")
