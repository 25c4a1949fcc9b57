// What LLVM knows about the machine aethc runs on: the target that JIT-compiled code and the
// schedule tuner will assume. Declared without LLVM types so that callers stay LLVM-free.
#pragma once

#include <string>

namespace aether::llvm_backend {

struct HostInfo {
    std::string llvmVersion; // e.g. "19.1.7"
    std::string triple;      // e.g. "x86_64-pc-linux-gnu"
    std::string cpu;         // e.g. "skylake-avx512"
};

HostInfo QueryHost();

} // namespace aether::llvm_backend
