# tandem_add_task(NAME FILE): runs tandem-codegen on the task file at build time and makes
# the library target tandem_task_<NAME> with the generated tables (header <NAME>_task.hpp).
# TANDEM_CODEGEN_COMMAND and TANDEM_CORE_TARGET name the generator and the core (the
# project's own targets in its build; Tandem::tandem-codegen and Tandem::core installed).
function(tandem_add_task name file)
  get_filename_component(file "${file}" ABSOLUTE)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/tandem_tasks/${name}")
  file(MAKE_DIRECTORY "${out}")
  # The demonstration the task names is a dependency too.
  file(STRINGS "${file}" demo_line REGEX "^demonstration:")
  string(REGEX REPLACE "^demonstration:[ ]*([^ #]+).*$" "\\1" demo "${demo_line}")
  get_filename_component(folder "${file}" DIRECTORY)
  set(inputs "${file}")
  if(demo)
    list(APPEND inputs "${folder}/${demo}")
  endif()
  add_custom_command(
    OUTPUT "${out}/${name}_task.hpp" "${out}/${name}_task.cpp"
    COMMAND ${TANDEM_CODEGEN_COMMAND} --task "${file}" --name ${name} --out "${out}" --quiet
    DEPENDS ${TANDEM_CODEGEN_COMMAND} ${inputs}
    COMMENT "Generating task ${name} from ${file}"
    VERBATIM)
  add_library(tandem_task_${name} STATIC "${out}/${name}_task.cpp")
  target_include_directories(tandem_task_${name} PUBLIC "${out}")
  target_link_libraries(tandem_task_${name} PUBLIC ${TANDEM_CORE_TARGET})
endfunction()
