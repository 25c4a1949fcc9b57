#include "codegen/llvm/host_info.h"

#include <llvm/ADT/StringRef.h>
#include <llvm/Config/llvm-config.h>
#include <llvm/TargetParser/Host.h>

namespace aether::llvm_backend {

HostInfo QueryHost() {
    return HostInfo{LLVM_VERSION_STRING, llvm::sys::getDefaultTargetTriple(),
                    llvm::sys::getHostCPUName().str()};
}

} // namespace aether::llvm_backend
