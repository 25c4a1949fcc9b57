# lit configuration of Aether's golden tests: one behaviour per file, checked with FileCheck.
import os
import sys

import lit.formats

config.name = "aether"
config.test_format = lit.formats.ShTest(execute_external=False)
config.suffixes = [".test", ".aeth"]
config.excludes = ["Inputs", "lit.cfg.py", "lit.site.cfg.py", "tools"]
config.test_source_root = os.path.dirname(__file__)
config.test_exec_root = config.aether_lit_exec_dir

# Only the tools under test and LLVM's FileCheck/not come first on PATH.
config.environment["PATH"] = os.pathsep.join(
    [config.aether_bin_dir, config.llvm_tools_dir, config.environment.get("PATH", "")])
for var in ("ASAN_OPTIONS", "LSAN_OPTIONS", "UBSAN_OPTIONS", "HOME", "TMPDIR"):
    if var in os.environ:
        config.environment[var] = os.environ[var]
# Diagnostics must not depend on the terminal the suite happens to run in.
config.environment["NO_COLOR"] = "1"
# Integrators that `aethc render` compiles are cached in the build tree, not the user's home.
config.environment["XDG_CACHE_HOME"] = os.path.join(config.test_exec_root, "cache")

tools = os.path.join(config.test_source_root, "tools")
config.substitutions.append(("%aethc", os.path.join(config.aether_bin_dir, "aethc")))
config.substitutions.append(("%{aether_source}", config.aether_source_dir))
config.substitutions.append(("%python", '"%s"' % sys.executable))
config.substitutions.append(
    ("%expect-exit", '"%s" "%s"' % (sys.executable, os.path.join(tools, "expect_exit.py"))))

if config.sanitized:
    config.available_features.add("asan")
