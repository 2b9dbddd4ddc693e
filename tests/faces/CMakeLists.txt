touchgrasp_unit_test(faces_test SOURCES faces_test.cpp DEPENDS touchgrasp_faces touchgrasp_object_mesh touchgrasp_core)
# NearestListsAreKdTreeFlanns compares the lists with pcl::KdTreeFLANN's own.
target_include_directories(faces_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
