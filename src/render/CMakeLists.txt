# src/render: OpenGL 4.5 core only (through libepoxy), no Qt. Never creates a context.
add_subdirectory(${CMAKE_SOURCE_DIR}/shaders ${CMAKE_BINARY_DIR}/shaders)
file(GLOB VES_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ves_render STATIC ${VES_RENDER_SOURCES})
target_link_libraries(ves_render PUBLIC ves_core PkgConfig::EPOXY PRIVATE ves_warnings ves_shader_data)
