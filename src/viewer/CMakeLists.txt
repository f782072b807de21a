# The GLFW + ImGui viewer (issue 3). Until it lands, `view` says it is not built.
add_library(phong_viewer STATIC ../app/view_stub.cpp)
target_link_libraries(phong_viewer PUBLIC phong_app)
