# The hostile-input catalogue: one library that writes every case, used by the unit
# test (core loaders), the CLI check (vesalius-render) and the GUI workflow test (the window).
add_library(ves_hostile STATIC HostileCatalogue.cpp HostileFiles.cpp)
target_include_directories(ves_hostile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ves_hostile PUBLIC ves_io PRIVATE ves_warnings ZLIB::ZLIB gdcmMSFF gdcmDSED gdcmCommon)

# Runs vesalius-render on every case: rejected ones must exit non-zero with the message on
# stderr, warned ones render and print the warning (the case cli.hostile_catalogue, tests/cli).
add_executable(ves_hostile_cli_check HostileCliCheck.cpp)
target_link_libraries(ves_hostile_cli_check PRIVATE ves_hostile ves_warnings)
