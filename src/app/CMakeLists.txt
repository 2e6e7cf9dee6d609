# src/app: the Qt 6 Widgets application.
set(CMAKE_AUTOMOC ON)
add_library(ves_app STATIC
  AboutDialog.cpp
  AnatomyTree.cpp
  ColorButton.cpp
  CutPanel.cpp
  DatasetLoader.cpp
  GuideTour.cpp
  LessonPanel.cpp
  InteractionBench.cpp
  MainWindow.cpp
  MainWindowAnatomy.cpp
  MainWindowHelp.cpp
  MainWindowHistory.cpp
  MainWindowLessons.cpp
  MainWindowMenus.cpp
  MainWindowSlices.cpp
  OpenDatasetDialog.cpp
  PinPanel.cpp
  QuizPanel.cpp
  RenderSettingsPanel.cpp
  SceneCanvas.cpp
  SceneCanvasFraming.cpp
  SceneCanvasInput.cpp
  SceneCanvasCutHandles.cpp
  SceneCanvasSlicePlanes.cpp
  SliceView.cpp
  SliceViewInput.cpp
  ViewArea.cpp)
target_include_directories(ves_app PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(ves_app PUBLIC ves_render ves_io ves_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent PRIVATE ves_warnings)

add_executable(vesalius AppMain.cpp)
target_link_libraries(vesalius PRIVATE ves_app ves_warnings)
