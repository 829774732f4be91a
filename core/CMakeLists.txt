# The engine: cut loading, the network, training, generation, evaluation.
# Qt Core only (translations, JSON): no QtGui or QtWidgets, so the CLI and
# tests run without a display.
add_library(core STATIC
    util/Status.h util/Text.h util/CancelToken.h
    util/SideBySide.h util/SideBySide.cpp
    io/AtomicFile.h io/AtomicFile.cpp
    io/JsonText.h io/JsonText.cpp
    io/ImageIo.h io/ImageIo.cpp
    io/Cut.h io/Cut.cpp
    net/LayerTable.h net/LayerTable.cpp
    net/InbetweenNet.h net/InbetweenNet.cpp
    net/TensorImage.h net/TensorImage.cpp
    net/Device.h net/Device.cpp
    net/CpuMemory.h net/CpuMemory.cpp
    training/TrainingSettings.h training/TrainingSettings.cpp
    training/Loss.h training/Loss.cpp
    training/Augmentation.h training/Augmentation.cpp
    training/Precision.h
    training/Checkpoint.h training/Checkpoint.cpp
    training/ThreadTuner.h training/ThreadTuner.cpp
    training/Trainer.h training/Trainer.cpp
    training/ShippedModel.h training/ShippedModel.cpp
    generation/Interpolator.h generation/Interpolator.cpp
    generation/NetworkInterpolator.h generation/NetworkInterpolator.cpp
    generation/Generation.h generation/Generation.cpp
    generation/MotionAlignment.h generation/MotionAlignment.cpp
    generation/MotionInterpolator.h generation/MotionInterpolator.cpp
    generation/PixelGrid.h generation/PixelGrid.cpp
    generation/SheetGeneration.h generation/SheetGeneration.cpp
)
file(GLOB IB_CORE_EXTRA CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/timing/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/timing/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/evaluation/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/evaluation/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/project/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/project/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/farm/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/farm/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/export/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/export/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/synthetic/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/synthetic/*.h)
target_sources(core PRIVATE ${IB_CORE_EXTRA})
target_include_directories(core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(core PUBLIC Qt6::Core ${TORCH_LIBRARIES} ${OpenCV_LIBS})
target_include_directories(core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS} ${TORCH_INCLUDE_DIRS})
target_compile_definitions(core PUBLIC IB_VERSION="${PROJECT_VERSION}")
# A build tree finds the shipped start model in the sources (ShippedModel.h).
set_source_files_properties(training/ShippedModel.cpp PROPERTIES
    COMPILE_DEFINITIONS IB_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/resources/models")
target_precompile_headers(core PRIVATE <torch/torch.h> <opencv2/core.hpp>)
set_target_properties(core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The command-line tool.
add_executable(inbetween cli/main.cpp cli/Commands.h cli/Commands.cpp cli/CommandSupport.h cli/CommandSupport.cpp cli/TerminalProgress.h cli/TerminalProgress.cpp)
file(GLOB IB_CLI_EXTRA CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*Command.cpp)
target_sources(inbetween PRIVATE ${IB_CLI_EXTRA})
target_link_libraries(inbetween PRIVATE core)
target_precompile_headers(inbetween REUSE_FROM core)
install(TARGETS inbetween RUNTIME DESTINATION bin)
