# Each project library's dependency allow-list: the project libraries it may link, directly or
# through others, and the outside libraries it must not. seekbench_check_dependencies() walks
# every library's links at configure time, fails on a link the list does not allow, and writes
# what it found to dependencies.cmake for the ctest that prints and checks them again
# (cmake/CheckDependencies.cmake).

set(SEEKBENCH_LIBRARIES core code_version robots scenes sim perception planning scenarios
    eval_store eval_stats eval_episode eval_offline eval_replay eval_report eval_run eval_bench
    eval_cli)
set(SEEKBENCH_ALLOWED_core "")
set(SEEKBENCH_ALLOWED_code_version "")
set(SEEKBENCH_ALLOWED_robots core)
set(SEEKBENCH_ALLOWED_scenes core robots)
set(SEEKBENCH_ALLOWED_sim core robots scenes)
set(SEEKBENCH_ALLOWED_perception core robots)
set(SEEKBENCH_ALLOWED_planning core robots perception)
set(SEEKBENCH_ALLOWED_scenarios core robots scenes perception planning)
# eval/'s rooms: the store knows rows, not the simulator; the statistics know rows and suites;
# an episode runs the stack on the simulator; reports read rows and episode traces; only the
# command line sees them all.
set(SEEKBENCH_ALLOWED_eval_store core)
set(SEEKBENCH_ALLOWED_eval_stats core code_version robots scenes perception planning scenarios
    eval_store)
set(SEEKBENCH_ALLOWED_eval_episode core code_version robots scenes sim perception planning
    scenarios eval_store)
set(SEEKBENCH_ALLOWED_eval_offline core code_version robots scenes sim perception planning
    scenarios eval_store eval_episode)
set(SEEKBENCH_ALLOWED_eval_replay core code_version robots scenes sim perception planning
    scenarios eval_store eval_episode)
set(SEEKBENCH_ALLOWED_eval_report core code_version robots scenes sim perception planning
    scenarios eval_store eval_stats eval_episode eval_replay)
set(SEEKBENCH_ALLOWED_eval_run core code_version robots scenes sim perception planning scenarios
    eval_store eval_stats eval_episode eval_replay eval_report)
set(SEEKBENCH_ALLOWED_eval_bench core code_version robots scenes sim perception planning
    scenarios eval_store eval_stats eval_episode eval_offline eval_replay eval_report eval_run)
set(SEEKBENCH_ALLOWED_eval_cli core code_version robots scenes sim perception planning scenarios
    eval_store eval_stats eval_episode eval_offline eval_replay eval_report eval_run eval_bench)
# The agent boundary (DESIGN.md): perception/ and planning/ never see the simulator.
set(SEEKBENCH_FORBIDDEN_perception mujoco)
set(SEEKBENCH_FORBIDDEN_planning mujoco)
# Rows and their statistics need neither the simulator nor its renderer.
set(SEEKBENCH_FORBIDDEN_eval_store mujoco OSMesa)
set(SEEKBENCH_FORBIDDEN_eval_stats mujoco OSMesa)

# The short names of the project libraries `target` links and everything linked by its links'
# interfaces, into `out_project`; other libraries' names into `out_external`.
function(_seekbench_links target out_project out_external)
  set(project "")
  set(external "")
  set(seen "")
  get_target_property(queue ${target} LINK_LIBRARIES)
  if(NOT queue)
    set(queue "")
  endif()
  while(queue)
    list(POP_FRONT queue item)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
    if(item STREQUAL "" OR item MATCHES "^\\$<" OR item IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${item}")
    if(TARGET ${item})
      get_target_property(aliased ${item} ALIASED_TARGET)
      if(aliased)
        set(item ${aliased})
      endif()
      if(item MATCHES "^seekbench_(.*)$")
        list(APPEND project ${CMAKE_MATCH_1})
      else()
        list(APPEND external ${item})
      endif()
      get_target_property(more ${item} INTERFACE_LINK_LIBRARIES)
      if(more)
        list(APPEND queue ${more})
      endif()
    else()
      list(APPEND external ${item})
    endif()
  endwhile()
  list(REMOVE_DUPLICATES project)
  list(REMOVE_DUPLICATES external)
  set(${out_project} "${project}" PARENT_SCOPE)
  set(${out_external} "${external}" PARENT_SCOPE)
endfunction()

function(seekbench_check_dependencies)
  set(file "${CMAKE_BINARY_DIR}/dependencies.cmake")
  set(text "# Written at configure time by cmake/Dependencies.cmake.\n")
  string(APPEND text "set(SEEKBENCH_LIBRARIES ${SEEKBENCH_LIBRARIES})\n")
  foreach(lib ${SEEKBENCH_LIBRARIES})
    _seekbench_links(seekbench_${lib} project external)
    string(APPEND text "set(SEEKBENCH_ALLOWED_${lib} ${SEEKBENCH_ALLOWED_${lib}})\n"
                       "set(SEEKBENCH_FORBIDDEN_${lib} ${SEEKBENCH_FORBIDDEN_${lib}})\n"
                       "set(SEEKBENCH_LINKS_${lib} ${project})\n"
                       "set(SEEKBENCH_EXTERNAL_${lib} \"${external}\")\n")
  endforeach()
  file(WRITE ${file} "${text}")
  # The same with one link the allow-lists forbid, for the test that the check catches it.
  file(WRITE "${CMAKE_BINARY_DIR}/dependencies_broken.cmake"
       "${text}list(APPEND SEEKBENCH_LINKS_planning sim)\n"
       "list(APPEND SEEKBENCH_EXTERNAL_planning mujoco::mujoco)\n")
  include(${file})  # the links just found, checked now as the ctest checks them again
  include(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/CheckDependencies.cmake)
  seekbench_verify_dependencies(FALSE)
endfunction()
