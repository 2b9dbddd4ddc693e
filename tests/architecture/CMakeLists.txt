# The module order of docs/architecture.md, enforced on every include of lib/
# and tools/ (module_order.h), and the checker's own unit tests.
add_library(touchgrasp_architecture_check STATIC module_order.cpp)
target_compile_options(touchgrasp_architecture_check PRIVATE ${TOUCHGRASP_WARNINGS})
target_include_directories(touchgrasp_architecture_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(check_architecture check_architecture.cpp)
target_link_libraries(check_architecture PRIVATE touchgrasp_architecture_check)
target_compile_options(check_architecture PRIVATE ${TOUCHGRASP_WARNINGS})
set_target_properties(check_architecture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_test(NAME architecture.module-order COMMAND check_architecture ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.module-order PROPERTIES LABELS "architecture")

touchgrasp_unit_test(module_order_test SOURCES module_order_test.cpp DEPENDS touchgrasp_architecture_check)
