# The engine: physics, diagnostics, control, analysis. Plain C++20 + Eigen, no JUCE, no I/O libraries,
# so the plugin and the command line share exactly the same code.
file(GLOB_RECURSE ARCO_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(arco_engine STATIC ${ARCO_ENGINE_SOURCES})
target_include_directories(arco_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arco_engine PUBLIC Eigen3::Eigen)
target_compile_options(arco_engine PRIVATE -O3)
