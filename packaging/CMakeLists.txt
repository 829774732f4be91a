# Desktop integration, man pages, the sample cut, and the Debian package:
#   cmake --build BUILD && (cd BUILD && cpack)
# The binaries install themselves (core/, gui/); this adds everything around
# them, in the places the freedesktop specifications and Debian expect.

include(GNUInstallDirs)
set(IB_ICONS ${PROJECT_SOURCE_DIR}/resources/icons)

# Debian ships man pages gzipped (-n: no timestamp, so builds reproduce).
set(IB_MAN_PAGES inbetween.1)
if(TARGET inbetween-studio)
    list(APPEND IB_MAN_PAGES inbetween-studio.1)
endif()
set(IB_MAN_GZ)
foreach(page ${IB_MAN_PAGES})
    add_custom_command(OUTPUT ${page}.gz
        COMMAND gzip -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/${page} > ${page}.gz
        DEPENDS ${page}
        VERBATIM)
    list(APPEND IB_MAN_GZ ${CMAKE_CURRENT_BINARY_DIR}/${page}.gz)
endforeach()
add_custom_target(man-pages ALL DEPENDS ${IB_MAN_GZ})
install(FILES ${IB_MAN_GZ} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The app looks for the sample cut in ../share/inbetween-studio next to its binary.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/sample_cut DESTINATION ${CMAKE_INSTALL_DATADIR}/inbetween-studio)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/models DESTINATION ${CMAKE_INSTALL_DATADIR}/inbetween-studio)

if(TARGET inbetween-studio)
    install(FILES inbetween-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
    install(FILES io.github.inbetween_studio.InbetweenStudio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
    install(FILES inbetween-studio-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME inbetween-studio.xml)
    install(FILES ${IB_ICONS}/inbetween-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
    foreach(size 16 22 24 32 48 64 128 256)
        install(FILES ${IB_ICONS}/inbetween-studio-${size}.png
                DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
                RENAME inbetween-studio.png)
    endforeach()
endif()

# The Debian package.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME inbetween-studio)
set(CPACK_PACKAGE_CONTACT "The Inbetween Studio developers <inbetween-studio@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "inbetweening studio for animators")
set(CPACK_PACKAGE_DESCRIPTION "Load a cut (scanned line drawings or painted cels of one shot), check it on
the timesheet and the onion skin, train a small convolutional network on
that cut's own drawings, and generate the in-between frames at quarter
steps. Includes the desktop application and the `inbetween` command-line
tool (train, generate, evaluate, and whole episodes on a Slurm farm).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://github.com/inbetween-studio/inbetween-studio")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# What the binaries link (libtorch1.13, libqt6*6, libopencv-*406, libc6 ...)
# comes from dpkg-shlibdeps, with the versions the libraries' shlibs files
# demand. Listed by hand: what is loaded at run time and so invisible to it.
# LibTorch takes any libblas.so.3 and would settle for the slow reference
# BLAS; training wants OpenBLAS's threaded one. The platform plugins are
# what lets a Qt program open a window at all.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libopenblas0-pthread")
# Qt's own texts (dialogs, the option parser) in Japanese.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n")
if(TARGET inbetween-studio)
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", qt6-qpa-plugins")
    # Glyphs for the Japanese interface.
    string(APPEND CPACK_DEBIAN_PACKAGE_RECOMMENDS ", fonts-noto-cjk | fonts-ipafont-gothic")
endif()
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "slurm-client")
# dpkg-shlibdeps can only name the packages of libraries that Debian
# installed, and fails on any other: a build against an official LibTorch
# (CMAKE_PREFIX_PATH=/opt/libtorch) makes a package for a machine that has
# that LibTorch, with only the dependencies above.
get_filename_component(IB_TORCH_REAL "${TORCH_LIBRARY}" REALPATH)
execute_process(COMMAND dpkg-query -S "${IB_TORCH_REAL}" RESULT_VARIABLE IB_TORCH_NOT_DEBIAN OUTPUT_QUIET ERROR_QUIET)
if(IB_TORCH_NOT_DEBIAN)
    message(STATUS "LibTorch ${IB_TORCH_REAL} is not from a Debian package: the .deb will not list what the binaries link")
    set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
else()
    set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
endif()
include(CPack)
