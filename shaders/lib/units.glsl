// Texture and image units of the ray-cast program, named once: lib/raymarch.glsl and raycast.comp
// bind their samplers and images to them, and src/render/RayCastProgram.cpp binds the textures to
// them (it includes this file as a C++ header) and checks, when it links a variant, that each
// sampler and image of the GLSL has the unit it expects. Only #define lines, valid in
// GLSL and in C++. gl::StateGuard restores texture units 0..kGuardedTextureUnits-1
// (src/render/GlObjects.hpp).
#define VES_UNIT_ENTRY 0            // texture-space ray entry points
#define VES_UNIT_EXIT 1             // texture-space ray exit points
#define VES_UNIT_INTENSITY 2        // the CT and its central differences
#define VES_UNIT_TF 3               // the TF rows (array texture)
#define VES_UNIT_LABELS 4           // dense segment index per voxel
#define VES_UNIT_SEGMENT_IMPORTANCE 5 // importance per segment (buffer texture)
#define VES_UNIT_OCCUPANCY 6        // per block: its empty-space reach (0: may hold visible samples)
#define VES_UNIT_BLOCK_IMPORTANCE 7 // per block: bound on a visible sample's measure
#define VES_UNIT_LABEL_SHARE 8      // smooth boundaries: label, share and interior flag per voxel
#define VES_UNIT_TF_SEGMENTS 9      // per segment: its TF row and uniform colour (buffer texture)
#define VES_UNIT_COUNT 10

// Image units of the compute path (raycast.comp); RayCastBindings unbinds them after the frame.
#define VES_IMAGE_COLOR 0 // the colour written per pixel (RGBA8)
#define VES_IMAGE_ID 1    // ID_OUTPUT: segment and depth per pixel (RG32UI)
