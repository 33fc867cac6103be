# What `cmake --install` gives a user beyond the program and the man pages:
# the runtime's library and headers as a CMake package (find_package(hsfanim)
# -> hsfanim::runtime, the imported program hsfanim::hsfanim and the function
# hsfanim_add_animations), a pkg-config file for the runtime, and the bash
# completion. tests/package builds an out-of-tree project against it.
include(CMakePackageConfigHelpers)

set(HSFANIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hsfanim)

install(TARGETS hsfanim_rt hsfanim_schema_fbs EXPORT hsfanimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime-min/include/hsfanim/rt
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hsfanim FILES_MATCHING PATTERN "*.h")
install(FILES ${HSFANIM_GENERATED_HEADER} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hsfanim/fb)
install(EXPORT hsfanimTargets NAMESPACE hsfanim:: DESTINATION ${HSFANIM_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/hsfanimConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/hsfanimConfig.cmake
                              INSTALL_DESTINATION ${HSFANIM_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_BINDIR CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hsfanimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hsfanimConfig.cmake ${PROJECT_BINARY_DIR}/hsfanimConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/hsfanim_add_animations.cmake
        DESTINATION ${HSFANIM_CMAKE_DIR})

configure_file(${CMAKE_CURRENT_LIST_DIR}/hsfanim-runtime.pc.in ${PROJECT_BINARY_DIR}/hsfanim-runtime.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/hsfanim-runtime.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(FILES ${PROJECT_SOURCE_DIR}/completion/hsfanim
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
