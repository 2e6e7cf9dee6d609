# src/core: data model, IO, anatomy, scene state, phantom, composition math, label text and
# layout. No GL, no Qt.
ves_embed_files(ves_anatomy_data anatomyResource ${CMAKE_SOURCE_DIR}/anatomy
  phantom.xml totalsegmentator_classes.tsv)

file(GLOB VES_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ves_core STATIC ${VES_CORE_SOURCES})
target_include_directories(ves_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(ves_core
  PUBLIC glm::glm
  PRIVATE ves_warnings ves_anatomy_data pugixml::pugixml nlohmann_json::nlohmann_json ZLIB::ZLIB
          VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::IOXML
          gdcmMSFF gdcmDSED gdcmCommon Freetype::Freetype PkgConfig::FONTCONFIG)
