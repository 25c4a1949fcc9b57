# The strategy catalogue and the tool that prints its densities for the sympy cross-check.
aether_add_library(aether_symbolic_catalog SOURCES strategies.cpp DEPENDS aether_symbolic)

add_executable(aether-symbolic-pdf pdf_tool.cpp)
target_link_libraries(aether-symbolic-pdf PRIVATE aether_symbolic_catalog aether_warnings)
