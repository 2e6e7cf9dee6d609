# The abdominal CT sample (core/io/Samples.hpp): TotalSegmentator's example CT with its label map
# and class list. The repository holds no copy: it is taken from VES_SAMPLE_DATA_DIR (by default
# the shared data folder beside the source tree) when that folder has it, and
#   - copied into the build tree as <build>/share/vesalius/samples/abdomen-ct/, beside <build>/bin,
#     the layout the programs search (../share/vesalius/samples relative to their own folder);
#   - installed to <prefix>/share/vesalius/samples/abdomen-ct/ (so into the Debian package),
#   with packaging/samples/abdomen-ct/ATTRIBUTION (the CC BY 4.0 attribution) beside the data.
# Without it the build says so here; the programs then grey the menu entry and name what is
# missing for --sample abdomen-ct, and the tests that need it skip.
get_filename_component(_default_sample_dir "${CMAKE_SOURCE_DIR}/../shared/data/totalseg-abdomen" ABSOLUTE)
set(VES_SAMPLE_DATA_DIR "${_default_sample_dir}"
    CACHE PATH "Folder holding the abdominal CT sample (ct.nii.gz, labels.nii.gz, classes.tsv); packaged when present")

set(_sample_files ct.nii.gz labels.nii.gz classes.tsv)
set(_sample_build_dir ${CMAKE_BINARY_DIR}/share/vesalius/samples/abdomen-ct)
set(_sample_missing "")
foreach(file IN LISTS _sample_files)
  if(NOT EXISTS "${VES_SAMPLE_DATA_DIR}/${file}")
    list(APPEND _sample_missing ${file})
  endif()
endforeach()

# Read by the tests (tests/cli): whether the build tree and the package hold the sample.
if(_sample_missing)
  set(VES_HAVE_SAMPLE_DATA OFF)
  file(REMOVE_RECURSE ${_sample_build_dir}) # no stale copy from an earlier configure
  list(JOIN _sample_missing ", " _missing_text)
  message(STATUS "Sample data: the abdominal CT is not in VES_SAMPLE_DATA_DIR=${VES_SAMPLE_DATA_DIR} "
                 "(missing ${_missing_text}); the build and the package go without it: File > Open sample greys "
                 "it and --sample abdomen-ct says it is missing. Set -DVES_SAMPLE_DATA_DIR=<folder> to include it.")
else()
  set(VES_HAVE_SAMPLE_DATA ON)
  foreach(file IN LISTS _sample_files)
    configure_file(${VES_SAMPLE_DATA_DIR}/${file} ${_sample_build_dir}/${file} COPYONLY NO_SOURCE_PERMISSIONS)
  endforeach()
  configure_file(${CMAKE_SOURCE_DIR}/packaging/samples/abdomen-ct/ATTRIBUTION ${_sample_build_dir}/ATTRIBUTION COPYONLY
                 NO_SOURCE_PERMISSIONS)
  message(STATUS "Sample data: the abdominal CT from ${VES_SAMPLE_DATA_DIR} (in the build tree and the package)")
  install(DIRECTORY ${_sample_build_dir} DESTINATION share/vesalius/samples)
endif()
