touchgrasp_module(hand
  SOURCES hand_profile.cpp
  DEPENDS touchgrasp_core)
# Where default_hand_profile_path() looks when TOUCHGRASP_DATA_DIR is not set.
target_compile_definitions(touchgrasp_hand PRIVATE TOUCHGRASP_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
