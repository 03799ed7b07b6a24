# SPDX-License-Identifier: Apache-2.0
# CTest script: check the contents, control fields and maintainer scripts of the built .deb.
#   -DPACKAGE_DIR=<build>/package
if(NOT DEFINED PACKAGE_DIR)
  message(FATAL_ERROR "packaging_check_deb: -DPACKAGE_DIR= is required")
endif()
find_program(DPKG_DEB dpkg-deb REQUIRED)
find_program(SH sh REQUIRED)

file(GLOB deb ${PACKAGE_DIR}/navd_*.deb)
list(LENGTH deb n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one navd_*.deb in ${PACKAGE_DIR}, found ${n}")
endif()

function(run out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} failed (${rc}): ${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

set(failures "")

# Files: `dpkg-deb -c` lists "perms owner/group size date time ./path".
run(listing ${DPKG_DEB} -c ${deb})
foreach(path
    ./usr/bin/navd ./usr/bin/navctl ./usr/bin/navtui ./usr/bin/navsim ./usr/bin/navdecode
    ./usr/lib/systemd/system/navd.service
    ./usr/lib/sysusers.d/navd.conf
    ./usr/lib/tmpfiles.d/navd.conf
    ./usr/lib/udev/rules.d/60-navd.rules
    ./etc/navd/navd.toml
    ./usr/share/doc/navd/README.md)
  string(REGEX REPLACE "([.+])" "\\\\\\1" re "${path}")
  if(NOT listing MATCHES "[ \t]${re}\n")
    string(APPEND failures "missing ${path}\n")
  endif()
endforeach()
foreach(prog navd navctl navtui navsim navdecode)
  if(NOT listing MATCHES "-rwxr-xr-x [^\n]* \\./usr/bin/${prog}\n")
    string(APPEND failures "/usr/bin/${prog} is not mode 0755\n")
  endif()
endforeach()

# Control fields.
run(package ${DPKG_DEB} -f ${deb} Package)
run(arch ${DPKG_DEB} -f ${deb} Architecture)
run(maintainer ${DPKG_DEB} -f ${deb} Maintainer)
run(description ${DPKG_DEB} -f ${deb} Description)
run(depends ${DPKG_DEB} -f ${deb} Depends)
if(NOT package STREQUAL "navd\n")
  string(APPEND failures "Package is '${package}', not navd\n")
endif()
if(arch STREQUAL "\n" OR arch STREQUAL "")
  string(APPEND failures "no Architecture\n")
endif()
if(NOT maintainer MATCHES "<[^>]+@[^>]+>")
  string(APPEND failures "Maintainer '${maintainer}' has no address\n")
endif()
if(NOT description MATCHES "underwater")
  string(APPEND failures "Description '${description}' does not say what navd is\n")
endif()
# The programs link libsystemd and libc: whether from dpkg-shlibdeps or the explicit list,
# both must be named.
foreach(lib libc6 libsystemd0)
  if(NOT depends MATCHES "(^|, )${lib}( |,|\n)")
    string(APPEND failures "Depends '${depends}' lacks ${lib}\n")
  endif()
endforeach()

# The reference configuration is a conffile, so an upgrade keeps the operator's edits.
run(conffiles ${DPKG_DEB} -I ${deb} conffiles)
if(NOT conffiles STREQUAL "/etc/navd/navd.toml\n")
  string(APPEND failures "conffiles is '${conffiles}', not /etc/navd/navd.toml\n")
endif()

# Maintainer scripts: present and valid sh.
set(work ${PACKAGE_DIR}/check-control)
file(REMOVE_RECURSE ${work})
run(ignored ${DPKG_DEB} -e ${deb} ${work})
foreach(script postinst prerm postrm)
  if(NOT EXISTS ${work}/${script})
    string(APPEND failures "no ${script}\n")
    continue()
  endif()
  execute_process(COMMAND ${SH} -n ${work}/${script} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(APPEND failures "${script} is not valid sh: ${err}\n")
  endif()
endforeach()
file(READ ${work}/postinst postinst)
foreach(step "systemd-sysusers /usr/lib/sysusers.d/navd.conf" "systemd-tmpfiles --create /usr/lib/tmpfiles.d/navd.conf")
  string(FIND "${postinst}" "${step}" at)
  if(at EQUAL -1)
    string(APPEND failures "postinst does not run '${step}'\n")
  endif()
endforeach()
file(REMOVE_RECURSE ${work})

if(failures)
  message(FATAL_ERROR "${deb}:\n${failures}\ncontents:\n${listing}")
endif()
message(STATUS "${deb}: contents, fields and scripts as expected\nDepends: ${depends}")
