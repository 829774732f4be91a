# Placeholder until the window lands: a gui library and the app executable.
add_library(gui STATIC MainWindow.h MainWindow.cpp)
target_include_directories(gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gui PUBLIC core Qt6::Widgets)
add_executable(inbetween-studio main.cpp)
target_link_libraries(inbetween-studio PRIVATE gui)
install(TARGETS inbetween-studio RUNTIME DESTINATION bin)
