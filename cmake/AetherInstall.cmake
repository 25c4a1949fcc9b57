# `cmake --install`: aethc and its renderer, the standard library, the headers generated code
# compiles against, and the package configuration, so that another project can
#   find_package(Aether REQUIRED)
#   aeth_add_library(my_strategies SOURCES my.aeth)
# Layout: bin/aethc, share/aether/stdlib/ (where an installed aethc looks for it),
# lib/aether/aether_render.so (loaded by `aethc render`), include/aether/ (every runtime header:
# the integrators `aethc render` compiles may include any of them), lib/cmake/Aether/.
# compiler/driver/CMakeLists.txt tells aethc the same relative paths.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS aethc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS aether_render LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/aether)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/stdlib
    DESTINATION ${CMAKE_INSTALL_DATADIR}/aether
    FILES_MATCHING PATTERN "*.aeth" PATTERN "*.md")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aether
    FILES_MATCHING PATTERN "*.h")

set(AETHER_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Aether)
set(AETHER_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/aether)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/AetherConfig.cmake.in
    ${PROJECT_BINARY_DIR}/AetherConfig.cmake
    INSTALL_DESTINATION ${AETHER_INSTALL_CMAKEDIR}
    PATH_VARS CMAKE_INSTALL_BINDIR AETHER_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/AetherConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES
        ${PROJECT_BINARY_DIR}/AetherConfig.cmake
        ${PROJECT_BINARY_DIR}/AetherConfigVersion.cmake
        ${PROJECT_SOURCE_DIR}/cmake/AetherCompile.cmake
    DESTINATION ${AETHER_INSTALL_CMAKEDIR})
