# SPDX-License-Identifier: Apache-2.0
# Install rules to FHS paths and the Debian package (CPack DEB).
#
#   cmake --build build && DESTDIR=/tmp/stage cmake --install build   # staged install
#   sudo cmake --install build --prefix /usr                           # /usr/bin, /etc/navd, ...
#   cpack --config build/CPackConfig.cmake -G DEB                     # build/package/navd_*.deb
#
# The unit runs /usr/bin/navd --config /etc/navd/navd.toml: the package always uses /usr and
# /etc/navd, and /usr is the default prefix of a new build tree. The configuration goes to
# /etc/navd whatever the prefix (stage with DESTDIR, not --prefix).
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX "/usr" CACHE PATH "Install prefix" FORCE)
endif()
include(GNUInstallDirs)

# Packaging runs after the build; a CTest test that packages must never start a build of
# everything itself (it would race the other tests), so `preinstall` does not depend on `all`.
# A missing program still fails the install: install(TARGETS) needs the built file.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(NAVD_SYSTEMD_DIR ${PROJECT_SOURCE_DIR}/systemd)
set(NAVD_CONFIG_INSTALL_DIR /etc/navd)
set(NAVD_REFERENCE_CONFIG ${PROJECT_SOURCE_DIR}/config/navd.toml)

install(TARGETS navd navctl navtui navsim navdecode RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# systemd looks in /usr/lib/{systemd/system,sysusers.d,tmpfiles.d} and udev in
# /usr/lib/udev/rules.d (Debian 12 is merged-/usr: /lib is /usr/lib).
install(FILES ${NAVD_SYSTEMD_DIR}/navd.service DESTINATION lib/systemd/system)
install(FILES ${NAVD_SYSTEMD_DIR}/navd.sysusers DESTINATION lib/sysusers.d RENAME navd.conf)
install(FILES ${NAVD_SYSTEMD_DIR}/navd.tmpfiles DESTINATION lib/tmpfiles.d RENAME navd.conf)
install(FILES ${NAVD_SYSTEMD_DIR}/60-navd.rules DESTINATION lib/udev/rules.d)

# The reference configuration; a conffile in the package, so dpkg keeps the operator's edits.
install(FILES ${NAVD_REFERENCE_CONFIG} DESTINATION ${NAVD_CONFIG_INSTALL_DIR} RENAME navd.toml
        PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)

# Our own documentation, whichever pages docs/ holds.
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")

# --- CPack DEB -------------------------------------------------------------------------------
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "navd")
set(CPACK_PACKAGE_VENDOR "navd project")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "real-time navigation daemon for underwater vehicles")
set(CPACK_PACKAGE_DESCRIPTION
    "navd fuses a fibre-optic-gyro IMU, a Doppler velocity log, GNSS and depth in an\n"
    "error-state Kalman filter that also calibrates the DVL mounting and scale factor.\n"
    "It runs as a systemd service, outputs NMEA 0183 and serves telemetry and commands\n"
    "on a Unix socket (navctl). Also ships the simulator navsim and the navdecode tool.")
string(REPLACE ";" "" CPACK_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
# DESTDIR staging, so the absolute /etc/navd lands in the package too; /usr whatever the
# build tree's own CMAKE_INSTALL_PREFIX.
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX "/usr")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "navd maintainers <navd@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION "misc")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "systemd")

# Runtime dependencies from the binaries' ELF NEEDED entries when dpkg-shlibdeps is there
# (Debian builds); otherwise the libraries the programs link, named for Debian 12.
find_program(NAVD_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(NAVD_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
else()
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libc6, libstdc++6, libgcc-s1, libsystemd0, libgpiod2, libfmt9, libgeographiclib23")
endif()

# Maintainer scripts: create the user/groups and the state directory, reload udev and
# systemd. Every step is optional (a container has no running systemd or udev) and none can
# fail the install.
set(NAVD_DEBIAN_CONTROL_DIR ${PROJECT_BINARY_DIR}/debian-control)
configure_file(${NAVD_SYSTEMD_DIR}/debian/postinst ${NAVD_DEBIAN_CONTROL_DIR}/postinst COPYONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
configure_file(${NAVD_SYSTEMD_DIR}/debian/prerm ${NAVD_DEBIAN_CONTROL_DIR}/prerm COPYONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
configure_file(${NAVD_SYSTEMD_DIR}/debian/postrm ${NAVD_DEBIAN_CONTROL_DIR}/postrm COPYONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
file(WRITE ${NAVD_DEBIAN_CONTROL_DIR}/conffiles "${NAVD_CONFIG_INSTALL_DIR}/navd.toml\n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${NAVD_DEBIAN_CONTROL_DIR}/postinst ${NAVD_DEBIAN_CONTROL_DIR}/prerm ${NAVD_DEBIAN_CONTROL_DIR}/postrm
    ${NAVD_DEBIAN_CONTROL_DIR}/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

include(CPack)
