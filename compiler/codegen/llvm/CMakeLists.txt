# The only component that includes LLVM headers (they are slow to compile; keep them here).
# LLVM's own compile flags (-fno-exceptions among them) are deliberately not used: only its
# include directories and definitions, so that exceptions elsewhere in aethc keep working.
# The static component archives, not libLLVM.so: loading and relocating the shared library
# took a tenth of the time aethc takes to compile the standard library. They are named as
# files because the imported targets' link interfaces ask for libraries aethc never calls
# (z3, and zstd, whose Debian package installs no CMake config).
aether_add_library(aether_codegen_llvm
    SOURCES host_info.cpp
    DEPENDS ${LLVM_LIBRARY_DIR}/libLLVMTargetParser.a ${LLVM_LIBRARY_DIR}/libLLVMSupport.a
            ${LLVM_LIBRARY_DIR}/libLLVMDemangle.a
    NO_PRECOMPILED_HEADERS) # LLVM's definitions (__STDC_CONSTANT_MACROS, ...)
target_include_directories(aether_codegen_llvm SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
separate_arguments(aether_llvm_definitions NATIVE_COMMAND "${LLVM_DEFINITIONS}")
target_compile_definitions(aether_codegen_llvm PRIVATE ${aether_llvm_definitions})

aether_add_unit_tests(aether_codegen_llvm_tests SOURCES host_info_test.cpp DEPENDS aether_codegen_llvm)
