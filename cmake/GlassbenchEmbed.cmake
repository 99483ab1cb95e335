# glassbench_embed_text_files(OUTPUT_VAR NAME FILES... ): generates NAME.cpp in the current binary
# directory holding the files' text (cmake/embed_text_files.cmake), and sets OUTPUT_VAR to its path.
# Keyword arguments: HEADER, NAMESPACE, FUNCTION (the lookup the source defines), WHAT (the error).
set(GLASSBENCH_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_text_files.cmake)

function(glassbench_embed_text_files out_var name)
  cmake_parse_arguments(ARG "" "HEADER;NAMESPACE;FUNCTION;WHAT;COMMENT" "FILES" ${ARGN})
  set(_output ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  add_custom_command(
    OUTPUT ${_output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_output} "-DFILES=${ARG_FILES}" -DHEADER=${ARG_HEADER}
            -DNAMESPACE=${ARG_NAMESPACE} -DFUNCTION=${ARG_FUNCTION} "-DWHAT=${ARG_WHAT}"
            -P ${GLASSBENCH_EMBED_SCRIPT}
    DEPENDS ${ARG_FILES} ${GLASSBENCH_EMBED_SCRIPT}
    COMMENT "${ARG_COMMENT}"
    VERBATIM)
  set(${out_var} ${_output} PARENT_SCOPE)
endfunction()
