# tandem_add_task(NAME FILE [DEMONSTRATION csv]): runs tandem-codegen on the task file at
# build time and makes the library target tandem_task_<NAME> with the generated tables
# (header tandem/tasks/<NAME>_task.hpp). DEMONSTRATION: a taught demonstration replaces the file's, at its
# own start and goal (tandem-codegen --demonstration).
# TANDEM_CODEGEN_COMMAND and TANDEM_CORE_TARGET name the generator and the core (the
# project's own targets in its build; Tandem::tandem-codegen and Tandem::core installed).
function(tandem_add_task name file)
  cmake_parse_arguments(ARG "" "DEMONSTRATION" "" ${ARGN})
  get_filename_component(file "${file}" ABSOLUTE)
  set(root "${CMAKE_CURRENT_BINARY_DIR}/tandem_tasks/${name}")
  set(out "${root}/tandem/tasks")
  file(MAKE_DIRECTORY "${out}")
  # The demonstration the task names is a dependency too.
  file(STRINGS "${file}" demo_line REGEX "^demonstration:")
  string(REGEX REPLACE "^demonstration:[ ]*([^ #]+).*$" "\\1" demo "${demo_line}")
  get_filename_component(folder "${file}" DIRECTORY)
  set(inputs "${file}")
  set(options)
  if(ARG_DEMONSTRATION)
    get_filename_component(taught "${ARG_DEMONSTRATION}" ABSOLUTE)
    list(APPEND inputs "${taught}")
    set(options --demonstration "${taught}")
  elseif(demo)
    list(APPEND inputs "${folder}/${demo}")
  endif()
  add_custom_command(
    OUTPUT "${out}/${name}_task.hpp" "${out}/${name}_task.cpp"
    COMMAND ${TANDEM_CODEGEN_COMMAND} --task "${file}" --name ${name} --out "${out}" --quiet ${options}
    DEPENDS ${TANDEM_CODEGEN_COMMAND} ${inputs}
    COMMENT "Generating task ${name} from ${file}"
    VERBATIM)
  add_library(tandem_task_${name} STATIC "${out}/${name}_task.cpp")
  target_include_directories(tandem_task_${name} PUBLIC "${root}")
  target_link_libraries(tandem_task_${name} PUBLIC ${TANDEM_CORE_TARGET})
endfunction()

# tandem_add_robot(NAME URDF [FLANGE link] [TOOL_MASS kg] [TOOL_COM x y z] [ARMATURE kg m^2]): generates the
# robot's dynamics header tandem/robots/<NAME>_dynamics.hpp (class tandem::robots::NAME) at build time
# and makes the interface library tandem_robot_<NAME>.
function(tandem_add_robot name urdf)
  cmake_parse_arguments(ARG "" "FLANGE;TOOL_MASS;ARMATURE" "TOOL_COM" ${ARGN})
  get_filename_component(urdf "${urdf}" ABSOLUTE)
  set(root "${CMAKE_CURRENT_BINARY_DIR}/tandem_robots/${name}")
  set(out "${root}/tandem/robots")
  file(MAKE_DIRECTORY "${out}")
  set(options)
  if(ARG_FLANGE)
    list(APPEND options --flange ${ARG_FLANGE})
  endif()
  if(DEFINED ARG_TOOL_MASS)
    list(APPEND options --tool-mass ${ARG_TOOL_MASS})
  endif()
  if(DEFINED ARG_ARMATURE)
    list(APPEND options --armature ${ARG_ARMATURE})
  endif()
  if(ARG_TOOL_COM)
    list(APPEND options --tool-com ${ARG_TOOL_COM})
  endif()
  add_custom_command(
    OUTPUT "${out}/${name}_dynamics.hpp"
    COMMAND ${TANDEM_CODEGEN_COMMAND} --robot "${urdf}" --name ${name} --out "${out}" --quiet ${options}
    DEPENDS ${TANDEM_CODEGEN_COMMAND} "${urdf}"
    COMMENT "Generating robot ${name} from ${urdf}"
    VERBATIM)
  add_custom_target(tandem_robot_${name}_header DEPENDS "${out}/${name}_dynamics.hpp")
  add_library(tandem_robot_${name} INTERFACE)
  add_dependencies(tandem_robot_${name} tandem_robot_${name}_header)
  target_include_directories(tandem_robot_${name} INTERFACE "${root}")
  target_link_libraries(tandem_robot_${name} INTERFACE ${TANDEM_CORE_TARGET})
endfunction()
