// A render's progress on its log stream: a bar, the share of samples taken, the time spent,
// an estimate of the time left and the rate, redrawn in place (`\r`) as tiles finish.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <mutex>
#include <string>

namespace aether::rt {

class ProgressBar {
public:
    ProgressBar(std::ostream& out, bool enabled, uint64_t totalSamples);

    // One tile done, with the samples it took. Thread-safe: tiles finish concurrently.
    void Advance(uint64_t samples);

    // Ends the line of a bar that stopped short of 100%.
    void Finish();

    // The text drawn after `taken` of `total` samples in `seconds`: "[=====     ]  50%
    // 0:02 elapsed, 0:02 left, 0.50 M samples/s". The time left assumes the rate so far.
    static std::string Line(uint64_t taken, uint64_t total, double seconds);

private:
    std::ostream& out_;
    bool enabled_;
    uint64_t total_;
    std::atomic<uint64_t> taken_{0};
    std::mutex mutex_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point drawn_;
    int shownPercent_ = -1;
    bool ended_ = false;
};

// "0:07", "12:34", "1:02:03": seconds as a clock shows them, rounded down.
std::string FormatDuration(double seconds);

} // namespace aether::rt
