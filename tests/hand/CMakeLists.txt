touchgrasp_unit_test(hand_test
  SOURCES hand_profile_test.cpp
  DEPENDS touchgrasp_hand)
