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
  MainWindowLanguage.cpp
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
  Translations.cpp
  ViewArea.cpp)
target_include_directories(ves_app PUBLIC ${CMAKE_SOURCE_DIR}/src)
# The interface's translations (resources/translations, kept up to date from the sources by
# scripts/update-translations.sh), compiled by lrelease and embedded under :/i18n (app/Translations).
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
set(VES_TS_FILES ${CMAKE_SOURCE_DIR}/resources/translations/vesalius_sv.ts
                 ${CMAKE_SOURCE_DIR}/resources/translations/vesalius_de.ts)
qt6_add_lrelease(ves_app TS_FILES ${VES_TS_FILES} QM_FILES_OUTPUT_VARIABLE ves_qm_files)
qt6_add_resources(ves_app ves_app_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR} FILES ${ves_qm_files})
target_link_libraries(ves_app PUBLIC ves_render ves_io ves_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent PRIVATE ves_warnings)

add_executable(vesalius AppMain.cpp)
target_link_libraries(vesalius PRIVATE ves_app ves_warnings)
