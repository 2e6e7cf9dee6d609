# GUI tests: QTest driving the real window; run under xvfb-run (xcb platform, GL on llvmpipe).
set(CMAKE_AUTOMOC ON)
add_executable(ves_gui_tests MainWindowTest.cpp)
target_link_libraries(ves_gui_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.main_window COMMAND ves_gui_tests -platform xcb)
set_tests_properties(gui.main_window PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")
# The same tests at a device pixel ratio of 2: picking and labels in device pixels.
add_test(NAME gui.main_window_hidpi COMMAND ves_gui_tests -platform xcb)
set_tests_properties(gui.main_window_hidpi PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_SCALE_FACTOR=2")

# The application's workflows: tree actions, lens, views, opening, sessions, export, language.
add_executable(ves_gui_workflow_tests AppWorkflowTest.cpp)
target_link_libraries(ves_gui_workflow_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.app_workflow COMMAND ves_gui_workflow_tests -platform xcb)
set_tests_properties(gui.app_workflow PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")
