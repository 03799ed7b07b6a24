# SPDX-License-Identifier: Apache-2.0
# The counting operator new, one definition for every binary that counts heap allocations.
add_library(navd_counting_new OBJECT counting_new.cpp)
target_include_directories(navd_counting_new PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(navd_counting_new PRIVATE navd_warnings)
# GCC flags a replaced global new/delete pair as mismatched when it inlines library code
# (a false positive for a replacement allocator).
target_compile_options(navd_counting_new INTERFACE -Wno-mismatched-new-delete)
