# src/render: OpenGL 4.5 core only (through libepoxy), no Qt. Never creates a context.
add_subdirectory(${CMAKE_SOURCE_DIR}/shaders ${CMAKE_BINARY_DIR}/shaders)
add_library(ves_render STATIC
  GlObjects.cpp
  LabelOverlay.cpp
  LabelRenderer.cpp
  RayCastProgram.cpp
  SelectionOutline.cpp
  ShaderProgram.cpp
  ShapeRenderer.cpp
  VolumeRenderer.cpp)
target_link_libraries(ves_render PUBLIC ves_core ves_text PkgConfig::EPOXY PRIVATE ves_warnings ves_shader_data)
