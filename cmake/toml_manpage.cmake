# SPDX-License-Identifier: Apache-2.0
# navd.toml(5) from the reference configuration (cmake -P): the file itself, every key with its
# unit, default and meaning in its comments, is the page's reference section, so the page says
# exactly what the installed /etc/navd/navd.toml says.
#   -DINPUT=<src>/config/navd.toml -DOUTPUT=<build>/man/navd.toml.5 -DVERSION=<project version>
foreach(v INPUT OUTPUT VERSION)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "toml_manpage: -D${v}= is required")
  endif()
endforeach()

file(READ ${INPUT} text)
if(text STREQUAL "")
  message(FATAL_ERROR "toml_manpage: ${INPUT} is empty")
endif()
# roff(7): a backslash is \e, a minus \- (so options copy as typed), and a line that starts
# with a dot or an apostrophe would be a request: \& before it.
string(REPLACE "\\" "\\e" text "${text}")
string(REPLACE "-" "\\-" text "${text}")
string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")

# The date from SOURCE_DATE_EPOCH when set (a reproducible package), as help2man does.
string(TIMESTAMP date "%Y-%m-%d" UTC)

file(WRITE ${OUTPUT} ".\\\" Generated from config/navd.toml by cmake/toml_manpage.cmake; edit those.
.TH NAVD.TOML 5 \"${date}\" \"navd ${VERSION}\" \"File Formats\"
.SH NAME
navd.toml \\- configuration file of the navd navigation daemon
.SH SYNOPSIS
.I /etc/navd/navd.toml
.SH DESCRIPTION
.BR navd (8)
reads its configuration from the TOML file named by
.BR \\-\\-config ;
the unit runs it with
.IR /etc/navd/navd.toml .
The file describes the vehicle's sensors (one
.B [[sensor]]
table each, with its transport), the IMU's specification, the DVL
calibration, the alignment, the filter, the clock model, the NMEA outputs
(one
.B [[output]]
table each), the control socket, the recorder and the real-time settings.
.PP
A key left out takes its default, and an unknown key is an error, so a typo
never passes silently.
.B navd \\-\\-check\\-config
.I FILE
prints the resolved configuration (every default filled in) and exits 0, or
prints one
.I file:line:column: key: message
line per problem and exits 78.
.SH REFERENCE
The reference configuration as installed: every key, with its unit,
default and meaning in the comments above it.
.PP
.nf
${text}.fi
.SH FILES
.TP
.I /etc/navd/navd.toml
the configuration the unit uses (a conffile: upgrades keep local changes)
.TP
.I /var/lib/navd
the default state directory: the calibration store and the recordings
.SH SEE ALSO
.BR navd (8),
.BR navctl (1),
.BR navtui (1)
")
