include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)

set(objects ${PROJECT_SOURCE_DIR}/data/objects)

touchgrasp_golden_test(NAME inspect.box-off
  COMMAND inspect ${objects}/box.off -o summary.json
  OUTPUT summary.json GOLDEN golden/box-off.json)
touchgrasp_golden_test(NAME inspect.bunny-ply
  COMMAND inspect ${objects}/bunny.ply -o summary.json
  OUTPUT summary.json GOLDEN golden/bunny-ply.json)
touchgrasp_golden_test(NAME inspect.contacts
  COMMAND inspect ${CMAKE_CURRENT_SOURCE_DIR}/cases/contacts.ply -o summary.json
  OUTPUT summary.json GOLDEN golden/contacts.json)
# Default output is stdout.
touchgrasp_golden_test(NAME inspect.contacts-stdout
  COMMAND inspect ${CMAKE_CURRENT_SOURCE_DIR}/cases/contacts.ply STDOUT summary.json
  OUTPUT summary.json GOLDEN golden/contacts.json)
touchgrasp_golden_test(NAME inspect.receiver-scene
  COMMAND inspect ${PROJECT_SOURCE_DIR}/data/scenes/receiver.json -o summary.json
  OUTPUT summary.json GOLDEN golden/receiver-scene.json)

# Every bundled scene and hand profile is valid for its reader, and its mesh loads.
file(GLOB scenes ${PROJECT_SOURCE_DIR}/data/scenes/*.json)
foreach(scene IN LISTS scenes)
  get_filename_component(name ${scene} NAME_WE)
  touchgrasp_exit_test(NAME inspect.valid-scene.${name} EXIT_CODE 0 STDERR_MATCHES "^$"
    COMMAND inspect ${scene} --kind scene -o summary.json)
endforeach()
file(GLOB hands ${PROJECT_SOURCE_DIR}/data/hands/*.json)
foreach(hand IN LISTS hands)
  get_filename_component(name ${hand} NAME_WE)
  touchgrasp_exit_test(NAME inspect.valid-hand.${name} EXIT_CODE 0 STDERR_MATCHES "^$"
    COMMAND inspect ${hand} --kind hand-profile -o summary.json)
endforeach()

touchgrasp_exit_test(NAME inspect.bad-kind EXIT_CODE 2 STDERR_MATCHES "--kind" NO_FILES_CREATED
  COMMAND inspect ${objects}/box.off --kind banana -o summary.json)
touchgrasp_exit_test(NAME inspect.unknown-file EXIT_CODE 2 STDERR_MATCHES "README\\.md" NO_FILES_CREATED
  COMMAND inspect ${PROJECT_SOURCE_DIR}/tests/README.md -o summary.json)
