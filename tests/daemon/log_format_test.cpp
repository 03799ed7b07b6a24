// SPDX-License-Identifier: Apache-2.0
// Line formats and levels: the journal's "<N>" priority prefixes (sd-daemon(3)) and the
// terminal format.
#include <gtest/gtest.h>

#include <chrono>

#include "daemon/log/journal_stream.hpp"
#include "daemon/log/level.hpp"
#include "daemon/log/line_format.hpp"

namespace {

using namespace navd::log;
using namespace std::chrono;

TEST(LogLevel, PrioritiesAreSdDaemonNumbers) {
  EXPECT_EQ(priority(Level::error), 3);    // SD_ERR
  EXPECT_EQ(priority(Level::warning), 4);  // SD_WARNING
  EXPECT_EQ(priority(Level::info), 6);     // SD_INFO
  EXPECT_EQ(priority(Level::debug), 7);    // SD_DEBUG
}

TEST(LogLevel, ParseAndNameRoundTrip) {
  for (const Level l : {Level::error, Level::warning, Level::info, Level::debug}) {
    EXPECT_EQ(parse_level(level_name(l)), l);
  }
  EXPECT_EQ(parse_level("warn"), Level::warning);
  EXPECT_FALSE(parse_level("INFO"));
  EXPECT_FALSE(parse_level(""));
  EXPECT_FALSE(parse_level("verbose"));
}

TEST(LogFormat, JournalPrefixPerLevel) {
  EXPECT_EQ(format_journal_line(Level::error, "serial open failed"), "<3>serial open failed\n");
  EXPECT_EQ(format_journal_line(Level::warning, "w"), "<4>w\n");
  EXPECT_EQ(format_journal_line(Level::info, "i"), "<6>i\n");
  EXPECT_EQ(format_journal_line(Level::debug, "d"), "<7>d\n");
  EXPECT_EQ(format_journal_line(Level::info, ""), "<6>\n");
}

TEST(LogFormat, JournalTagsEveryLineSoNoneCanForgeAPriority) {
  EXPECT_EQ(format_journal_line(Level::info, "a\n<3>b"), "<6>a\n<6><3>b\n");
  EXPECT_EQ(format_journal_line(Level::warning, "a\n"), "<4>a\n");
}

TEST(LogFormat, TerminalLineHasUtcTimestampAndLevelLetter) {
  // 2024-05-01T12:34:56.789Z = 1714566896.789 s since the epoch.
  const system_clock::time_point t{milliseconds(1'714'566'896'789)};
  EXPECT_EQ(format_terminal_line(Level::warning, t, "DVL stale"), "2024-05-01T12:34:56.789Z W DVL stale\n");
  EXPECT_EQ(format_terminal_line(Level::error, t, "x").substr(25), "E x\n");
  EXPECT_EQ(format_terminal_line(Level::info, t, "x").substr(25), "I x\n");
  EXPECT_EQ(format_terminal_line(Level::debug, t, "x").substr(25), "D x\n");
}

TEST(LogFormat, TerminalIndentsContinuationLines) {
  const system_clock::time_point t{milliseconds(1'714'566'896'007)};
  EXPECT_EQ(format_terminal_line(Level::info, t, "first\nsecond"),
            "2024-05-01T12:34:56.007Z I first\n"
            "                           second\n");
}

TEST(JournalStream, MatchesOnlyTheSameDeviceAndInode) {
  EXPECT_TRUE(journal_stream_matches("64769:12345", 64769, 12345));
  EXPECT_FALSE(journal_stream_matches("64769:12345", 64769, 12346));
  EXPECT_FALSE(journal_stream_matches("64768:12345", 64769, 12345));
  EXPECT_FALSE(journal_stream_matches("", 0, 0));
  EXPECT_FALSE(journal_stream_matches(":", 0, 0));
  EXPECT_FALSE(journal_stream_matches("0:0x", 0, 0));
  EXPECT_FALSE(journal_stream_matches("0 0", 0, 0));
  EXPECT_FALSE(journal_stream_matches("-1:5", static_cast<std::uint64_t>(-1), 5));
}

}  // namespace
