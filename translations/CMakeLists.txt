# One catalogue, "inbetween", for the engine, the CLI and the app: the
# engine's messages reach people through both programs, so both load the
# same one, compiled in as :/i18n/inbetween_<lang>.qm.
#
#   ninja update_translations   refresh the .ts files from the sources (lupdate)
#
# The catalogue hangs on `core`, which every program and test links: Qt puts
# the resource of a static library in an object library that reaches each
# executable, so nothing else has to ask for it.

set(IB_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/inbetween_ja.ts)
# The GUI's sources count even when the GUI is not built, or its strings
# would drop out of the .ts. The screenshot tool is for developers only.
file(GLOB_RECURSE IB_TR_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h
    ${PROJECT_SOURCE_DIR}/gui/*.cpp ${PROJECT_SOURCE_DIR}/gui/*.h)
list(FILTER IB_TR_SOURCES EXCLUDE REGEX "/gui/screenshots/")
# Without the include folders lupdate cannot see the classes that headers
# declare and files the messages of their methods under the wrong context.
set(IB_TR_INCLUDES ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/gui)
# No source locations: line numbers would change the .ts at every edit of
# the code; the contexts (class names) tell translators where a text is.
# No obsolete entries: the .ts holds what the code uses, nothing else.
set(IB_LUPDATE_OPTIONS -locations none -no-obsolete)

qt_add_translations(core
    TS_FILES ${IB_TS_FILES}
    SOURCES ${IB_TR_SOURCES}
    INCLUDE_DIRECTORIES ${IB_TR_INCLUDES}
    LUPDATE_OPTIONS ${IB_LUPDATE_OPTIONS}
    RESOURCE_PREFIX /i18n)

# For tests/packaging (tst_translations runs lupdate the same way and
# compares): the sources as an lupdate list file, the rest as variables.
list(JOIN IB_TR_SOURCES "\n" IB_TR_SOURCE_LINES)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lupdate-sources.lst CONTENT "${IB_TR_SOURCE_LINES}\n" @ONLY)
set(IB_LUPDATE_SOURCE_LIST ${CMAKE_CURRENT_BINARY_DIR}/lupdate-sources.lst PARENT_SCOPE)
set(IB_TS_FILES ${IB_TS_FILES} PARENT_SCOPE)
set(IB_TR_INCLUDES ${IB_TR_INCLUDES} PARENT_SCOPE)
set(IB_LUPDATE_OPTIONS ${IB_LUPDATE_OPTIONS} PARENT_SCOPE)
