set(AETHER_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
aether_add_library(aether_rt
    SOURCES
        bsdf/bsdf.cpp
        bsdf/microfacet.cpp
        bsdf/rough_plastic.cpp
        emitter/emitter.cpp
        emitter/envmap.cpp
        film/film.cpp
        film/image_io.cpp
        math/transform.cpp
        raycast/embree_raycaster.cpp
        raycast/scene_raycaster.cpp
        render/render_loop.cpp
        scene/bsdf_loader.cpp
        scene/named_materials.cpp
        scene/node_reader.cpp
        scene/scene_error.cpp
        scene/scene_loader.cpp
        scene/scene_node.cpp
        scene/spectrum.cpp
        scene/xml_parser.cpp
        scene/xml_values.cpp
        sensor/perspective.cpp
        shapes/obj_reader.cpp
        shapes/ply_reader.cpp
        shapes/primitives.cpp
        shapes/serialized_reader.cpp
        shapes/shape_mesh.cpp
        shapes/triangle_mesh.cpp
        support/library_versions.cpp
    DEPENDS
        embree
        OpenImageIO::OpenImageIO
        TBB::tbb
        pugixml::pugixml
        ZLIB::ZLIB)

aether_add_unit_tests(aether_rt_tests
    SOURCES
        bsdf/bsdf_test.cpp
        emitter/emitter_test.cpp
        estimator/estimator_test.cpp
        film/film_test.cpp
        math/frame_test.cpp
        math/transform_test.cpp
        math/vector_test.cpp
        raycast/embree_raycaster_test.cpp
        path/path_storage_test.cpp
        raycast/scene_raycaster_test.cpp
        render/render_loop_test.cpp
        sampler/pcg32_test.cpp
        sampler/sampler_test.cpp
        scene/scene_errors_test.cpp
        scene/scene_loader_test.cpp
        scene/spectrum_test.cpp
        scene/xml_values_test.cpp
        sensor/perspective_test.cpp
        shapes/shapes_test.cpp
        support/allocation_count_test.cpp
        support/library_versions_test.cpp
    DEPENDS aether_rt)

# Tests find their input files (tests/data/) through this definition, never an absolute path.
if(TARGET aether_rt_tests)
    target_compile_definitions(aether_rt_tests PRIVATE
        AETHER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
        AETHER_EXAMPLE_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")
endif()
