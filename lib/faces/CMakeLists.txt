# Only the PCL libraries it calls (the kd-tree): linked with all of them, a
# tool took the kd-tree's symbols from libpcl_segmentation, which comes first
# in ${PCL_LIBRARIES}, and loaded it with features, filters and the rest at
# every start, 0.1 s of relocations before main().
touchgrasp_module(faces
  SOURCES faces.cpp faces_io.cpp radius_search.cpp
  DEPENDS touchgrasp_cloud_geometry touchgrasp_core ${PCL_KDTREE_LIBRARIES} ${PCL_COMMON_LIBRARIES} FLANN::FLANN)
target_include_directories(touchgrasp_faces SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# Its own translation unit also in a unity build: faces.cpp includes FLANN
# with hidden visibility (faces/radius_search.h says why that must not reach it).
set_source_files_properties(radius_search.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
