cmake_minimum_required(VERSION 3.21)
project(InbetweenStudio VERSION 0.1.0 DESCRIPTION "Inbetweening studio for animators" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(IB_BUILD_GUI "Build the desktop application" ON)
option(IB_BUILD_TESTS "Build the tests and benchmarks" ON)
option(IB_SANITIZE_ADDRESS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IB_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(IB_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

# LibTorch: Debian's libtorch-dev, or an official (CUDA) LibTorch through
# CMAKE_PREFIX_PATH=/path/to/libtorch.
find_package(Torch REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs video videoio)
set(IB_QT_COMPONENTS Core Test LinguistTools)
if(IB_BUILD_GUI)
    list(APPEND IB_QT_COMPONENTS Gui Widgets Charts Concurrent)
endif()
find_package(Qt6 6.2 REQUIRED COMPONENTS ${IB_QT_COMPONENTS})
qt_standard_project_setup()

add_compile_definitions(QT_NO_KEYWORDS QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Official LibTorch binaries may use the pre-C++11 ABI; follow what Torch says.
if(TORCH_CXX_FLAGS)
    separate_arguments(IB_TORCH_FLAGS UNIX_COMMAND "${TORCH_CXX_FLAGS}")
    add_compile_options(${IB_TORCH_FLAGS})
endif()

if(IB_SANITIZE_ADDRESS)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize=vptr)
    add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(IB_SANITIZE_THREAD)
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
endif()
if(IB_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "IB_BUILD_FUZZERS needs clang and its libFuzzer: configure with CXX=clang++")
    endif()
    # Coverage instrumentation for the whole engine, so the fuzzers
    # (tests/fuzz) are guided by the readers' own branches; only the fuzz
    # executables link libFuzzer's main.
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(core)
if(IB_BUILD_GUI)
    add_subdirectory(gui)
endif()
add_subdirectory(translations)
if(IB_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
add_subdirectory(packaging)
add_subdirectory(tools)
