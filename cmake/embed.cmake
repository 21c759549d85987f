# cdpr_embed_files: writes a C++ source that holds the given files' bytes, as an array of
# {name, text} string_view pairs. A name is the file stem unless NAMES gives one per file (stems
# collide: report.js, report.css). Regenerated when a file changes.
function(cdpr_embed_files)
  cmake_parse_arguments(ARG "" "OUTPUT;NAMESPACE;SYMBOL" "FILES;NAMES" ${ARGN})
  set(abs_files "")
  foreach(f IN LISTS ARG_FILES)
    if(IS_ABSOLUTE ${f})
      list(APPEND abs_files ${f})
    else()
      list(APPEND abs_files ${PROJECT_SOURCE_DIR}/${f})
    endif()
  endforeach()
  if(ARG_NAMES)
    list(LENGTH ARG_FILES n_files)
    list(LENGTH ARG_NAMES n_names)
    if(NOT n_files EQUAL n_names)
      message(FATAL_ERROR "cdpr_embed_files(${ARG_SYMBOL}): NAMES needs one name per file")
    endif()
  endif()
  string(REPLACE ";" "|" joined "${abs_files}")
  string(REPLACE ";" "|" joined_names "${ARG_NAMES}")
  add_custom_command(OUTPUT ${ARG_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ARG_OUTPUT} -DNAMESPACE=${ARG_NAMESPACE}
            -DSYMBOL=${ARG_SYMBOL} "-DFILES=${joined}" "-DNAMES=${joined_names}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_script.cmake
    DEPENDS ${abs_files} ${PROJECT_SOURCE_DIR}/cmake/embed_script.cmake
    COMMENT "Embedding ${ARG_SYMBOL}" VERBATIM)
endfunction()
