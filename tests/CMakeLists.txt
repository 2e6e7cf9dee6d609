find_package(GTest REQUIRED)
include(GoogleTest)

# The folder holding the real CT data sets (totalseg-abdomen/...); the presets set it, tests that
# need it skip with a message when it is empty or absent.
set(VES_TEST_DATA_DIR "" CACHE PATH "Real CT data for tests (skipped when absent)")
set(VES_PYDICOM_TEST_FILES "/usr/lib/python3/dist-packages/pydicom/data/test_files" CACHE PATH "pydicom's DICOM test files (python3-pydicom; the corpus tests skip when absent)")
set(VES_NIBABEL_TEST_FILES "/usr/lib/python3/dist-packages/nibabel/tests/data" CACHE PATH "nibabel's NIfTI test files (python3-nibabel; the corpus tests skip when absent)")

# The fuzz build holds only the core and the fuzz targets (the sanitize preset runs the unit tests
# under ASan + UBSan).
if(VES_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(hostile)
if(VES_SANITIZE)
  add_subdirectory(sanitize)
endif()

# Unit tests: no GL, no display. unit/ mirrors the folders of src/core.
add_executable(ves_unit_tests
  unit/SettingRangesTest.cpp
  unit/io/AtomicWriteFaultTest.cpp
  unit/io/DatasetCompanionsTest.cpp
  unit/io/DatasetProbeTest.cpp
  unit/io/DatasetTest.cpp
  unit/io/DicomCorpusTest.cpp
  unit/io/DicomTest.cpp
  unit/io/HostileCatalogueTest.cpp
  unit/io/NiftiCorpusTest.cpp
  unit/io/SessionCutsTest.cpp
  unit/io/SamplesTest.cpp
  unit/io/SessionMatchingTest.cpp
  unit/io/SessionTest.cpp
  unit/io/SlicerSegmentationTest.cpp
  unit/io/TotalSegmentatorTest.cpp
  unit/io/TotalSegmentatorTextTest.cpp
  unit/io/UnusualVolumeFilesTest.cpp
  unit/io/VolumeIOTest.cpp
  unit/labels/ConvexHullTest.cpp
  unit/labels/DistanceTransformTest.cpp
  unit/labels/IntervalSpreadingTest.cpp
  unit/labels/LabelCoherenceTest.cpp
  unit/labels/LabelLayoutCheckTest.cpp
  unit/labels/LabelLayoutTest.cpp
  unit/labels/LayoutGeometryTest.cpp
  unit/labels/PinLabelsTest.cpp
  unit/labels/SegmentAnchorsTest.cpp
  unit/lesson/BuiltInLessonsTest.cpp
  unit/lesson/LessonPlaybackTest.cpp
  unit/lesson/LessonTest.cpp
  unit/model/AnatomyExportTest.cpp
  unit/model/AnatomyTest.cpp
  unit/model/CameraTest.cpp
  unit/model/CutsTest.cpp
  unit/model/LensDefaultsTest.cpp
  unit/model/PeelingTest.cpp
  unit/model/PinsTest.cpp
  unit/model/RenderSettingsSchemaTest.cpp
  unit/model/SegmentFramingTest.cpp
  unit/model/TransferFunctionTest.cpp
  unit/model/VisibilityHistoryTest.cpp
  unit/model/VolumeTest.cpp
  unit/phantom/PhantomAnatomyTest.cpp
  unit/phantom/PhantomTest.cpp
  unit/quiz/QuestionSetTest.cpp
  unit/quiz/QuizProgressTest.cpp
  unit/quiz/QuizTest.cpp
  unit/raycast/BoxFilterTest.cpp
  unit/raycast/CompositionStabilityTest.cpp
  unit/raycast/CutCapsTest.cpp
  unit/raycast/ImageMetricsTest.cpp
  unit/raycast/GradientFieldTest.cpp
  unit/raycast/LabelSmoothingTest.cpp
  unit/raycast/OccupancyGridTest.cpp
  unit/raycast/ShaderVariantTest.cpp
  unit/raycast/TfTableTest.cpp
  unit/slice/SliceGeometryTest.cpp
  unit/slice/SliceImageTest.cpp
  unit/slice/SliceSectionsTest.cpp
  unit/slice/SliceViewStateTest.cpp
  unit/text/FontLocatorTest.cpp
  unit/text/GlyphAtlasTest.cpp
  unit/text/TextImageTest.cpp
  unit/text/Utf8Test.cpp
  unit/util/ParallelForTest.cpp
  unit/util/StringsTest.cpp)
target_include_directories(ves_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
target_link_libraries(ves_unit_tests PRIVATE ves_io ves_text ves_hostile ves_warnings GTest::gtest_main nlohmann_json::nlohmann_json ZLIB::ZLIB gdcmMSFF gdcmDSED gdcmCommon)
target_compile_definitions(ves_unit_tests PRIVATE VES_TEST_DATA_DIR="${VES_TEST_DATA_DIR}")
# Whether the build copied the abdominal CT sample into <build>/share (cmake/Samples.cmake).
# On its one test file only, so that the other files keep their flags (and their ccache entries).
set_source_files_properties(unit/io/SamplesTest.cpp PROPERTIES
                            COMPILE_DEFINITIONS VES_BUILD_HAS_SAMPLE=$<BOOL:${VES_HAVE_SAMPLE_DATA}>)
target_compile_definitions(ves_unit_tests PRIVATE VES_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}" VES_PYDICOM_TEST_FILES="${VES_PYDICOM_TEST_FILES}" VES_NIBABEL_TEST_FILES="${VES_NIBABEL_TEST_FILES}")
gtest_discover_tests(ves_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/CMakeLists.txt)
  add_subdirectory(gpu)
endif()
add_subdirectory(cli)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()

# The whole unit suite and a CLI render again under a comma-decimal locale: numbers in
# headers, descriptions and sessions must parse the same (install-deps.sh generates de_DE.UTF-8).
add_test(NAME unit.all_in_german_locale COMMAND ves_unit_tests)
set_tests_properties(unit.all_in_german_locale PROPERTIES LABELS unit ENVIRONMENT "LC_ALL=de_DE.UTF-8")

# The test files keep the layout of docs/ARCHITECTURE.md ("Tests"): the tier in the file name, one
# suite per file named after it, every file in its source list.
add_test(NAME unit.test_files_follow_the_layout
         COMMAND ${CMAKE_COMMAND} -DTESTS=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTestLayout.cmake)
set_tests_properties(unit.test_files_follow_the_layout PROPERTIES LABELS unit)
