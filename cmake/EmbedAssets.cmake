# Embeds every file under assets/ into the binary, so that `lksim run` with no
# arguments works from any directory and the shipped scenarios can be found by
# name. Files are stored under their path relative to the source root
# ("assets/scenarios/paper_case1_straight.json").
function(lksim_embed_assets out_cpp)
  file(GLOB_RECURSE asset_files RELATIVE ${CMAKE_SOURCE_DIR}
       CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/assets/*.json ${CMAKE_SOURCE_DIR}/assets/*.tir ${CMAKE_SOURCE_DIR}/assets/*.xodr
       ${CMAKE_SOURCE_DIR}/assets/*.obj ${CMAKE_SOURCE_DIR}/assets/*.mtl ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
  list(SORT asset_files)
  set(abs_files "")
  foreach(f ${asset_files})
    list(APPEND abs_files ${CMAKE_SOURCE_DIR}/${f})
  endforeach()
  # The list goes through a file: a ;-list does not survive a command line.
  set(list_file ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.list)
  file(WRITE ${list_file} "${asset_files}")
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DSRC_ROOT=${CMAKE_SOURCE_DIR} -DOUT=${out_cpp}
            -DLIST_FILE=${list_file} -P ${CMAKE_SOURCE_DIR}/cmake/embed_assets_gen.cmake
    DEPENDS ${abs_files} ${list_file} ${CMAKE_SOURCE_DIR}/cmake/embed_assets_gen.cmake
    COMMENT "Embedding assets")
endfunction()
