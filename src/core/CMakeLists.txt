# src/core: no GL, no Qt GUI. Three libraries, so that the heavy third-party links are visible:
#   ves_core  the scene model, ray-casting math and its CPU twin, label layout, slices, phantom, quiz, utils
#   ves_io    volume, DICOM, anatomy-table, session and lesson files (VTK, GDCM, zlib, nlohmann_json)
#   ves_text  glyphs and label text (FreeType, fontconfig)
# ves_io depends on ves_core; ves_core and ves_text depend on nothing of ours.
# core/Version.hpp: the project version, generated from project() so it is written in one place.
configure_file(Version.hpp.in ${CMAKE_BINARY_DIR}/generated/core/Version.hpp @ONLY)

ves_embed_files(ves_anatomy_data anatomyResource ${CMAKE_SOURCE_DIR}/anatomy
  phantom.xml totalsegmentator_classes.tsv totalsegmentator_text.tsv
  lessons/upper-abdomen.json lessons/digestive-tract.json lessons/urinary-system.json lessons/great-vessels.json
  lessons/chest.json)
# The samples' attribution texts: shown by the About box, installed beside the sample data.
ves_embed_files(ves_sample_notes sampleNoteResource ${CMAKE_SOURCE_DIR}/packaging/samples
  abdomen-ct/ATTRIBUTION)

add_library(ves_core STATIC
  SettingRanges.cpp
  model/Anatomy.cpp
  model/AnatomyExport.cpp
  model/Camera.cpp
  model/CtWindow.cpp
  model/Cuts.cpp
  model/Peeling.cpp
  model/Pins.cpp
  model/RenderSettingsSchema.cpp
  model/RenderSettingsText.cpp
  model/Scene.cpp
  model/SegmentFraming.cpp
  model/TransferFunction.cpp
  model/VisibilityHistory.cpp
  model/Volume.cpp
  raycast/CutClipping.cpp
  raycast/GradientField.cpp
  raycast/ImageMetrics.cpp
  raycast/LabelSmoothing.cpp
  raycast/OccupancyGrid.cpp
  raycast/ReferenceRenderer.cpp
  raycast/ShaderVariant.cpp
  raycast/TfTable.cpp
  labels/ConvexHull.cpp
  labels/DistanceTransform.cpp
  labels/IdImage.cpp
  labels/IdMapReduction.cpp
  labels/IntervalSpreading.cpp
  labels/LabelCoherence.cpp
  labels/LabelLayout.cpp
  labels/LabelLayoutCheck.cpp
  labels/LabelPlacer.cpp
  labels/LayoutGeometry.cpp
  labels/LeaderRouting.cpp
  labels/PinLabels.cpp
  labels/SegmentAnchors.cpp
  phantom/Phantom.cpp
  phantom/PhantomGeometry.cpp
  phantom/PhantomModel.cpp
  phantom/PhantomSkeleton.cpp
  phantom/PhantomSoftTissue.cpp
  quiz/QuestionSet.cpp
  quiz/Quiz.cpp
  quiz/QuizProgress.cpp
  slice/SliceGeometry.cpp
  slice/SliceImage.cpp
  slice/SliceSections.cpp
  slice/SliceViewState.cpp
  util/HugePageMalloc.cpp
  util/ParallelFor.cpp
  util/Strings.cpp
  util/TextFile.cpp)
target_include_directories(ves_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ves_core
  PUBLIC glm::glm
  PRIVATE ves_warnings ves_anatomy_data pugixml::pugixml nlohmann_json::nlohmann_json)

add_library(ves_io STATIC
  io/AtomicFile.cpp
  io/Dataset.cpp
  io/DatasetCompanions.cpp
  io/DatasetProbe.cpp
  io/DicomFileCheck.cpp
  io/DicomSeries.cpp
  io/HeaderValidation.cpp
  io/IoLibraries.cpp
  io/MetaImageHeader.cpp
  lesson/Lesson.cpp
  lesson/LessonPlayback.cpp
  io/NiftiHeader.cpp
  io/NrrdHeader.cpp
  io/SessionCuts.cpp
  io/Samples.cpp
  io/SessionFile.cpp
  io/SlicerSegmentation.cpp
  io/TotalSegmentator.cpp
  io/TotalSegmentatorText.cpp
  io/VolumeIO.cpp
  io/VoxelDecoding.cpp
  io/VtiHeader.cpp
  io/VtkReading.cpp)
target_link_libraries(ves_io
  PUBLIC ves_core
  PRIVATE ves_warnings ves_anatomy_data ves_sample_notes pugixml::pugixml nlohmann_json::nlohmann_json ZLIB::ZLIB
          VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::IOXML
          gdcmMSFF gdcmDSED gdcmCommon)

add_library(ves_text STATIC
  text/FontLocator.cpp
  text/FreeTypeError.cpp
  text/GlyphAtlas.cpp
  text/TextLibraries.cpp
  text/TextImage.cpp
  text/Utf8.cpp)
target_include_directories(ves_text PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(ves_text PRIVATE ves_warnings Freetype::Freetype PkgConfig::FONTCONFIG)
