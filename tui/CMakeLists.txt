# SPDX-License-Identifier: Apache-2.0
# navtui, the calibration pilot's terminal UI: a client of navd's control socket through
# navd_protocol only (no nav/, no Eigen, no daemon headers).
set(CURSES_NEED_NCURSES TRUE)
set(CURSES_NEED_WIDE TRUE)
find_package(Curses REQUIRED)

# The pure view model: telemetry + history + terminal + UI state in, a Frame out.
add_library(navtui_model STATIC
  model/format.cpp
  model/words.cpp
  model/canvas.cpp
  model/plot_store.cpp
  model/convergence_eta.cpp
  model/figure_eight.cpp
  model/ui_state.cpp
  model/view_model.cpp
  model/panels_overview.cpp
  model/panels_wizard.cpp
  model/panels_plots.cpp
  model/panels_decision.cpp)
target_include_directories(navtui_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navtui_model PUBLIC navd_protocol PRIVATE navd_warnings)

# Where the telemetry comes from: navd's socket (non-blocking, reconnecting) or a recording.
add_library(navtui_client STATIC
  client/socket_client.cpp
  client/replay_source.cpp
  client/reply_notice.cpp)
target_include_directories(navtui_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navtui_client PUBLIC navtui_model navd_protocol PRIVATE navd_warnings)

# The Frame onto ncurses, one function per part.
add_library(navtui_render STATIC
  render/terminal.cpp
  render/render_frame.cpp)
target_include_directories(navtui_render PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(navtui_render PUBLIC navtui_model PRIVATE ${CURSES_LIBRARIES} navd_warnings)

# The command line (--socket, --replay, --speed).
add_library(navtui_options STATIC app/options.cpp)
target_include_directories(navtui_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navtui_options PUBLIC navd_protocol PRIVATE navd_warnings)

add_executable(navtui app/navtui_main.cpp)
target_link_libraries(navtui PRIVATE navtui_render navtui_client navtui_options navtui_model navd_version navd_warnings)
