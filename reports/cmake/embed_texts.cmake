# shadowbench_embed_texts(OUT_VAR DIR FILE NAME [FILE NAME ...]): each DIR/FILE becomes a C++ string
# sb::templates::NAME (embed_text.cmake), rebuilt when the file changes; OUT_VAR gets the sources.
# report.html's templates and the dashboard's files are embedded so, and the binary needs no files.
# A cache entry, so that the function sees it from any directory that calls it.
set(SHADOWBENCH_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_text.cmake CACHE INTERNAL "")
function(shadowbench_embed_texts out_var dir)
  set(pairs ${ARGN})
  set(sources "")
  file(RELATIVE_PATH shown ${SHADOWBENCH_SOURCE_DIR} ${dir})
  while(pairs)
    list(POP_FRONT pairs file name)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded/${file}.cpp)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -DINPUT=${dir}/${file} -DOUTPUT=${out} -DNAME=${name} -P ${SHADOWBENCH_EMBED_SCRIPT}
      DEPENDS ${dir}/${file} ${SHADOWBENCH_EMBED_SCRIPT}
      COMMENT "Embedding ${shown}/${file}"
      VERBATIM)
    list(APPEND sources ${out})
  endwhile()
  set(${out_var} ${sources} PARENT_SCOPE)
endfunction()
