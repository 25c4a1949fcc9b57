# aeth_add_library(<target> SOURCES a.aeth ... [PRECISION f32|f64] [NAMESPACE ns]
#                  [INCLUDE_DIRS dir ...])
#   Compiles each .aeth module with `aethc compile --emit cpp` at build time into
#   <binary dir>/<target>.aeth/<module>.h/.cpp and builds them into the static library
#   <target>, whose users include "<module>.h". aethc writes a dependency file listing every
#   module a source imports, so editing an imported .aeth file rebuilds its users (Ninja and
#   Makefile generators). Each module's namespace is aeth::<module> unless NAMESPACE is given.
#   Uses the targets `aethc` and `aether_kernel` of Aether's own build, or, in a project that
#   found the installed package (find_package(Aether)), Aether::aethc and Aether::kernel.
function(aeth_add_library target)
    if(TARGET aethc AND TARGET aether_kernel)
        set(compiler aethc)
        set(kernel aether_kernel)
    elseif(TARGET Aether::aethc AND TARGET Aether::kernel)
        set(compiler Aether::aethc)
        set(kernel Aether::kernel)
    else()
        message(FATAL_ERROR "aeth_add_library(${target}): no aethc; find_package(Aether) first")
    endif()
    cmake_parse_arguments(ARG "" "PRECISION;NAMESPACE" "SOURCES;INCLUDE_DIRS" ${ARGN})
    if(NOT ARG_SOURCES)
        message(FATAL_ERROR "aeth_add_library(${target}): no SOURCES")
    endif()
    if(NOT ARG_PRECISION)
        set(ARG_PRECISION f32)
    endif()
    set(options --precision ${ARG_PRECISION})
    if(ARG_NAMESPACE)
        list(APPEND options --namespace ${ARG_NAMESPACE})
    endif()
    foreach(dir IN LISTS ARG_INCLUDE_DIRS)
        get_filename_component(dir "${dir}" ABSOLUTE)
        list(APPEND options -I ${dir})
    endforeach()
    set(out "${CMAKE_CURRENT_BINARY_DIR}/${target}.aeth")
    set(generated)
    foreach(source IN LISTS ARG_SOURCES)
        get_filename_component(path "${source}" ABSOLUTE)
        get_filename_component(stem "${source}" NAME_WE)
        # A module that defines an integrator also gets its plugin source, which the depfile
        # names among the outputs; the module is read again when it changes.
        set(outputs "${out}/${stem}.h" "${out}/${stem}.cpp")
        file(STRINGS "${path}" integrators REGEX "^[ \t]*integrator[ \t]")
        if(integrators)
            list(APPEND outputs "${out}/${stem}.integrator.cpp")
        endif()
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${path}")
        add_custom_command(
            OUTPUT ${outputs}
            COMMAND ${compiler} compile "${path}" -o "${out}" ${options}
                    --depfile "${out}/${stem}.d"
            DEPENDS "${path}" ${compiler}
            DEPFILE "${out}/${stem}.d"
            COMMENT "aethc compile ${source}"
            VERBATIM)
        list(APPEND generated "${out}/${stem}.cpp")
    endforeach()
    add_library(${target} STATIC ${generated})
    target_include_directories(${target} PUBLIC "${out}")
    target_link_libraries(${target} PUBLIC ${kernel})
    target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()
