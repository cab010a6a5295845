# Embeds files into a library as a table of (path, bytes), so that the
# binaries work from any directory: the simulation's inputs (scenarios,
# vehicles, tyres, roads) into sim/, the shaders and the car model into
# render/. Files are stored under their path relative to the source root
# ("assets/scenarios/paper_case1_straight.json").
#   lksim_embed_files(OUT.cpp HEADER "io/embedded_assets.h" TYPE EmbeddedAsset
#                     FUNCTION EmbeddedAssets GLOBS assets/*.json ...)
function(lksim_embed_files out_cpp)
  cmake_parse_arguments(E "" "HEADER;TYPE;FUNCTION" "GLOBS" ${ARGN})
  set(patterns "")
  foreach(g ${E_GLOBS})
    list(APPEND patterns ${CMAKE_SOURCE_DIR}/${g})
  endforeach()
  file(GLOB_RECURSE asset_files RELATIVE ${CMAKE_SOURCE_DIR} CONFIGURE_DEPENDS ${patterns})
  list(SORT asset_files)
  set(abs_files "")
  foreach(f ${asset_files})
    list(APPEND abs_files ${CMAKE_SOURCE_DIR}/${f})
  endforeach()
  # The list goes through a file: a ;-list does not survive a command line.
  get_filename_component(stem ${out_cpp} NAME_WE)
  set(list_file ${CMAKE_CURRENT_BINARY_DIR}/${stem}.list)
  file(WRITE ${list_file} "${asset_files}")
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DSRC_ROOT=${CMAKE_SOURCE_DIR} -DOUT=${out_cpp} -DLIST_FILE=${list_file}
            -DHEADER=${E_HEADER} -DTYPE=${E_TYPE} -DFUNCTION=${E_FUNCTION}
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_assets_gen.cmake
    DEPENDS ${abs_files} ${list_file} ${CMAKE_SOURCE_DIR}/cmake/embed_assets_gen.cmake
    COMMENT "Embedding ${stem}")
endfunction()
