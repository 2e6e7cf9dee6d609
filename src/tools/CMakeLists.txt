# src/tools: headless tools on an EGL context.
add_library(ves_headless STATIC EglContext.cpp OffscreenTarget.cpp)
target_link_libraries(ves_headless PUBLIC ves_render PkgConfig::EPOXY PRIVATE ves_warnings PkgConfig::PNG)

add_executable(vesalius-render RenderMain.cpp CutOptions.cpp LessonPinOptions.cpp RenderOutputs.cpp RenderUsage.cpp)
target_link_libraries(vesalius-render PRIVATE ves_headless ves_io ves_warnings)

add_executable(vesalius-bench BenchMain.cpp BenchTiming.cpp CutBench.cpp LoadBench.cpp SliceBench.cpp)
# --interaction drives the real window (src/app), the rest is headless.
target_link_libraries(vesalius-bench PRIVATE ves_headless ves_app ves_io ves_warnings)

# Loads a data set in a separate process for the application (a crashing reader cannot take the
# window down); core and IO only, no GL.
add_executable(vesalius-probe ProbeMain.cpp)
target_link_libraries(vesalius-probe PRIVATE ves_io ves_warnings)
