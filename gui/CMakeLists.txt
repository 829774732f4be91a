# The desktop application: a `gui` library holding every widget and worker
# (the tests link it) and the `inbetween-studio` executable around main.cpp.
add_library(gui STATIC
    Application.h Application.cpp
    ImageConvert.h ImageConvert.cpp
    OnionSkin.h OnionSkin.cpp
    FrameCache.h FrameCache.cpp
    Viewer.h Viewer.cpp
    TimesheetView.h TimesheetView.cpp
    OnionSkinPanel.h OnionSkinPanel.cpp
    TrainingWorker.h TrainingWorker.cpp
    TrainingPanel.h TrainingPanel.cpp
    GenerationWorker.h GenerationWorker.cpp
    ExportWorker.h ExportWorker.cpp
    ExportDialog.h ExportDialog.cpp
    CutSession.h CutSession.cpp
    StatusLine.h StatusLine.cpp
    MainWindow.h MainWindow.cpp
)
target_include_directories(gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(gui PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(gui PUBLIC core Qt6::Widgets Qt6::Charts Qt6::Concurrent)
# The bundled sample cut in the source tree; installed copies are found
# next to the binary (share/inbetween-studio/sample_cut) first.
target_compile_definitions(gui PRIVATE IB_SAMPLE_CUT_DIR="${PROJECT_SOURCE_DIR}/resources/sample_cut")
# Same flags as core apart from Qt Widgets' definitions, which the torch
# and OpenCV headers in the PCH do not use.
target_precompile_headers(gui REUSE_FROM core)

add_executable(inbetween-studio main.cpp)
target_link_libraries(inbetween-studio PRIVATE gui)
target_precompile_headers(inbetween-studio REUSE_FROM core)
install(TARGETS inbetween-studio RUNTIME DESTINATION bin)

# Developer tool behind tools/screenshots.sh (not installed).
add_executable(gui-screenshots EXCLUDE_FROM_ALL screenshots/Screenshots.cpp)
target_link_libraries(gui-screenshots PRIVATE gui)
target_precompile_headers(gui-screenshots REUSE_FROM core)
