# SPDX-License-Identifier: MIT
# elfric-bench's option errors: each bad --prefetch exits 2 naming the value, and writes no JSON;
# a good one reaches the JSON's host_arrays section.
foreach(bad "16" "-1,2" "a,b" "16,8x" ",8" "16," "1e3,2")
  file(REMOVE ${OUT})
  execute_process(COMMAND ${BENCH} --smoke --prefetch "${bad}" --json ${OUT} RESULT_VARIABLE rc ERROR_VARIABLE err
                  OUTPUT_QUIET)
  string(FIND "${err}" "--prefetch = ${bad}," at)
  if(NOT rc EQUAL 2 OR at EQUAL -1 OR EXISTS ${OUT})
    message(FATAL_ERROR "--prefetch ${bad}: exit ${rc}, stderr '${err}' (expected 2, naming the value, no output)")
  endif()
endforeach()
execute_process(COMMAND ${BENCH} --smoke --prefetch 0,3 --json ${OUT} --benchmark_filter=^batch/capacity-16/walk
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "--prefetch 0,3: exit ${rc}: ${err}")
endif()
file(READ ${OUT} json)
string(JSON s GET "${json}" host_arrays prefetch state_distance)
string(JSON b GET "${json}" host_arrays prefetch band_distance)
if(NOT s EQUAL 0 OR NOT b EQUAL 3)
  message(FATAL_ERROR "--prefetch 0,3 reached the JSON as ${s},${b}")
endif()
