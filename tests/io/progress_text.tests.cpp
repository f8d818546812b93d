#include "vakhum/io/progress_text.h"

#include <gtest/gtest.h>

#include <sstream>

namespace vakhum {
namespace {

// Reports 0, 1, ..., total (each unit once).
void run(const std::function<void(std::size_t, std::size_t)>& progress, std::size_t total) {
  for (std::size_t done = 0; done <= total; ++done) progress(done, total);
}

TEST(ProgressText, a_log_gets_whole_lines_at_least_10_percent_apart_and_no_carriage_return) {
  std::ostringstream log;
  run(progress_text(log, "mesh distance", {.terminal = false, .quiet_start = std::chrono::milliseconds(0)}), 1000);
  const std::string text = log.str();
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_EQ(text,
            "mesh distance: 0%\nmesh distance: 10%\nmesh distance: 20%\nmesh distance: 30%\nmesh distance: 40%\n"
            "mesh distance: 50%\nmesh distance: 60%\nmesh distance: 70%\nmesh distance: 80%\nmesh distance: 90%\n"
            "mesh distance: 100%\n");
}

TEST(ProgressText, a_log_of_coarse_steps_gets_one_line_per_step_and_the_end_once) {
  std::ostringstream log;
  const auto progress = progress_text(log, "db index", {.terminal = false, .quiet_start = std::chrono::milliseconds(0)});
  for (const std::size_t done : {0, 1, 2, 3, 3, 7}) progress(done, 7);
  progress(7, 7);  // the end reported twice is written once
  EXPECT_EQ(log.str(), "db index: 0%\ndb index: 14%\ndb index: 28%\ndb index: 42%\ndb index: 100%\n");
}

TEST(ProgressText, a_terminal_gets_one_bar_redrawn_in_place_and_ended_by_a_newline) {
  std::ostringstream tty;
  run(progress_text(tty, "mesh decimate", {.terminal = true, .quiet_start = std::chrono::milliseconds(0)}), 4);
  EXPECT_EQ(tty.str(),
            "\rmesh decimate: [                    ]   0%"
            "\rmesh decimate: [#####               ]  25%"
            "\rmesh decimate: [##########          ]  50%"
            "\rmesh decimate: [###############     ]  75%"
            "\rmesh decimate: [####################] 100%\n");
}

TEST(ProgressText, work_that_ends_before_the_quiet_start_prints_nothing) {
  std::ostringstream log;
  run(progress_text(log, "pgd pose", {.terminal = false, .quiet_start = std::chrono::hours(1)}), 100);
  EXPECT_EQ(log.str(), "");
  std::ostringstream empty;
  progress_text(empty, "nothing to do", {.quiet_start = std::chrono::milliseconds(0)})(0, 0);
  EXPECT_EQ(empty.str(), "nothing to do: 100%\n");
}

}  // namespace
}  // namespace vakhum
