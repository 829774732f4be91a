# Unit tests (Qt Test through CTest) and benchmarks.
#
# Every tests/core/tst_NAME.cpp becomes a test "core.NAME" linking core;
# every tests/gui/tst_NAME.cpp a test "gui.NAME" linking the gui library
# and running on the offscreen platform. Tests run in parallel, so each gets
# one compute thread.

set(IB_TEST_ENV
    "OMP_NUM_THREADS=1"
    "IB_TEST_THREADS=1"
    "QT_QPA_PLATFORM=offscreen"
    "IB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "IB_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data"
    "IB_CLI=$<TARGET_FILE:inbetween>")

add_library(testsupport STATIC support/TestSupport.h support/TestSupport.cpp)
target_include_directories(testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(testsupport PUBLIC core Qt6::Test)
target_precompile_headers(testsupport REUSE_FROM core)

function(ib_add_test_dir dir prefix linklib)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/tst_*.cpp)
    foreach(src ${sources})
        get_filename_component(name ${src} NAME_WE)
        string(REPLACE "tst_" "" short ${name})
        set(target test_${prefix}_${short})
        add_executable(${target} ${src})
        target_link_libraries(${target} PRIVATE testsupport ${linklib})
        target_precompile_headers(${target} REUSE_FROM core)
        add_test(NAME ${prefix}.${short} COMMAND ${target})
        set_tests_properties(${prefix}.${short} PROPERTIES ENVIRONMENT "${IB_TEST_ENV}" TIMEOUT 600 LABELS ${prefix})
        add_dependencies(${target} inbetween)
    endforeach()
endfunction()

ib_add_test_dir(core core core)
if(IB_BUILD_GUI)
    ib_add_test_dir(gui gui gui)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/farm/CMakeLists.txt)
    add_subdirectory(farm)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/packaging/CMakeLists.txt)
    add_subdirectory(packaging)
endif()
if(IB_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
endif()
