# GLSL sources, embedded into the renderer at build time (see cmake/Embed.cmake).
ves_embed_files(ves_shader_data shaderResource ${CMAKE_CURRENT_SOURCE_DIR}
  labels/shape.vert labels/shape.frag labels/text.vert labels/text.frag outline/selection.frag
  proxy.vert proxy.frag fullscreen.vert raycast.frag raycast.comp lib/raymarch.glsl lib/shading.glsl lib/compositing.glsl lib/units.glsl
  tests/composition_harness.comp tests/shading_harness.comp)
