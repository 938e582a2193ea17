# SPDX-License-Identifier: MIT
# `elfric-bench --smoke --profile NAME --profile-steps 2` (the callgrind target, docs/performance.md and
# docs/vector.md "Cost"): every vector/<method>/<path> name and a scalar one run and exit 0; an unknown
# name exits 2 naming it.
set(methods scalar-x-capacity-16 vector-capacity-16 vector-dynamic dem-shortcut-3d)
set(names capacity-16/walk)
foreach(m ${methods})
  foreach(p walk-2d orbit impact-2d)
    list(APPEND names vector/${m}/${p})
  endforeach()
endforeach()
foreach(n ${names})
  execute_process(COMMAND ${BENCH} --smoke --profile ${n} --profile-steps 2 RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "elfric-bench --profile ${n} exited with ${rc}: ${err}")
  endif()
endforeach()
execute_process(COMMAND ${BENCH} --smoke --profile vector/no-such-method/orbit RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--profile = vector/no-such-method/orbit: no such benchmark")
  message(FATAL_ERROR "an unknown --profile name gave exit ${rc} and '${err}', expected 2 naming it")
endif()
list(LENGTH names count)
message(STATUS "elfric-bench --profile: ${count} names ran, an unknown one refused")
