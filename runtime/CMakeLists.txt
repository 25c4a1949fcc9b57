set(AETHER_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
aether_add_library(aether_rt
    SOURCES
        raycast/embree_raycaster.cpp
        support/library_versions.cpp
    DEPENDS
        embree
        OpenImageIO::OpenImageIO
        TBB::tbb
        pugixml::pugixml
        ZLIB::ZLIB)

aether_add_unit_tests(aether_rt_tests
    SOURCES
        raycast/embree_raycaster_test.cpp
        support/library_versions_test.cpp
    DEPENDS aether_rt)
