#include "render/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace aether::rt {

namespace {

using Clock = std::chrono::steady_clock;

// Redrawn when the percentage changes, and otherwise at most this often: the elapsed time
// and the estimate should move even while a slow tile holds the percentage still.
constexpr auto kRedrawInterval = std::chrono::milliseconds(500);

} // namespace

std::string FormatDuration(double seconds) {
    const auto s = static_cast<long long>(std::max(0.0, std::floor(seconds)));
    char text[32];
    if (s >= 3600) {
        std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
    } else {
        std::snprintf(text, sizeof text, "%lld:%02lld", s / 60, s % 60);
    }
    return text;
}

std::string ProgressBar::Line(uint64_t taken, uint64_t total, double seconds) {
    const double fraction = total > 0 ? std::min(1.0, static_cast<double>(taken) / total) : 1.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    const int percent = static_cast<int>(100 * fraction);
    const double rate = seconds > 0 ? static_cast<double>(taken) / seconds : 0.0;
    const std::string left =
        taken > 0 && rate > 0
            ? FormatDuration(static_cast<double>(total - std::min(taken, total)) / rate)
            : "-:--";
    char tail[128];
    std::snprintf(tail, sizeof tail, "] %3d%%  %s elapsed, %s left, %.2f M samples/s", percent,
                  FormatDuration(seconds).c_str(), left.c_str(), rate * 1e-6);
    return "[" + std::string(filled, '=') + std::string(kWidth - filled, ' ') + tail;
}

ProgressBar::ProgressBar(std::ostream& out, bool enabled, uint64_t totalSamples)
    : out_(out), enabled_(enabled), total_(totalSamples), start_(Clock::now()), drawn_(start_) {}

void ProgressBar::Advance(uint64_t samples) {
    const uint64_t taken = taken_ += samples;
    if (!enabled_) {
        return;
    }
    const int percent = total_ > 0 ? static_cast<int>(100 * std::min(taken, total_) / total_) : 100;
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    if (ended_ || (percent == shownPercent_ && now - drawn_ < kRedrawInterval)) {
        return;
    }
    shownPercent_ = percent;
    drawn_ = now;
    // Padded so that a shorter line fully covers the one before it.
    out_ << "\r" << Line(taken, total_, std::chrono::duration<double>(now - start_).count())
         << "   ";
    if (taken >= total_) {
        out_ << "\n";
        ended_ = true;
    }
    out_ << std::flush;
}

void ProgressBar::Finish() {
    std::lock_guard lock(mutex_);
    if (enabled_ && shownPercent_ >= 0 && !ended_) {
        out_ << "\n" << std::flush;
        ended_ = true;
    }
}

} // namespace aether::rt
