# Golden tests of collect-results on hand-written run folders (data/): a
# lift, a lift after a retry (best candidate failed), a slip the sensors took
# for a lift (sensed and true verdict disagree), a result of an executor
# without the sensed verdict, a run without valid affordance and a run whose
# exploration failed. The planning files are one box cloud's (sample-surface
# data/objects/box.off -n 300 --seed 5, extract-faces, filter-grasps
# defaults). The tool runs in data/ (the manifest's folders are relative to
# where it runs) and writes into the test's own folder.
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)
set(collect_work ${PROJECT_BINARY_DIR}/golden/collect-results.summary)
touchgrasp_golden_test(NAME collect-results.summary
  COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_SOURCE_DIR}/data $<TARGET_FILE:collect-results> runs.tsv
          -o ${collect_work}/table.csv --no-report --group-by object,preset --summary ${collect_work}/summary.csv
          --markdown ${collect_work}/table.md --title "collect-results golden"
  OUTPUT table.csv summary.csv table.md
  GOLDEN golden/table.csv golden/summary.csv golden/table.md)
add_dependencies(regenerate-golden collect-results)
