# Each subfolder is one component library; aether_compiler is all of them together.
set(AETHER_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(language)
add_subdirectory(frontend)
add_subdirectory(sema)
add_subdirectory(symbolic)
add_subdirectory(lower)
add_subdirectory(codegen/cpp)
add_subdirectory(codegen/llvm)
add_subdirectory(codegen/integrator)

add_library(aether_compiler INTERFACE)
target_link_libraries(aether_compiler INTERFACE aether_language aether_frontend aether_sema aether_symbolic aether_lower aether_codegen_cpp aether_codegen_llvm aether_codegen_integrator)

add_subdirectory(driver)
