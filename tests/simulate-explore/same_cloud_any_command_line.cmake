# Runs simulate-explore four times on one scene and seed with command lines that
# differ only in what must not matter (a longer output name, --log), each in
# its own fresh folder, and requires byte-identical clouds. Before the
# triangulation was made independent of memory layout (issue 5), the box and
# the cylinder gave different clouds this way.
#   cmake -DTOOL=<simulate-explore> -DSCENE=<scene.json> -DSEED=<s> -DWORK_DIR=<dir> -P same_cloud_any_command_line.cmake
cmake_minimum_required(VERSION 3.16)
foreach(variable TOOL SCENE SEED WORK_DIR)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "same_cloud_any_command_line.cmake: -D${variable}=... is required")
  endif()
endforeach()
# Each run: a folder name, the output name, extra arguments (comma-separated).
set(runs "short|a.ply|" "long|a_much_longer_output_file_name_than_the_first_one.ply|"
         "logged|a.ply|--log,explore-log.json"
         "long-logged|a_much_longer_output_file_name_than_the_first_one.ply|--log,explore-log.json")
file(REMOVE_RECURSE "${WORK_DIR}")
set(first_cloud "")
foreach(run IN LISTS runs)
  string(REPLACE "|" ";" fields "${run}")
  list(GET fields 0 folder)
  list(GET fields 1 output)
  list(GET fields 2 extra)
  string(REPLACE "," ";" extra "${extra}")
  file(MAKE_DIRECTORY "${WORK_DIR}/${folder}")
  set(command "${TOOL}" "${SCENE}" -o ${output} --seed ${SEED} ${extra})
  list(JOIN command " " command_line)
  execute_process(COMMAND ${command} WORKING_DIRECTORY "${WORK_DIR}/${folder}" RESULT_VARIABLE result
                  ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "`${command_line}` exited ${result}:\n${err}")
  endif()
  set(cloud "${WORK_DIR}/${folder}/${output}")
  if(first_cloud STREQUAL "")
    set(first_cloud "${cloud}")
    set(first_command_line "${command_line}")
    continue()
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${first_cloud}" "${cloud}" RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "${SCENE} seed ${SEED}: the cloud of `${command_line}` differs from the cloud of "
                        "`${first_command_line}`")
  endif()
endforeach()
