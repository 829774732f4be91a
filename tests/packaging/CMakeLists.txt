# Desktop integration, the man pages, the Debian package and the
# translations (label packaging). Needs desktop-file-utils and appstream,
# which tools/build.sh installs.

add_test(NAME packaging.desktop
         COMMAND desktop-file-validate ${PROJECT_SOURCE_DIR}/packaging/inbetween-studio.desktop)
# --no-net: the screenshots are URLs of files in docs/, which CI cannot fetch.
add_test(NAME packaging.metainfo
         COMMAND appstreamcli validate --no-net
                 ${PROJECT_SOURCE_DIR}/packaging/io.github.inbetween_studio.InbetweenStudio.metainfo.xml)
add_test(NAME packaging.manpage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/manpage_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION}
                 $<TARGET_FILE:inbetween>)
# cpack installs the whole built tree, so this runs after the build, as
# every test does (cpack's own build step is then a no-op). RUN_SERIAL:
# that build step must not race anything, and the test trains an iteration.
add_test(NAME packaging.deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/deb ${PROJECT_VERSION})
set_tests_properties(packaging.desktop packaging.metainfo packaging.manpage packaging.deb PROPERTIES
    LABELS packaging TIMEOUT 300)
set_tests_properties(packaging.deb PROPERTIES RUN_SERIAL TRUE ENVIRONMENT "OMP_NUM_THREADS=1")

# Qt Core only: no LibTorch headers to compile.
add_executable(test_packaging_translations tst_translations.cpp)
target_link_libraries(test_packaging_translations PRIVATE Qt6::Core Qt6::Test)
# Lists go in as '|'-separated strings (a ';' would split the definition).
list(TRANSFORM IB_TR_INCLUDES PREPEND -I OUTPUT_VARIABLE IB_LUPDATE_ARGS)
list(PREPEND IB_LUPDATE_ARGS ${IB_LUPDATE_OPTIONS})
list(JOIN IB_LUPDATE_ARGS "|" IB_LUPDATE_ARGS)
list(JOIN IB_TS_FILES "|" IB_TS_LIST)
target_compile_definitions(test_packaging_translations PRIVATE
    IB_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
    IB_LUPDATE_LIST="${IB_LUPDATE_SOURCE_LIST}"
    IB_LUPDATE_ARGS="${IB_LUPDATE_ARGS}"
    IB_TS_FILES="${IB_TS_LIST}"
    IB_CLI="$<TARGET_FILE:inbetween>")
add_dependencies(test_packaging_translations inbetween)
add_test(NAME packaging.translations COMMAND test_packaging_translations)
set_tests_properties(packaging.translations PROPERTIES LABELS packaging TIMEOUT 300)
