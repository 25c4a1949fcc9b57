#include "render/progress_bar.h"

#include <catch2/catch.hpp>

#include <sstream>

using namespace aether::rt;

TEST_CASE("durations read as a clock shows them", "[render]") {
    CHECK(FormatDuration(0) == "0:00");
    CHECK(FormatDuration(7.9) == "0:07");
    CHECK(FormatDuration(754) == "12:34");
    CHECK(FormatDuration(3723) == "1:02:03");
    CHECK(FormatDuration(-1) == "0:00");
}

TEST_CASE("the progress line shows the share done, the time spent and left, and the rate",
          "[render]") {
    // Half of 2 M samples in 2 s: 0.5 M samples/s, so 2 s are left.
    const std::string half = ProgressBar::Line(1'000'000, 2'000'000, 2.0);
    CHECK(half.find("[===============               ]") == 0);
    CHECK(half.find(" 50%") != std::string::npos);
    CHECK(half.find("0:02 elapsed, 0:02 left, 0.50 M samples/s") != std::string::npos);

    // A quarter in 30 s: 90 s left.
    CHECK(ProgressBar::Line(25, 100, 30.0).find("0:30 elapsed, 1:30 left") != std::string::npos);

    // Nothing taken yet: no estimate, rather than a division by zero.
    const std::string start = ProgressBar::Line(0, 100, 0.0);
    CHECK(start.find("  0%") != std::string::npos);
    CHECK(start.find("-:-- left") != std::string::npos);

    const std::string done = ProgressBar::Line(100, 100, 4.0);
    CHECK(done.find("100%") != std::string::npos);
    CHECK(done.find("0:00 left") != std::string::npos);
}

TEST_CASE("a progress bar draws in place, ends its line once, and is silent when disabled",
          "[render]") {
    std::ostringstream shown;
    ProgressBar bar(shown, true, 4);
    bar.Advance(2);
    bar.Advance(2);
    bar.Finish();
    const std::string text = shown.str();
    CHECK(text.rfind('\r', 0) == 0);
    CHECK(text.find(" 50%") != std::string::npos);
    CHECK(text.find("100%") != std::string::npos);
    CHECK(text.find('\n') == text.size() - 1);

    std::ostringstream stopped;
    ProgressBar cut(stopped, true, 4);
    cut.Advance(1);
    cut.Finish();
    CHECK(stopped.str().find('\n') == stopped.str().size() - 1);

    std::ostringstream silent;
    ProgressBar off(silent, false, 4);
    off.Advance(4);
    off.Finish();
    CHECK(silent.str().empty());
}
