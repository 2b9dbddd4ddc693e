# Scores a recorded cloud (data/recorded/<name>/) with evaluate-cloud and
# checks the report against stated bounds: the contacts lie near the true
# surface but not on it (the tactile sensor model: median distance within
# [MIN_MEDIAN, MAX_MEDIAN], 95th percentile below MAX_P95, metres) and their
# normals are close to it (mean normal error below MAX_NORMAL_ERROR degrees).
# -DTOOL= -DFOLDER= -DREPORT= -DMIN_MEDIAN= -DMAX_MEDIAN= -DMAX_P95= -DMAX_NORMAL_ERROR=
execute_process(COMMAND ${TOOL} ${FOLDER}/contacts.ply --scene ${FOLDER}/scene.json -o ${REPORT}
                RESULT_VARIABLE status ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "evaluate-cloud failed (${status}): ${errors}")
endif()
file(READ ${REPORT} report)
string(JSON median GET "${report}" accuracy median)
string(JSON p95 GET "${report}" accuracy p95)
string(JSON normal_error GET "${report}" normal_error_deg mean)
string(JSON contacts GET "${report}" contacts)
message(STATUS "${FOLDER}: ${contacts} contacts, distance median ${median} m, p95 ${p95} m, mean normal error ${normal_error} deg")
set(failures "")
if(median LESS MIN_MEDIAN OR median GREATER MAX_MEDIAN)
  string(APPEND failures "distance median ${median} m outside [${MIN_MEDIAN}, ${MAX_MEDIAN}]; ")
endif()
if(p95 GREATER MAX_P95)
  string(APPEND failures "distance p95 ${p95} m above ${MAX_P95}; ")
endif()
if(normal_error GREATER MAX_NORMAL_ERROR)
  string(APPEND failures "mean normal error ${normal_error} deg above ${MAX_NORMAL_ERROR}; ")
endif()
if(failures)
  message(FATAL_ERROR "${FOLDER}: ${failures}")
endif()
